// The progress line of long runs (track, replay, demo, bench track): its text and drawing.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "progress_line.hpp"

using fourws::cli::ProgressLine;

TEST(ProgressLine, FormatsPercentElapsedAndRemaining) {
  EXPECT_EQ(ProgressLine::format("track", 0.25, 3.0), "track   25%  elapsed 3.0 s  remaining 9.0 s");
  EXPECT_EQ(ProgressLine::format("track", 1.0, 12.34), "track  100%  elapsed 12.3 s  remaining 0.0 s");
  // Below 1 % the remaining time is not estimated.
  EXPECT_EQ(ProgressLine::format("replay", 0.005, 1.0), "replay    0%  elapsed 1.0 s  remaining ?");
  EXPECT_EQ(ProgressLine::format("b", 0.5, 100.0, "[3/6] circle ipopt"),
            "b   50%  elapsed 1 min 40 s  remaining 1 min 40 s  [3/6] circle ipopt");
}

TEST(ProgressLine, ClampsFractionsAndBadTimes) {
  EXPECT_EQ(ProgressLine::format("t", 2.0, 1.0), ProgressLine::format("t", 1.0, 1.0));
  EXPECT_EQ(ProgressLine::format("t", -1.0, 1.0), ProgressLine::format("t", 0.0, 1.0));
  EXPECT_EQ(ProgressLine::format("t", std::nan(""), 1.0), ProgressLine::format("t", 0.0, 1.0));
  EXPECT_EQ(ProgressLine::formatSeconds(std::numeric_limits<double>::infinity()), "?");
  EXPECT_EQ(ProgressLine::formatSeconds(-1.0), "?");
  EXPECT_EQ(ProgressLine::formatSeconds(59.9), "59.9 s");
  EXPECT_EQ(ProgressLine::formatSeconds(60.0), "1 min 00 s");
  EXPECT_EQ(ProgressLine::formatSeconds(3725.0), "62 min 05 s");
}

TEST(ProgressLine, DisabledWritesNothing) {
  std::ostringstream os;
  {
    ProgressLine bar("track", false, os);
    for (int k = 0; k <= 100; ++k) bar.update(0.01 * k);
  }
  EXPECT_TRUE(os.str().empty());
}

TEST(ProgressLine, DrawsInPlaceThrottledAndErasesItself) {
  std::ostringstream os;
  {
    ProgressLine bar("track", true, os);
    for (int k = 0; k < 1000; ++k) bar.update(0.0005 * k);  // fast updates: drawn once
    bar.update(1.0);                                         // the end is always drawn
  }
  const std::string s = os.str();
  std::size_t draws = 0;
  for (char c : s) draws += c == '\r';
  // First drawing, the 100 % drawing, the erasing (\r ... \r): at most a few in 1000 calls.
  EXPECT_GE(draws, 4u);
  EXPECT_LT(draws, 20u);
  EXPECT_NE(s.find("track    0%"), std::string::npos);
  EXPECT_NE(s.find("track  100%"), std::string::npos);
  EXPECT_EQ(s.find('\n'), std::string::npos);  // never scrolls the terminal
  EXPECT_EQ(s.back(), '\r');                   // the cursor is back at the start of a blank line
}
