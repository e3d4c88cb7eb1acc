// IAS and DIAS through the simulator camera and the fusion core, on the seeded generated scenes.
#include <gtest/gtest.h>

#include "retrieval_core/scene_generator.h"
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
