// RoutedSensing, the view-motion policy: a route on the map, and when none is found, the way out to
// the start configuration (planned, else back along the routes that led here, else the straight
// joint move), then on from there. The arm records what it is asked to run.
#include <gtest/gtest.h>

#include <optional>

#include "hand_scenes.h"
#include "retrieval_planner/routed_sensing.h"

using namespace retrieval_planner_test;

namespace {

// Runs every path that starts where the arm stands, and keeps it.
class RecordingArm : public ArmBackend {
 public:
  explicit RecordingArm(const JointVector& at) : at_(at) {}
  JointVector joints() const override { return at_; }
  bool executePath(const JointPath& path, std::string* error) override {
    if (path.empty() || (path.front() - at_).cwiseAbs().maxCoeff() > 0.01) {
      *error = "the path does not start where the arm stands";
      return false;
    }
    executed.push_back(path);
    at_ = path.back();
    return true;
  }
  bool grasp(int, std::string* error) override {
    *error = "no gripper here";
    return false;
  }
  bool release(Pose2D*, std::string* error) override {
    *error = "no gripper here";
    return false;
  }
  std::vector<JointPath> executed;

 private:
  JointVector at_;
};

// A map the test sets; captures change nothing.
class SetMap : public PerceptionBackend {
 public:
  explicit SetMap(WorldModel map) : map_(std::move(map)) {}
  bool refresh(std::string*) override { return true; }
  bool capture(std::string*) override { return true; }
  const WorldModel& map() const override { return map_; }
  bool reset(std::string*) override { return true; }
  bool setTarget(const std::string&, std::string*) override { return true; }
  bool objectPicked(int, std::string*) override { return true; }
  bool objectPlaced(int, const Pose2D&, std::string*) override { return true; }
  WorldModel map_;
};

// An arm configuration reaching into the empty cabinet (a grasp of an object at (0.30, 0)), valid
// on its map but not by the straight joint move from the start configuration; and the map with a
// wide object seen where that hand is, on which it is not valid.
struct DeepView {
  DeepView() : open(WorldModel::fromScene(emptyCabinet(), 0.01)) {
    Scene s = emptyCabinet();
    s.objects.push_back(cylinder("wide", 0.30, 0.0, 0.09, 0.30));
    blocked = WorldModel::fromScene(s, 0.01);
    const CollisionWorld world(robot(), open), after(robot(), blocked);
    const MotionPlanner planner(world);
    for (const auto& g : grasps().grasps(cylinder("t", 0.30, 0.0)))
      for (const JointVector& q : planner.graspIK(g.grasp_in_cabinet, robot().homeConfiguration()))
        if (!view && world.valid(q) && !after.valid(q) &&
            !world.segmentValid(robot().homeConfiguration(), q, nullptr, 0.02))
          view = q;
    elsewhere = robot().homeConfiguration();
    elsewhere[0] += 0.2;  // beside the start configuration, outside the cabinet
  }
  WorldModel open, blocked;
  std::optional<JointVector> view;
  JointVector elsewhere;
};

bool samePath(const JointPath& a, const JointPath& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if ((a[i] - b[i]).cwiseAbs().maxCoeff() > 1e-9) return false;
  return true;
}

}  // namespace

// The arm reached the view along a planned route; then the map changed so that no route starts
// where it stands (nor does a planned way out): it goes back the way it came, then on.
TEST(RoutedSensing, RetracesItsRoutesWhenNoneLeavesWhereTheArmStands) {
  const DeepView d;
  ASSERT_TRUE(d.view.has_value()) << "a grasp configuration must reach into the cabinet";
  RecordingArm arm(robot().homeConfiguration());
  SetMap perception(d.open);
  RoutedSensing sensing(robot(), arm, perception, RouteOptions{}, nullptr);
  std::string error;
  ASSERT_TRUE(sensing.moveTo(*d.view, &error)) << error;
  ASSERT_EQ(arm.executed.size(), 1u);
  const JointPath in = arm.executed[0];
  ASSERT_GT(in.size(), 2u) << "the way in is a planned route";

  perception.map_ = d.blocked;
  ASSERT_TRUE(sensing.moveTo(d.elsewhere, &error)) << error;
  ASSERT_EQ(arm.executed.size(), 3u);
  EXPECT_TRUE(samePath(arm.executed[1], JointPath(in.rbegin(), in.rend())));
  EXPECT_EQ(arm.executed[2].front(), robot().homeConfiguration());
  EXPECT_TRUE((arm.joints() - d.elsewhere).cwiseAbs().maxCoeff() < 1e-9);
  EXPECT_EQ(sensing.fallbacks(), 1);
}

// Put there by someone else, the arm has no trail: the straight joint move out is the last resort.
TEST(RoutedSensing, WithoutATrailRetractsStraight) {
  const DeepView d;
  ASSERT_TRUE(d.view.has_value());
  RecordingArm arm(*d.view);
  SetMap perception(d.blocked);
  RoutedSensing sensing(robot(), arm, perception, RouteOptions{}, nullptr);
  std::string error;
  ASSERT_TRUE(sensing.moveTo(d.elsewhere, &error)) << error;
  ASSERT_EQ(arm.executed.size(), 2u);
  EXPECT_TRUE(samePath(arm.executed[0], JointPath{*d.view, robot().homeConfiguration()}));
  EXPECT_TRUE((arm.joints() - d.elsewhere).cwiseAbs().maxCoeff() < 1e-9);
}
