// IAS and DIAS through the simulator camera and the fusion core, on the seeded generated scenes.
#include <gtest/gtest.h>

#include "retrieval_core/scene_generator.h"
#include "viewpoint_selection/viewpoint_selector.h"
#include "sim_fusion_sensing.h"

using namespace viewpoint_selection;
using retrieval_core::CameraIntrinsics;
using retrieval_core::SceneSize;
using retrieval_core::UR5eModel;

namespace {
SelectorParams params(uint64_t seed) {
  SelectorParams p;
  p.sampler.candidates = 60;
  p.ray_cols = 48;
  p.ray_rows = 27;
  p.seed = seed;
  return p;
}
}  // namespace

TEST(SimIAS, FindsTheTargetInEveryGeneratedSceneWithinTheCap) {
  const UR5eModel model;
  SensingParams sp;
  sp.max_views = 10;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const auto scene = retrieval_core::generateScene(seed, seed % 2 ? SceneSize::kSmall : SceneSize::kLarge, retrieval_core::SceneStyle::kEasy);
    SimFusionSensing backend(scene, model);
    ViewpointSelector selector(model, CameraIntrinsics::wristCamera(), params(seed));
    const SensingResult r = runIAS(selector, backend, sp);
    EXPECT_EQ(r.reason, StopReason::kTargetDetected) << "scene " << seed << ": " << r.message;
    EXPECT_TRUE(backend.targetDetected());
    EXPECT_GE(r.views.size(), 1u);
    EXPECT_LE(static_cast<int>(r.views.size()), sp.max_views);
    EXPECT_EQ(backend.collisions(), 0);
  }
}

TEST(SimDIAS, EndsWithCoverageAndAStatedReason) {
  const UR5eModel model;
  SensingParams sp;
  sp.max_views = 12;
  const auto scene = retrieval_core::generateScene(31, SceneSize::kLarge, retrieval_core::SceneStyle::kEasy);
  SimFusionSensing backend(scene, model);
  ViewpointSelector selector(model, CameraIntrinsics::wristCamera(), params(31));
  const SensingResult r = runDIAS(selector, backend, sp);
  EXPECT_TRUE(r.reason == StopReason::kCoverageReached || r.reason == StopReason::kGainBelowMinimum)
      << stopReasonName(r.reason) << ": " << r.message;
  EXPECT_FALSE(r.message.empty());
  EXPECT_DOUBLE_EQ(r.coverage, backend.map().coverage());
  EXPECT_GT(r.coverage, 0.5);
  if (r.reason == StopReason::kCoverageReached) {
    EXPECT_GE(r.coverage, sp.coverage_goal);
  }
  EXPECT_EQ(backend.collisions(), 0);
  std::printf("DIAS: %zu views, coverage %.3f, %s (%s)\n", r.views.size(), r.coverage, stopReasonName(r.reason),
              r.message.c_str());
}

// Points of the target fusion holds, listed or glimpsed.
size_t targetPoints(const retrieval_core::WorldModel& map) {
  size_t n = 0;
  for (const auto* list : {&map.objects, &map.glimpses})
    for (const retrieval_core::ObjectEstimate& e : *list) n += e.model.target ? e.num_points : 0;
  return n;
}

// Paper scenes whose first IAS view glimpses the target without seeing enough of it: a second view
// aimed at the glimpse sees more of the target than the best coverage view does, and IAS that looks
// at glimpses needs fewer views in all than IAS that keeps to coverage.
TEST(SimIAS, AGlimpsedTargetIsLookedAtNext) {
  const UR5eModel model;
  int glimpsed = 0, views[2] = {0, 0};
  size_t second_view_points[2] = {0, 0};
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const auto scene = retrieval_core::generateScene(seed, seed % 2 ? SceneSize::kSmall : SceneSize::kLarge,
                                                     retrieval_core::SceneStyle::kPaper);
    bool first_glimpsed = false;
    for (bool aim : {false, true}) {
      SensingParams sp;
      sp.max_views = 1;
      sp.aim_at_glimpses = aim;
      SimFusionSensing backend(scene, model);
      ViewpointSelector selector(model, CameraIntrinsics::wristCamera(), params(seed));
      runIAS(selector, backend, sp);  // the same first view both ways
      first_glimpsed = !backend.targetDetected() && !backend.map().glimpses.empty();
      if (!first_glimpsed) break;
      runIAS(selector, backend, sp);
      second_view_points[aim] += targetPoints(backend.map());
      sp.max_views = 10;
      const SensingResult rest = runIAS(selector, backend, sp);
      EXPECT_EQ(rest.reason, StopReason::kTargetDetected) << "scene " << seed << ": " << rest.message;
      views[aim] += 2 + static_cast<int>(rest.views.size());
    }
    glimpsed += first_glimpsed;
  }
  std::printf("%d scenes glimpsed at the first view: after the second, %zu target points by coverage, %zu aimed; "
              "IAS views %d by coverage, %d aimed\n", glimpsed, second_view_points[0], second_view_points[1], views[0], views[1]);
  ASSERT_GE(glimpsed, 3) << "too few scenes whose first view glimpses the target";
  EXPECT_GT(second_view_points[1], second_view_points[0]);
  EXPECT_LT(views[1], views[0]);
}
