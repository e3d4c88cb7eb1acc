// The sensing loops against the fake ray-cast camera of test/fake_sensing.h: fast, and exact about
// what a view sees (test_sim_sensing.cpp runs them through the simulator and fusion cores).
#include <gtest/gtest.h>

#include <cmath>

#include "fake_sensing.h"
#include "retrieval_core/scene_file.h"
#include "retrieval_core/scene_generator.h"
#include "viewpoint_selection/sensing.h"
#include "viewpoint_selection/viewpoint_selector.h"

using namespace viewpoint_selection;
using retrieval_core::CameraIntrinsics;
using retrieval_core::CellState;
using retrieval_core::Scene;
using retrieval_core::SceneObject;
using retrieval_core::UR5eModel;
using retrieval_core::VoxelSet;
using retrieval_core::WorldModel;

namespace {

SelectorParams params(uint64_t seed) {
  SelectorParams p;
  p.sampler.candidates = 60;
  p.ray_cols = 48;
  p.ray_rows = 27;
  p.seed = seed;
  return p;
}

// A wide, tall box standing across the cabinet; the region is an L hugging its back face and then
// running along the back towards the left, on the floor.
Scene lScene() {
  Scene s;
  s.cabinet.depth = 0.8;
  s.cabinet.width = 1.1;
  s.cabinet.height = 0.55;
  s.cabinet = retrieval_core::defaultCabinetPlacement(s.cabinet);
  SceneObject wall;
  wall.name = "board";
  wall.cls = "cracker_box";
  wall.shape = retrieval_core::ShapeType::kBox;
  wall.size = {0.06, 0.30, 0.20};
  wall.pose = {0.35, 0.0, 0.0};
  wall.target = true;
  s.objects.push_back(wall);
  return s;
}

VoxelSet lRegion(const WorldModel& map) {
  std::vector<uint32_t> out;
  for (uint32_t c = 0; c < map.grid().size(); ++c) {
    const Eigen::Vector3d p = map.grid().centre(c);
    const bool leg_a = p.x() > 0.38 && p.x() < 0.46 && std::abs(p.y()) < 0.15;             // behind the board
    const bool leg_b = p.x() >= 0.46 && p.x() < 0.70 && p.y() > 0.07 && p.y() < 0.15;      // on to the back
    if ((leg_a || leg_b) && p.z() < 0.1) out.push_back(c);
  }
  return VoxelSet(out);
}

// Known map except the region: the region starts unobserved.
void presetKnownExcept(FakeSensing& fake, const VoxelSet& region) {
  WorldModel& b = fake.belief();
  for (uint32_t c = 0; c < b.grid().size(); ++c) b.setState(c, fake.truth().state(c));
  for (uint32_t c : region.cells()) b.setState(c, CellState::kUnobserved);
}

}  // namespace

TEST(RegionSensing, RecursionObservesAnLShapedRegionThatOneViewCannot) {
  const UR5eModel model;
  const Scene scene = lScene();
  SensingParams sp;
  sp.max_views = 8;
  // Nearly all of the L: the best single view's share depends on the last bits of the ray casts
  // (0.885 with gcc -O3, 0.956-0.965 with clang -O1), and the premise must hold for both.
  sp.coverage_goal = 0.99;

  FakeSensing once(scene, model, 0.02);
  const VoxelSet region = lRegion(once.truth());
  ASSERT_GT(region.size(), 50u);
  presetKnownExcept(once, region);
  // Without refinement round the best candidates: refined, the selector finds a single view that
  // sees the whole L (coverage 1.000), and the recursion this test is about has nothing to do.
  SelectorParams unrefined = params(5);
  unrefined.refine_best = 0;
  ViewpointSelector single(model, CameraIntrinsics::wristCamera(), unrefined);
  const Selection s = single.selectRegion(once.map(), region, once.currentJoints());
  ASSERT_TRUE(s.ok) << s.message;
  std::string error;
  ASSERT_TRUE(once.moveAndCapture(s.best, &error)) << error;
  const double one_view = once.map().coverage(region);
  EXPECT_LT(one_view, sp.coverage_goal) << "the best single view already covers the L";

  FakeSensing fake(scene, model, 0.02);
  presetKnownExcept(fake, region);
  ViewpointSelector selector(model, CameraIntrinsics::wristCamera(), unrefined);
  const SensingResult r = regionSensing(selector, fake, region, sp);
  EXPECT_EQ(r.reason, StopReason::kCoverageReached) << r.message;
  EXPECT_GE(r.coverage, sp.coverage_goal) << r.message;
  EXPECT_GE(r.views.size(), 2u);
  EXPECT_DOUBLE_EQ(r.coverage, fake.map().coverage(region));
  // Same seed, same first view as the single selection.
  EXPECT_TRUE(r.views.front().camera_in_base.isApprox(s.best.camera_in_base));
  std::printf("pi_rs: one view %.3f, %zu views %.3f\n", one_view, r.views.size(), r.coverage);
}

TEST(RegionSensing, AnObservedRegionNeedsNoViewAndAHiddenOneEndsWithoutUsefulView) {
  const UR5eModel model;
  const Scene scene = lScene();
  FakeSensing fake(scene, model, 0.02);
  const VoxelSet region = lRegion(fake.truth());
  presetKnownExcept(fake, VoxelSet());
  ViewpointSelector selector(model, CameraIntrinsics::wristCamera(), params(2));
  SensingResult r = regionSensing(selector, fake, region, SensingParams());
  EXPECT_TRUE(r.views.empty());
  EXPECT_EQ(r.reason, StopReason::kCoverageReached);
  // Cells inside the board can never be seen: no view gains anything.
  const auto& g = fake.truth().grid();
  const VoxelSet board = fake.truth().objectCells(scene.objects[0]);
  std::vector<uint32_t> interior;  // board cells whose 6 neighbours are board cells too
  for (uint32_t c : board.cells()) {
    const Eigen::Vector3i p = g.cell(c);
    bool deep = true;
    for (int a = 0; a < 3; ++a)
      for (int d : {-1, 1}) {
        Eigen::Vector3i q = p;
        q[a] += d;
        deep = deep && g.inside(q) && board.contains(g.linear(q));
      }
    if (deep) interior.push_back(c);
  }
  const VoxelSet inside(interior);
  ASSERT_FALSE(inside.empty());
  for (uint32_t c : inside.cells()) fake.belief().setState(c, CellState::kUnobserved);
  r = regionSensing(selector, fake, inside, SensingParams());
  EXPECT_EQ(r.reason, StopReason::kNoUsefulView) << r.message;
  EXPECT_TRUE(r.views.empty());
  EXPECT_NE(r.message.find("no reachable view gains anything"), std::string::npos) << r.message;
}

TEST(IAS, FindsTheTargetInEveryGeneratedSceneWithinTheCap) {
  const UR5eModel model;
  SensingParams sp;
  sp.max_views = 10;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    const Scene scene = retrieval_core::generateScene(seed, seed % 2 ? retrieval_core::SceneSize::kSmall : retrieval_core::SceneSize::kLarge, retrieval_core::SceneStyle::kEasy);
    ASSERT_GE(scene.objects.size(), 6u);
    FakeSensing fake(scene, model, 0.01);
    ViewpointSelector selector(model, CameraIntrinsics::wristCamera(), params(seed));
    const SensingResult r = runIAS(selector, fake, sp);
    EXPECT_EQ(r.reason, StopReason::kTargetDetected) << "scene " << seed << ": " << r.message;
    EXPECT_TRUE(fake.targetDetected());
    EXPECT_GE(r.views.size(), 1u);
    EXPECT_LE(static_cast<int>(r.views.size()), sp.max_views);
    EXPECT_EQ(static_cast<int>(r.views.size()), fake.captures());
  }
}

TEST(DIAS, EndsWithCoverageAndAStatedReason) {
  const UR5eModel model;
  SensingParams sp;
  sp.max_views = 12;
  for (uint64_t seed = 21; seed <= 22; ++seed) {
    FakeSensing fake(retrieval_core::generateScene(seed, retrieval_core::SceneSize::kLarge, retrieval_core::SceneStyle::kEasy), model, 0.01);
    ViewpointSelector selector(model, CameraIntrinsics::wristCamera(), params(seed));
    const SensingResult r = runDIAS(selector, fake, sp);
    EXPECT_TRUE(r.reason == StopReason::kCoverageReached || r.reason == StopReason::kGainBelowMinimum)
        << stopReasonName(r.reason) << ": " << r.message;
    EXPECT_FALSE(r.message.empty());
    EXPECT_DOUBLE_EQ(r.coverage, fake.map().coverage());
    EXPECT_GT(r.coverage, 0.5);
    if (r.reason == StopReason::kCoverageReached) {
      EXPECT_GE(r.coverage, sp.coverage_goal);
    }
    std::printf("DIAS scene %lu: %zu views, coverage %.3f, %s (%s)\n", static_cast<unsigned long>(seed), r.views.size(),
                r.coverage, stopReasonName(r.reason), r.message.c_str());
  }
}

TEST(Sensing, ABackendFailureStopsTheLoopWithItsReason) {
  struct Broken : FakeSensing {
    using FakeSensing::FakeSensing;
    bool moveAndCapture(const Viewpoint&, std::string* error) override {
      *error = "driver unreachable";
      return false;
    }
  };
  const UR5eModel model;
  Broken broken(retrieval_core::generateScene(3, retrieval_core::SceneSize::kSmall, retrieval_core::SceneStyle::kEasy), model, 0.02);
  ViewpointSelector selector(model, CameraIntrinsics::wristCamera(), params(1));
  const SensingResult r = runIAS(selector, broken, SensingParams());
  EXPECT_EQ(r.reason, StopReason::kBackendFailure);
  EXPECT_NE(r.message.find("driver unreachable"), std::string::npos);
  EXPECT_TRUE(r.views.empty());
}

// The first `refuse` views it is sent to cannot be reached (no route): nothing moves or is captured.
struct UnreachableAtFirst : FakeSensing {
  UnreachableAtFirst(const Scene& scene, const UR5eModel& model, int refuse, double resolution = 0.01)
      : FakeSensing(scene, model, resolution), refuse(refuse) {}
  bool moveAndCapture(const Viewpoint& v, std::string* error) override {
    unreachable = refused < refuse;
    if (unreachable) {
      ++refused;
      refused_views.push_back(v.camera_in_cabinet);
      *error = "route to the view refused";
      return false;
    }
    return FakeSensing::moveAndCapture(v, error);
  }
  bool lastViewUnreachable() const override { return unreachable; }
  int refuse, refused = 0;
  bool unreachable = false;
  std::vector<Eigen::Isometry3d> refused_views;
};

// IAS with two retries on generated scene 3, its first `refuse` views unreachable.
struct RefusingIas {
  explicit RefusingIas(int refuse)
      : fake(retrieval_core::generateScene(3, retrieval_core::SceneSize::kSmall, retrieval_core::SceneStyle::kEasy), model,
             refuse),
        selector(model, CameraIntrinsics::wristCamera(), params(3)) {
    sp.view_retries = 2;
    result = runIAS(selector, fake, sp);
  }
  const UR5eModel model;
  SensingParams sp;
  UnreachableAtFirst fake;
  ViewpointSelector selector;
  SensingResult result;
};

TEST(Sensing, AViewThatCannotBeReachedIsChosenAnew) {
  const RefusingIas ias(2);
  const SensingResult& r = ias.result;
  EXPECT_EQ(r.reason, StopReason::kTargetDetected) << r.message;
  EXPECT_EQ(ias.fake.refused, 2);
  EXPECT_EQ(r.unreachable, 2);
  ASSERT_GE(r.views.size(), 1u);
  EXPECT_EQ(static_cast<int>(r.views.size()), ias.fake.captures());  // the refused views are not counted
  // The view taken is a new choice, not the refused one sent again.
  EXPECT_GT((r.views.front().camera_in_cabinet.translation() - ias.fake.refused_views.back().translation()).norm(), 1e-6);

}

// Every view within `pocket` of the first view it is sent to cannot be reached: a part of the arm's
// space with no route into it.
struct UnreachablePocket : FakeSensing {
  UnreachablePocket(const Scene& scene, const UR5eModel& model, double pocket) : FakeSensing(scene, model, 0.01), pocket(pocket) {}
  bool moveAndCapture(const Viewpoint& v, std::string* error) override {
    sent.push_back(v.camera_in_cabinet.translation());
    unreachable = (v.camera_in_cabinet.translation() - sent.front()).norm() < pocket;
    if (unreachable) {
      ++refused;
      *error = "route to the view refused";
      return false;
    }
    return FakeSensing::moveAndCapture(v, error);
  }
  bool lastViewUnreachable() const override { return unreachable; }
  double pocket;
  int refused = 0;
  bool unreachable = false;
  std::vector<Eigen::Vector3d> sent;  // cameras of the views sent, in order
};

TEST(Sensing, AfterARefusedViewNoViewNearItIsSentAgain) {
  // Before the selector was told, the views chosen anew were the refused view's neighbours (paper
  // scene small 83: three in a row, 6-12 cm apart), and IAS ended with the target unseen.
  const UR5eModel model;
  ViewpointSelector selector(model, CameraIntrinsics::wristCamera(), params(3));
  const double radius = selector.params().refused_radius;
  // Paper scene small 6: told nothing, the selector chooses the refused view's neighbour next.
  UnreachablePocket fake(retrieval_core::generateScene(6, retrieval_core::SceneSize::kSmall, retrieval_core::SceneStyle::kPaper),
                         model, 0.8 * radius);
  SensingParams sp;
  sp.view_retries = 2;
  const SensingResult r = runIAS(selector, fake, sp);
  EXPECT_EQ(r.reason, StopReason::kTargetDetected) << r.message;
  EXPECT_EQ(fake.refused, 1);
  ASSERT_GE(fake.sent.size(), 2u);
  for (size_t i = 1; i < fake.sent.size(); ++i)
    EXPECT_GE((fake.sent[i] - fake.sent.front()).norm(), radius) << "view " << i;
  ASSERT_EQ(selector.refused().size(), 1u);
  EXPECT_TRUE(selector.refused().front().isApprox(fake.sent.front()));
}

TEST(Sensing, RegionSensingEndsAtAViewThatCannotBeReached) {
  // pi_rs's callers go on with what they have; choosing anew would cost two route plans a view.
  const UR5eModel model;
  UnreachableAtFirst fake(lScene(), model, 1, 0.02);
  const VoxelSet region = lRegion(fake.truth());
  presetKnownExcept(fake, region);
  ViewpointSelector selector(model, CameraIntrinsics::wristCamera(), params(5));
  SensingParams sp;
  sp.view_retries = 2;
  const SensingResult r = regionSensing(selector, fake, region, sp);
  EXPECT_EQ(r.reason, StopReason::kBackendFailure);
  EXPECT_EQ(fake.refused, 1);
  EXPECT_TRUE(r.views.empty());
  EXPECT_EQ(fake.map().coverage(region), 0.0);
}

TEST(Sensing, ViewsThatCannotBeReachedBeyondTheRetriesEndTheLoop) {
  const RefusingIas ias(1000);
  const SensingResult& r = ias.result;
  EXPECT_EQ(r.reason, StopReason::kBackendFailure);
  EXPECT_NE(r.message.find("route to the view refused"), std::string::npos) << r.message;
  EXPECT_EQ(ias.fake.refused, ias.sp.view_retries + 1);
  EXPECT_TRUE(r.views.empty());
}
