// Segmentation (label field, clustering), primitive fitting from partial views, object tracking.
#include <gtest/gtest.h>

#include <cmath>

#include "octomap_fusion/cloud_filter.h"
#include "octomap_fusion/object_tracker.h"
#include "octomap_fusion/primitive_fit.h"
#include "octomap_fusion/segmentation.h"
#include "retrieval_core/random.h"
#include "synthetic_camera.h"

using namespace octomap_fusion;
using retrieval_core::Scene;
using retrieval_core::SceneObject;
using retrieval_core::ShapeType;

namespace {

Scene twoObjects() {
  Scene s;
  s.cabinet.depth = 0.6;
  s.cabinet.width = 0.8;
  s.cabinet.height = 0.4;
  SceneObject can;
  can.name = "can";
  can.cls = "soup_can";
  can.shape = ShapeType::kCylinder;
  can.size = {0.068, 0.068, 0.10};
  can.pose = {0.25, 0.12, 0.0};
  SceneObject box;
  box.name = "crackers";
  box.cls = "cracker_box";
  box.shape = ShapeType::kBox;
  box.size = {0.16, 0.06, 0.21};
  box.pose = {0.35, -0.12, 0.5};
  s.objects = {can, box};
  return s;
}

// One view from in front of the opening, above the objects (a partial view: backs unseen).
FilteredCloud view(const Scene& s, bool labels = true) {
  const Eigen::Isometry3d sensor = octomap_fusion_test::lookAt({-0.15, 0.0, 0.35}, {0.3, 0.0, 0.05});
  retrieval_core::LabelledCloud cloud = octomap_fusion_test::render(s, sensor);
  if (!labels) cloud.labels.clear();
  return filterCloud(cloud, sensor, s.cabinet, {});
}

double yawDiffModQuarter(double a, double b) { return std::abs(std::remainder(a - b, M_PI / 2)); }

}  // namespace

TEST(Segmentation, ByLabelSplitsObjectsAndDropsWalls) {
  const Scene s = twoObjects();
  const auto segs = segmentByLabel(view(s));
  ASSERT_EQ(segs.size(), 2u);
  ASSERT_TRUE(segs.count(1) && segs.count(2));
  for (const auto& p : segs.at(1)) EXPECT_LT(std::hypot(p.x() - 0.25, p.y() - 0.12), 0.035 + 1e-3);
  for (const auto& p : segs.at(2)) EXPECT_LT(std::hypot(p.x() - 0.35, p.y() + 0.12), 0.09);
}

// A segmentation network's stray labels: a share of the box's returns given the can's label,
// scattered over the box (seeded, so the same pixels every run).
FilteredCloud withStrayLabels(FilteredCloud f, double share) {
  retrieval_core::Random rng(11);
  for (size_t i = 0; i < f.ends.size(); ++i)
    if (f.hit[i] && f.labels[i] == 2 && rng.uniform() < share) f.labels[i] = 1;
  return f;
}

size_t onTheBox(const Points& pts) {
  size_t n = 0;
  for (const auto& p : pts) n += std::hypot(p.x() - 0.35, p.y() + 0.12) < 0.09;
  return n;
}

TEST(Segmentation, StrayLabelsScatteredOverAnotherObjectAreVotedBack) {
  const Scene s = twoObjects();
  const FilteredCloud clean = view(s);
  const FilteredCloud stray = withStrayLabels(clean, 0.05);
  const auto kept_all = segmentByLabel(stray, LabelVoteParams{0.0});
  ASSERT_TRUE(kept_all.count(1));
  ASSERT_GT(onTheBox(kept_all.at(1)), 20u) << "the test's stray labels reach the can's segment without the vote";

  const auto segs = segmentByLabel(stray);
  ASSERT_TRUE(segs.count(1) && segs.count(2));
  EXPECT_EQ(onTheBox(segs.at(1)), 0u);
  for (const auto& p : segs.at(1)) EXPECT_LT(std::hypot(p.x() - 0.25, p.y() - 0.12), 0.035 + 1e-3);
  // The stray returns are the box's again, and the can keeps its own.
  EXPECT_EQ(segs.at(1).size(), segmentByLabel(clean, LabelVoteParams{0.0}).at(1).size());
  EXPECT_EQ(segs.at(2).size(), segmentByLabel(clean, LabelVoteParams{0.0}).at(2).size());
  // So the can is fitted as without the stray labels.
  const PrimitiveFit f = fitPrimitive(segs.at(1), ShapeType::kCylinder);
  ASSERT_TRUE(f.valid);
  EXPECT_NEAR(f.model.pose.x, 0.25, 0.01);
  EXPECT_NEAR(f.model.pose.y, 0.12, 0.01);
  EXPECT_NEAR(f.model.radius(), 0.034, 0.01);
}

TEST(Segmentation, ClusteringWithoutLabelsFindsEachObject) {
  const Scene s = twoObjects();
  const FilteredCloud f = view(s, false);
  EXPECT_FALSE(f.has_labels);
  EXPECT_TRUE(segmentByLabel(f).empty());
  const auto clusters = clusterEuclidean(f, {});
  ASSERT_EQ(clusters.size(), 2u);
  int near_can = 0, near_box = 0;
  for (const auto& c : clusters) {
    Eigen::Vector3f m = Eigen::Vector3f::Zero();
    for (const auto& p : c) m += p;
    m /= c.size();
    near_can += std::hypot(m.x() - 0.25, m.y() - 0.12) < 0.05;
    near_box += std::hypot(m.x() - 0.35, m.y() + 0.12) < 0.08;
  }
  EXPECT_EQ(near_can, 1);
  EXPECT_EQ(near_box, 1);
}

TEST(PrimitiveFit, CylinderFromPartialViewWithinOneCentimetre) {
  const Scene s = twoObjects();
  const auto pts = segmentByLabel(view(s)).at(1);
  const PrimitiveFit f = fitPrimitive(pts);  // shape chosen by residual
  ASSERT_TRUE(f.valid);
  EXPECT_EQ(f.model.shape, ShapeType::kCylinder);
  EXPECT_NEAR(f.model.pose.x, 0.25, 0.01);
  EXPECT_NEAR(f.model.pose.y, 0.12, 0.01);
  EXPECT_NEAR(f.model.radius(), 0.034, 0.01);
  EXPECT_NEAR(f.model.height(), 0.10, 0.01);
  const double seen = seenFraction(f.model, pts);
  EXPECT_GT(seen, 0.3);  // front half and top
  EXPECT_LT(seen, 0.9);  // not the back
}

TEST(PrimitiveFit, BoxFromPartialViewWithinOneCentimetre) {
  const Scene s = twoObjects();
  const auto pts = segmentByLabel(view(s)).at(2);
  const PrimitiveFit f = fitPrimitive(pts);
  ASSERT_TRUE(f.valid);
  EXPECT_EQ(f.model.shape, ShapeType::kBox);
  EXPECT_NEAR(f.model.pose.x, 0.35, 0.01);
  EXPECT_NEAR(f.model.pose.y, -0.12, 0.01);
  EXPECT_NEAR(f.model.height(), 0.21, 0.01);
  // Yaw and sizes are defined up to quarter turns (sizes swap).
  EXPECT_LT(yawDiffModQuarter(f.model.pose.yaw, 0.5), 0.05);
  const bool swapped = std::abs(std::remainder(f.model.pose.yaw - 0.5, M_PI)) > 0.5;
  EXPECT_NEAR(swapped ? f.model.size.y() : f.model.size.x(), 0.16, 0.01);
  EXPECT_NEAR(swapped ? f.model.size.x() : f.model.size.y(), 0.06, 0.01);
}

TEST(PrimitiveFit, AFlatFaceIsABoxNotAHugeCylinder) {
  // One long side face of a thin box (a straight line from above) and a strip of its top.
  std::vector<Eigen::Vector3f> pts;
  const float c = std::cos(0.8f), s = std::sin(0.8f);
  for (int i = 0; i <= 90; ++i)
    for (int k = 0; k <= 20; ++k) {
      const float u = -0.09f + 0.002f * i;
      pts.emplace_back(0.15f + c * u - s * 0.02f, -0.32f + s * u + c * 0.02f, 0.002f * k);  // the +y face
      if (k < 4) pts.emplace_back(0.15f + c * u - s * (0.02f - 0.005f * k), -0.32f + s * u + c * (0.02f - 0.005f * k), 0.04f);
    }
  const PrimitiveFit cyl = fitCylinder(pts);
  EXPECT_TRUE(!cyl.valid || cyl.model.radius() < 0.25);
  const PrimitiveFit f = fitPrimitive(pts);
  ASSERT_TRUE(f.valid);
  EXPECT_EQ(f.model.shape, ShapeType::kBox);
  EXPECT_LT(yawDiffModQuarter(f.model.pose.yaw, 0.8), 0.02);
}

TEST(PrimitiveFit, TooFewPointsIsInvalid) {
  EXPECT_FALSE(fitCylinder({{0.1f, 0.1f, 0.1f}}).valid);
  EXPECT_FALSE(fitBox({}).valid);
}

TEST(ObjectTracker, LabelTableGivesClassAndTargetNeedsEnoughSeen) {
  const Scene s = twoObjects();
  ObjectTracker t;
  t.setLabelTable({{1, {"can", "soup_can"}}, {2, {"crackers", "cracker_box"}}});
  t.setTarget("crackers");
  TrackerParams strict;
  strict.target_seen_fraction = 0.99;  // nobody sees the back of a box from the front
  ObjectTracker picky(strict);
  picky.setLabelTable({{1, {"can", "soup_can"}}, {2, {"crackers", "cracker_box"}}});
  picky.setTarget("crackers");
  const FilteredCloud f = view(s);
  t.update(f);
  picky.update(f);
  const auto est = t.estimates();
  ASSERT_EQ(est.size(), 2u);
  EXPECT_EQ(est[0].model.cls, "soup_can");
  EXPECT_EQ(est[1].model.cls, "cracker_box");
  EXPECT_TRUE(est[1].model.target);
  EXPECT_FALSE(est[0].model.target);
  const auto few = picky.estimates();
  ASSERT_EQ(few.size(), 1u);  // the target is held back until enough of it is seen
  EXPECT_EQ(few[0].label, 1);
  t.setTarget("soup_can");  // changing the target re-flags what is known
  const auto now = t.estimates();
  ASSERT_EQ(now.size(), 2u);
  EXPECT_TRUE(now[0].model.target);
  EXPECT_FALSE(now[1].model.target);
}

// A target seen too little to be reported is a glimpse: not among the objects, but where IAS looks
// next; once reported it is no longer one, and other objects never are.
TEST(ObjectTracker, ATargetSeenTooLittleIsAGlimpse) {
  const Scene s = twoObjects();
  TrackerParams strict;
  strict.target_seen_fraction = 0.99;
  ObjectTracker t(strict);
  t.setLabelTable({{1, {"can", "soup_can"}}, {2, {"crackers", "cracker_box"}}});
  t.setTarget("crackers");
  EXPECT_TRUE(t.glimpses().empty());
  t.update(view(s));
  ASSERT_EQ(t.estimates().size(), 1u);
  const auto glimpses = t.glimpses();
  ASSERT_EQ(glimpses.size(), 1u);
  EXPECT_EQ(glimpses[0].label, 2);
  EXPECT_TRUE(glimpses[0].model.target);
  EXPECT_LT(glimpses[0].seen_fraction, strict.target_seen_fraction);
  EXPECT_GT(glimpses[0].model.size.minCoeff(), 0.0);
  EXPECT_EQ(glimpses[0].num_points, t.points(2)->size());
  t.setTarget("soup_can");  // the glimpse follows the target: the box is an object again
  const auto now = t.glimpses();
  ASSERT_EQ(now.size(), 1u);
  EXPECT_EQ(now[0].label, 1);
  EXPECT_EQ(t.estimates().size(), 1u);
  ObjectTracker lenient;
  lenient.setLabelTable({{1, {"can", "soup_can"}}, {2, {"crackers", "cracker_box"}}});
  lenient.setTarget("crackers");
  lenient.update(view(s));
  EXPECT_EQ(lenient.estimates().size(), 2u);
  EXPECT_TRUE(lenient.glimpses().empty());
}

TEST(ObjectTracker, ATargetOnceReportedStaysWhenALaterFitCoversLessOfIt) {
  const Scene s = twoObjects();
  const std::map<uint32_t, LabelInfo> labels{{1, {"can", "soup_can"}}, {2, {"crackers", "cracker_box"}}};
  const FilteredCloud front = view(s);
  ObjectTracker probe;
  probe.setLabelTable(labels);
  probe.update(front);
  const double first = probe.find(2)->seen_fraction;
  ASSERT_GT(first, 0.0);

  TrackerParams params;
  params.target_seen_fraction = first;  // the first view just reports the target
  ObjectTracker t(params);
  t.setLabelTable(labels);
  t.setTarget("crackers");
  t.update(front);
  ASSERT_EQ(t.estimates().size(), 2u);
  // A column of the box's returns far behind it: the fit grows to hold it, and the larger box is
  // seen on a smaller share of its surface.
  FilteredCloud column;
  column.origin = front.origin;
  column.has_labels = true;
  for (double z = 0.005; z < 0.2; z += 0.002) {
    column.ends.emplace_back(0.52f, -0.12f, static_cast<float>(z));
    column.labels.push_back(2);
    column.hit.push_back(1);
  }
  t.update(column);
  ASSERT_LT(t.find(2)->seen_fraction, first) << "the test's column must make the fit cover less of the box";
  const auto est = t.estimates();
  ASSERT_EQ(est.size(), 2u);
  EXPECT_TRUE(est[1].model.target);
  // A target is still held back until enough of it is seen, whatever the views did before.
  TrackerParams strict;
  strict.target_seen_fraction = 0.99;
  ObjectTracker picky(strict);
  picky.setLabelTable(labels);
  picky.update(front);
  picky.update(column);
  picky.setTarget("crackers");
  EXPECT_EQ(picky.estimates().size(), 1u);
}

TEST(ObjectTracker, ALateLabelTableRenamesKnownObjects) {
  const Scene s = twoObjects();
  ObjectTracker t;
  t.update(view(s));
  EXPECT_EQ(t.find(2)->model.cls, "unknown");
  t.setLabelTable({{1, {"can", "soup_can"}}, {2, {"crackers", "cracker_box"}}});
  EXPECT_EQ(t.find(2)->model.cls, "cracker_box");
  EXPECT_EQ(t.find(2)->model.name, "crackers");
}

TEST(ObjectTracker, AccumulatesViewsWithoutPilingUpRepeats) {
  const Scene s = twoObjects();
  ObjectTracker t;
  const FilteredCloud f = view(s);
  t.update(f);
  const size_t once = t.find(1)->num_points;
  t.update(f);
  EXPECT_EQ(t.find(1)->num_points, once);  // the same view adds nothing
  const Eigen::Isometry3d side = octomap_fusion_test::lookAt({-0.1, 0.35, 0.3}, {0.3, 0.1, 0.05});
  t.update(filterCloud(octomap_fusion_test::render(s, side), side, s.cabinet, {}));
  EXPECT_GT(t.find(1)->num_points, once);
  EXPECT_GE(t.find(1)->seen_fraction, 0.3);
  EXPECT_NEAR(t.find(1)->model.pose.x, 0.25, 0.01);
}

TEST(ObjectTracker, ClustersWithoutLabelsJoinTheirTracks) {
  const Scene s = twoObjects();
  ObjectTracker t;
  t.update(view(s, false));
  t.update(view(s, false));
  const auto est = t.estimates();
  ASSERT_EQ(est.size(), 2u);  // the second view joined the same two tracks
  for (const auto& e : est) {
    EXPECT_EQ(e.model.cls, "unknown");
    EXPECT_GE(e.label, ObjectTracker::kFirstClusterLabel);  // never mistaken for a camera label
  }
}

// A cloud whose every point carries its own label (a broken segmentation network, or a hostile
// publisher) tracks at most max_tracks objects; the known ones keep being updated.
TEST(ObjectTracker, TracksAtMostMaxTracksObjects) {
  const Scene s = twoObjects();
  TrackerParams params;
  params.max_tracks = 3;
  params.label_vote.cell = 0.0;  // every return its own label, as the bound is tested on
  ObjectTracker t(params);
  t.update(view(s));  // labels 1 and 2
  FilteredCloud noisy = view(s);
  ASSERT_GT(noisy.labels.size(), 1000u);
  for (size_t i = 0; i < noisy.labels.size(); ++i) noisy.labels[i] = static_cast<uint32_t>(i + 10);
  noisy.labels[0] = ObjectTracker::kFirstClusterLabel + 5;  // a camera label in the clustering range
  t.update(noisy);
  size_t tracked = 0;
  for (uint32_t label = 1; label < noisy.labels.size() + 10; ++label) tracked += t.find(static_cast<int>(label)) != nullptr;
  EXPECT_EQ(tracked, 3u);  // 1, 2 and the first new label
  EXPECT_EQ(t.find(ObjectTracker::kFirstClusterLabel + 5), nullptr);
  EXPECT_GT(t.untracked(), 1000u);
  const size_t before = t.find(1)->num_points;
  const Eigen::Isometry3d side = octomap_fusion_test::lookAt({-0.1, 0.35, 0.3}, {0.3, 0.1, 0.05});
  t.update(filterCloud(octomap_fusion_test::render(s, side), side, s.cabinet, {}));
  EXPECT_GT(t.find(1)->num_points, before);  // a known object still grows when the tracker is full
}
