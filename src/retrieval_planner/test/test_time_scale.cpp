// RETRIEVAL_TIME_SCALE stretches every budget and time guard (cancel.h): this binary runs with a
// scale of 4, set before anything reads it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <thread>

#include "retrieval_planner/cancel.h"

using namespace retrieval_planner;

namespace {

const bool kScaleSet = setenv("RETRIEVAL_TIME_SCALE", "4", 1) == 0;

double secondsUntil(Clock::time_point t) { return std::chrono::duration<double>(t - Clock::now()).count(); }

TEST(TimeScale, IsReadFromTheEnvironment) {
  ASSERT_TRUE(kScaleSet);
  EXPECT_EQ(timeScale(), 4.0);
}

// A budget of 0.05 s lasts 0.2 s of real time, and says so in its own (scaled) seconds.
TEST(TimeScale, ABudgetLastsScaleTimesItsSeconds) {
  const Budget budget(0.05);
  EXPECT_GT(budget.remaining(), 0.04);
  EXPECT_LE(budget.remaining(), 0.05);
  while (!budget.expired()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_GE(budget.elapsed(), 0.2);
}

// The planners' guards (MotionPlanner's max_time, simplify_time) are deadlines made this way.
TEST(TimeScale, DeadlinesAreScaled) {
  EXPECT_GT(secondsUntil(deadlineAfter(1.0)), 3.9);
  EXPECT_LE(secondsUntil(deadlineAfter(1.0)), 4.0);
  EXPECT_LE(secondsUntil(deadlineAfter(-1.0)), 0.0);
  EXPECT_EQ(deadlineAfter(1e300), Clock::time_point::max());
  EXPECT_EQ(Budget(1e300).remaining(), 1e9);
}

// A value that is not a number from 1 to 1000 is refused with a message, and time runs as it is.
// (Each check runs in a fresh copy of this binary: the scale is read once per process.)
TEST(TimeScaleDeathTest, ABadValueIsRefusedAndOneIsUsed) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  for (const char* bad : {"fast", "0.5", "2000", "nan", "3x"}) {
    setenv("RETRIEVAL_TIME_SCALE", bad, 1);
    EXPECT_EXIT(std::exit(timeScale() == 1.0 ? 0 : 1), ::testing::ExitedWithCode(0),
                "RETRIEVAL_TIME_SCALE='.*' is not a number from 1 to 1000; using 1")
        << bad;
  }
  setenv("RETRIEVAL_TIME_SCALE", "4", 1);
}

}  // namespace
