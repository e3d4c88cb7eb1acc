// Markers kept per topic the way RViz keeps them.
#include <gtest/gtest.h>

#include "retrieval_viz/marker_store.h"

using retrieval_ros::MarkerData;
using retrieval_viz::MarkerStore;

namespace {

MarkerData marker(const std::string& ns, int id, double size) {
  MarkerData m;
  m.ns = ns;
  m.id = id;
  m.scale = Eigen::Vector3d::Constant(size);
  return m;
}

}  // namespace

TEST(MarkerStore, AddReplacesDeleteRemovesDeleteAllEmptiesOneTopic) {
  MarkerStore s;
  s.add("/a", "cabinet", marker("cells", 0, 0.1));
  s.add("/a", "cabinet", marker("cells", 1, 0.1));
  s.add("/a", "world", marker("cells", 0, 0.3));  // same (ns, id): replaced, frame too
  s.add("/b", "world", marker("cells", 0, 0.2));
  ASSERT_EQ(s.size(), 3u);
  const auto all = s.all();
  EXPECT_EQ(all[0]->frame, "world");
  EXPECT_DOUBLE_EQ(all[0]->marker.scale.x(), 0.3);
  s.remove("/a", "cells", 1);
  s.remove("/a", "none", 7);  // unknown: nothing happens
  EXPECT_EQ(s.size(), 2u);
  s.clear("/a");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s.all()[0]->marker.scale.x(), 0.2);
}
