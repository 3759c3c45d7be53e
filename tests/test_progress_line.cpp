// The progress line of long commands: its text, at most four redraws a second, cleared at the
// end, and silent when disabled (a pipe, --json).
#include <gtest/gtest.h>

#include <sstream>

#include "app/cli/progress_line.hpp"

namespace omnicaster {
namespace {

TEST(ProgressLine, SaysDoneTotalRateAndTimeLeft) {
  EXPECT_EQ(ProgressLine::text("render tour.toml", 120, 900, "frames", 4.0),
            "render tour.toml: 120/900 frames, 30 frames/s, 26 s left");
  EXPECT_EQ(ProgressLine::text("simulate a.toml", 0, 1000, "steps", 0.0),
            "simulate a.toml: 0/1000 steps, 0 steps/s");
  EXPECT_EQ(ProgressLine::text("x", 10, 10, "steps", 2.0), "x: 10/10 steps, 5 steps/s");
  EXPECT_EQ(ProgressLine::text("x", 18800, 20000, "steps", 1.0),
            "x: 18800/20000 steps, 18800 steps/s, 0 s left");
}

TEST(ProgressLine, RedrawsAFewTimesASecondInPlaceAndClearsAtTheEnd) {
  std::ostringstream err;
  double now = 100.0;
  {
    ProgressLine line("work", 100, "items", true, err, [&] { return now; });
    line.update(1);  // no time has passed: nothing yet
    EXPECT_EQ(err.str(), "");
    now += 0.3;
    line.update(10);
    EXPECT_EQ(err.str(), "\rwork: 10/100 items, 33.3 items/s, 3 s left\033[K");
    now += 0.1;  // too soon to redraw
    line.update(20);
    EXPECT_EQ(err.str().find("20/100"), std::string::npos);
    now += 0.2;
    line.update(30);
    EXPECT_NE(err.str().find("\rwork: 30/100 items"), std::string::npos);
  }
  // the destructor cleared the line, and the text never ends a line
  EXPECT_TRUE(err.str().ends_with("\r\033[K"));
  EXPECT_EQ(err.str().find('\n'), std::string::npos);
}

TEST(ProgressLine, DisabledPrintsNothing) {
  std::ostringstream err;
  double now = 0.0;
  {
    ProgressLine line("work", 100, "items", false, err, [&] { return now; });
    for (int k = 0; k < 100; ++k) {
      now += 1.0;
      line.update(k);
    }
  }
  EXPECT_EQ(err.str(), "");
}

}  // namespace
}  // namespace omnicaster
