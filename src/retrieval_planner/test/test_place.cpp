// Putting down the retrieved target (placeHeldObject) over the in-process robot: back on a free
// spot, or at a given pose; a refused pose moves nothing; afterwards the next retrieval runs.
// Only the test reads the simulator's ground truth.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hand_scenes.h"
#include "retrieval_core/scene_file.h"
#include "retrieval_core/scene_generator.h"
#include "retrieval_planner/place_held.h"
#include "retrieval_planner/retrieval_session.h"
#include "retrieval_sim_adapters/sim_robot.h"
#include "viewpoint_selection/viewpoint_selector.h"

namespace {

using namespace retrieval_planner;
using retrieval_core::Pose2D;
using retrieval_core::Scene;
using retrieval_planner_test::robot;

const GraspGenerator& grasps() {
  static const PrimitiveGraspGenerator generator;
  return generator;
}

// Generated small scene 1 (easy style), whose target MAS + OR-MCTS retrieves at the first attempt (test_session).
struct Retrieved {
  Retrieved()
      : scene(retrieval_core::generateScene(1, retrieval_core::SceneSize::kSmall, retrieval_core::SceneStyle::kEasy)),
        sim(scene, robot()),
        selector(robot(), retrieval_core::CameraIntrinsics::wristCamera(), params()) {}
  static viewpoint_selection::SelectorParams params() {
    viewpoint_selection::SelectorParams p;
    p.seed = 1;
    return p;
  }
  SessionResult retrieve(bool reset_map = true) {
    SessionRequest r;
    r.target = scene.target()->name;
    r.pipeline.call_budget = 10.0;
    r.pipeline.time_limit = 60.0;
    r.reset_map = reset_map;
    r.execute = true;
    return RetrievalSession(robot(), grasps(), sim.arm(), sim.perception()).run(r, selector);
  }
  PlaceResult place(const HeldItem& held, const PlaceRequest& request = {}) {
    return placeHeldObject(robot(), held, request, sim.arm(), sim.perception());
  }
  int targetIndex() { return sim.sim().scene().targetIndex(); }
  Pose2D truePose(int index) { return sim.sim().scene().objects[index].pose; }

  Scene scene;
  retrieval_sim_adapters::SimRobot sim;
  viewpoint_selection::ViewpointSelector selector;
};

}  // namespace

// The found-by-a-new-user case: after an executed retrieval the target stayed in the gripper and
// the next goal's execution stopped at its first grasp. Placed back, the next retrieval runs.
TEST(PlaceHeld, TheRetrievedTargetGoesBackAndTheNextRetrievalRuns) {
  Retrieved run;
  const SessionResult first = run.retrieve();
  ASSERT_TRUE(first.success) << first.failure_reason << ": " << first.message;
  const int target = run.targetIndex();
  ASSERT_EQ(run.sim.sim().heldLabel(), Scene::labelOf(target));
  const std::optional<HeldItem> held = heldAfterRetrieval(robot(), first.pipeline);
  ASSERT_TRUE(held.has_value());
  EXPECT_EQ(held->label, Scene::labelOf(target));

  const PlaceResult placed = run.place(*held);
  ASSERT_TRUE(placed.success) << placed.message;
  EXPECT_EQ(run.sim.sim().heldLabel(), 0);
  // The truth: it stands where the arm reported, in the cabinet, on the spot it came from (the
  // first one tried, known free since it left it).
  const Pose2D now = run.truePose(target);
  EXPECT_NEAR(now.x, placed.placed.x, 1e-6);
  EXPECT_NEAR(now.y, placed.placed.y, 1e-6);
  EXPECT_NEAR(std::hypot(now.x - held->object.model.pose.x, now.y - held->object.model.pose.y), 0.0, 0.01);
  EXPECT_EQ(placed.spots_tried, 1);
  EXPECT_NO_THROW(retrieval_core::validateScene(run.sim.sim().scene()));  // inside, no overlap
  // The map has its model back, on the spot planned for it: the one it came from.
  bool mapped = false;
  for (const auto& e : run.sim.perception().map().objects)
    if (e.label == held->label) {
      mapped = true;
      EXPECT_NEAR(e.model.pose.x, held->object.model.pose.x, 1e-6);
      EXPECT_NEAR(e.model.pose.y, held->object.model.pose.y, 1e-6);
      EXPECT_NEAR(std::remainder(e.model.pose.yaw - held->object.model.pose.yaw, 2 * M_PI), 0.0, 1e-6);
    }
  EXPECT_TRUE(mapped) << "the placed target is not in the map";

  // On the map as the place left it (the target mapped where it stands now, the relocated object
  // where the first run put it).
  const SessionResult second = run.retrieve(false);
  EXPECT_TRUE(second.success) << second.failure_reason << ": " << second.message;
  EXPECT_EQ(run.sim.sim().heldLabel(), Scene::labelOf(target));
}

TEST(PlaceHeld, AGivenPoseIsUsedOrRefusedWithTheReasonAndNothingMoves) {
  Retrieved run;
  const SessionResult first = run.retrieve();
  ASSERT_TRUE(first.success) << first.failure_reason << ": " << first.message;
  const std::optional<HeldItem> held = heldAfterRetrieval(robot(), first.pipeline);
  ASSERT_TRUE(held.has_value());
  const int target = run.targetIndex();
  const retrieval_core::JointVector joints = run.sim.arm().joints();
  const int other = target == 0 ? 1 : 0;
  const struct {
    Pose2D pose;
    const char* expected;
  } refused[] = {
      {{-0.2, 0.0, 0.0}, "outside the cabinet floor"},
      {{0.2, 5.0, 0.0}, "outside the cabinet floor"},
      {run.truePose(other), "overlap"},
      {{NAN, 0.1, 0.0}, "finite"},
  };
  for (const auto& c : refused) {
    PlaceRequest at;
    at.at_pose = true;
    at.pose = c.pose;
    const PlaceResult r = run.place(*held, at);
    EXPECT_FALSE(r.success);
    EXPECT_NE(r.message.find(c.expected), std::string::npos) << r.message;
    EXPECT_EQ(r.spots_tried, 0);
    EXPECT_TRUE(run.sim.arm().joints().isApprox(joints)) << "the arm moved for a refused pose";
    EXPECT_EQ(run.sim.sim().heldLabel(), held->label);
  }
  // Its own spot, given explicitly: used.
  PlaceRequest back;
  back.at_pose = true;
  back.pose = held->object.model.pose;
  const PlaceResult r = run.place(*held, back);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_NEAR(run.truePose(target).x, back.pose.x, 0.01);
  EXPECT_NEAR(run.truePose(target).y, back.pose.y, 0.01);
  EXPECT_EQ(run.sim.sim().heldLabel(), 0);
}

TEST(PlaceHeld, NothingHeldIsRefused) {
  Retrieved run;
  const PlaceResult r = run.place(HeldItem{});
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("holds nothing"), std::string::npos) << r.message;
  PipelineResult failed;
  EXPECT_FALSE(heldAfterRetrieval(robot(), failed).has_value());
}
