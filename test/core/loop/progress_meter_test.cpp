#include "dtpp/core/loop/progress_meter.hpp"

#include <gtest/gtest.h>

namespace dtpp {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

TEST(ProgressMeter, ReportsAtMostOncePerPeriod) {
  const auto t0 = ProgressMeter::Clock::time_point{};
  ProgressMeter m(100, milliseconds(5000), t0);
  EXPECT_FALSE(m.update(1, t0 + seconds(1)));
  EXPECT_FALSE(m.update(4, t0 + milliseconds(4999)));
  const auto line = m.update(10, t0 + seconds(5));  // 10 steps in 5 s: 2 steps/s, 45 s left
  ASSERT_TRUE(line);
  EXPECT_EQ(*line, "step 10/100 (10%), 2 steps/s, about 45 s left");
  EXPECT_FALSE(m.update(11, t0 + seconds(9)));  // the next period starts at the last line
  ASSERT_TRUE(m.update(20, t0 + seconds(10)));
}

TEST(ProgressMeter, UnknownTotalAndDisabled) {
  const auto t0 = ProgressMeter::Clock::time_point{};
  ProgressMeter open(0, milliseconds(1000), t0);
  EXPECT_EQ(*open.update(8, t0 + seconds(2)), "step 8, 4 steps/s");
  ProgressMeter off(100, milliseconds(0), t0);
  EXPECT_FALSE(off.update(50, t0 + seconds(1000)));
}

}  // namespace
}  // namespace dtpp
