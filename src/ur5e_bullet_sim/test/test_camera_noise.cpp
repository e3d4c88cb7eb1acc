// Perception noise of the simulated camera: off by default, each kind at the level asked for, the
// same noisy clouds for the same seed, bad levels refused.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "sim_test_helpers.h"

using namespace ur5e_bullet_sim;
using retrieval_core::CameraIntrinsics;

namespace {

// The small scene seen from in front of the opening: both objects, floor and back wall in view.
std::unique_ptr<SimWorld> lookingIn() {
  const auto s = smallScene();
  auto world = makeWorld(s);
  world->setJoints(lookFrom(inCabinet(s, -0.15, 0.0, 0.30), inCabinet(s, 0.35, -0.1, 0.05)));
  return world;
}

// Exact and noisy images of one pose; the noisy one through capture's own path (applyNoise).
struct Pair {
  DepthImage exact, noisy;
};

Pair render(const CameraNoise& noise) {
  const auto world = lookingIn();
  const auto k = CameraIntrinsics::wristCamera(0.25);
  Pair p{world->render(k), world->render(k)};
  retrieval_core::Random random(noise.seed);
  applyNoise(noise, k, &random, &p.noisy);
  return p;
}

size_t returns(const DepthImage& image) {
  size_t n = 0;
  for (float z : image.depth) n += z > 0.0f;
  return n;
}

}  // namespace

TEST(CameraNoise, NoneByDefault) {
  const auto world = lookingIn();
  const auto k = CameraIntrinsics::wristCamera(0.25);
  EXPECT_FALSE(world->cameraNoise().any());
  const auto exact = toCloud(world->render(k), k, world->arm().cameraPose(world->joints()));
  const auto cloud = world->capture(k);
  ASSERT_EQ(cloud.points.size(), exact.points.size());
  EXPECT_EQ(cloud.labels, exact.labels);
  for (size_t i = 0; i < cloud.points.size(); ++i) EXPECT_EQ(cloud.points[i], exact.points[i]);
}

TEST(CameraNoise, DepthSigmaIsTheSpreadAlongEachRay) {
  CameraNoise noise;
  noise.depth_sigma = 0.005;
  noise.seed = 3;
  const Pair p = render(noise);
  double sum = 0.0, sum_sq = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < p.exact.depth.size(); ++i) {
    if (p.exact.depth[i] <= 0.0f) continue;
    ASSERT_GT(p.noisy.depth[i], 0.0f);  // 5 mm never leaves [min_range, max_range] here
    EXPECT_EQ(p.noisy.label[i], p.exact.label[i]);
    const double e = p.noisy.depth[i] - p.exact.depth[i];
    sum += e, sum_sq += e * e, ++n;
  }
  ASSERT_GT(n, 20000u);
  const double mean = sum / n, sd = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 2e-4);
  EXPECT_NEAR(sd, 0.005, 2.5e-4);
}

TEST(CameraNoise, DropoutLosesThatFractionOfReturns) {
  CameraNoise noise;
  noise.dropout = 0.3;
  const Pair p = render(noise);
  const size_t before = returns(p.exact), after = returns(p.noisy);
  ASSERT_GT(before, 20000u);
  EXPECT_NEAR(1.0 - static_cast<double>(after) / before, 0.3, 0.01);
  for (size_t i = 0; i < p.exact.depth.size(); ++i) {
    if (p.noisy.depth[i] <= 0.0f) continue;
    EXPECT_EQ(p.noisy.depth[i], p.exact.depth[i]);  // the returns kept are unchanged
  }
}

TEST(CameraNoise, LabelErrorsGiveObjectPixelsAnotherLabelOfTheImage) {
  CameraNoise noise;
  noise.label_error = 0.2;
  noise.seed = 11;
  const Pair p = render(noise);
  std::set<uint32_t> in_image;
  for (size_t i = 0; i < p.exact.depth.size(); ++i)
    if (p.exact.depth[i] > 0.0f) in_image.insert(p.exact.label[i]);
  ASSERT_EQ(in_image, (std::set<uint32_t>{0, 1, 2}));  // walls/floor and both objects in view
  size_t object_pixels = 0, changed = 0;
  for (size_t i = 0; i < p.exact.depth.size(); ++i) {
    if (p.exact.depth[i] <= 0.0f) continue;
    EXPECT_EQ(p.noisy.depth[i], p.exact.depth[i]);
    if (p.exact.label[i] == 0) {
      EXPECT_EQ(p.noisy.label[i], 0u);  // walls and floor keep theirs
      continue;
    }
    ++object_pixels;
    if (p.noisy.label[i] == p.exact.label[i]) continue;
    ++changed;
    EXPECT_TRUE(in_image.count(p.noisy.label[i]));
  }
  ASSERT_GT(object_pixels, 2000u);
  EXPECT_NEAR(static_cast<double>(changed) / object_pixels, 0.2, 0.02);
}

TEST(CameraNoise, SameSeedSameCloudsAnotherSeedOthers) {
  CameraNoise noise;
  noise.depth_sigma = 0.003;
  noise.dropout = 0.1;
  noise.label_error = 0.05;
  noise.seed = 42;
  const auto k = CameraIntrinsics::wristCamera(0.25);
  const auto a = lookingIn(), b = lookingIn();
  a->setCameraNoise(noise);
  b->setCameraNoise(noise);
  const auto a1 = a->capture(k), a2 = a->capture(k), b1 = b->capture(k), b2 = b->capture(k);
  ASSERT_EQ(a1.points.size(), b1.points.size());
  EXPECT_EQ(a1.labels, b1.labels);
  for (size_t i = 0; i < a1.points.size(); ++i) ASSERT_EQ(a1.points[i], b1.points[i]);
  ASSERT_EQ(a2.points.size(), b2.points.size());
  EXPECT_EQ(a2.labels, b2.labels);
  EXPECT_NE(a1.labels, a2.labels);  // the source moves on: a second capture is noisy anew

  noise.seed = 43;
  b->setCameraNoise(noise);  // restarts the source
  const auto c1 = b->capture(k);
  EXPECT_NE(c1.labels, a1.labels);
}

TEST(CameraNoise, NonsenseLevelsAreRefusedAndTheOldNoiseKept) {
  const auto world = lookingIn();
  CameraNoise good;
  good.dropout = 0.2;
  world->setCameraNoise(good);
  for (const auto& [sigma, dropout, label_error] : {std::tuple{-0.001, 0.0, 0.0},
                                                    {0.5, 0.0, 0.0},
                                                    {NAN, 0.0, 0.0},
                                                    {0.0, 1.5, 0.0},
                                                    {0.0, -0.1, 0.0},
                                                    {0.0, 0.0, 2.0},
                                                    {0.0, 0.0, NAN}}) {
    CameraNoise bad;
    bad.depth_sigma = sigma, bad.dropout = dropout, bad.label_error = label_error;
    EXPECT_FALSE(validate(bad).empty());
    EXPECT_THROW(world->setCameraNoise(bad), std::invalid_argument);
    EXPECT_EQ(world->cameraNoise().dropout, 0.2);
  }
}
