// retrieval_ros/params.h on a running parameter server: values and defaults taken, every value out
// of range refused with the parameter and the value named.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <functional>

#include "retrieval_ros/params.h"

using namespace retrieval_ros;

namespace {

std::string refusal(const std::function<void()>& read) {
  try {
    read();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Params, ValuesInRangeAndDefaultsAreTaken) {
  const ros::NodeHandle pnh("~");
  EXPECT_EQ(positiveParam(pnh, "count", 1), 3);
  EXPECT_DOUBLE_EQ(positiveParam(pnh, "fraction", 1.0), 0.25);
  EXPECT_DOUBLE_EQ(positiveParam(pnh, "not_set", 2.5), 2.5);
  EXPECT_EQ(paramAtLeast(pnh, "zero", 5, 0), 0);
  EXPECT_DOUBLE_EQ(paramInRange(pnh, "fraction", 0.5, 0.0, 1.0), 0.25);
  EXPECT_EQ(nonEmptyParam(pnh, "name", "x"), "cabinet");
  EXPECT_EQ(nonEmptyParam(pnh, "not_set", "fallback"), "fallback");
}

TEST(Params, OutOfRangeValuesAreRefusedNamingTheParameter) {
  const ros::NodeHandle pnh("~");
  EXPECT_EQ(refusal([&] { positiveParam(pnh, "zero", 1); }), "~zero must be > 0 (got 0)");
  EXPECT_EQ(refusal([&] { positiveParam(pnh, "negative", 1.0); }), "~negative must be > 0 (got -1.5)");
  EXPECT_EQ(refusal([&] { paramAtLeast(pnh, "zero", 5, 1); }), "~zero must be >= 1 (got 0)");
  EXPECT_EQ(refusal([&] { paramInRange(pnh, "negative", 0.5, 0.0, 1.0); }), "~negative must be in [0, 1] (got -1.5)");
  EXPECT_EQ(refusal([&] { nonEmptyParam(pnh, "empty", "x"); }), "~empty must be a non-empty string (got '')");
  // A default outside the range is refused too: the check is on the value used.
  EXPECT_NE(refusal([&] { positiveParam(pnh, "not_set", -1); }), "");
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "retrieval_ros_params_rostest");
  return RUN_ALL_TESTS();
}
