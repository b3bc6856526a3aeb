// The recorded-path reader: every bad-file check names the line and field; the accepted
// variants; each repair counted; random valid files read back exactly; random corruptions
// either parse to a path that keeps its invariants or throw std::invalid_argument.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fourws/angles.hpp"
#include "fourws/io/path_csv.hpp"
#include "fourws/io/recorded_path.hpp"

using fourws::Pose2;
using fourws::io::parseRecordedPath;
using fourws::io::RecordedPath;
using fourws::io::RecordedPathOptions;

namespace {

RecordedPathOptions paperOptions(bool repair = false) {
  RecordedPathOptions o = RecordedPathOptions::forRobot(fourws::RobotGeometry::paper(), fourws::RobotLimits::paper());
  o.repair = repair;
  return o;
}

std::string errorOf(const std::string& text, const RecordedPathOptions& o) {
  try {
    parseRecordedPath(text, "rec.csv", o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

struct BadCase {
  const char* name;
  std::string text;
  long line;            // 0: a whole-file error ("rec.csv: ...")
  const char* field;    // a substring the message must hold
  bool repairable;      // --repair turns the error into a fix
};

std::vector<BadCase> badCases() {
  using namespace std::string_literals;
  return {
      {"empty", "", 0, "empty", false},
      {"only_comments_and_blanks", "# recorded\n\n   \n", 0, "empty", false},
      {"no_header", "0,0,0\n1,0,0\n", 1, "no header", false},
      {"header_missing_yaw", "x,y\n0,0\n1,0\n", 1, "no column 'yaw'", false},
      {"header_missing_x_after_comment", "# drive 3\ny,yaw\n0,0\n", 2, "no column 'x'", false},
      {"header_unknown_column", "x,y,yaw,speed\n0,0,0,1\n", 1, "header column 4: unknown column 'speed'", false},
      {"header_duplicate_column", "x,y,yaw,x\n0,0,0,0\n", 1, "header column 4: 'x' appears twice", false},
      {"header_empty_column", "x,,y,yaw\n0,0,0,0\n", 1, "header column 2 is empty", false},
      {"header_only", "x,y,yaw\n\n", 0, "no data rows after the header (line 1)", false},
      {"row_too_few_fields", "x,y,yaw\n0,0,0\n0.1,0\n", 3, "2 fields, the header (line 1) has 3", false},
      {"row_trailing_comma", "x,y,yaw\n0,0,0,\n", 2, "4 fields", false},
      {"cell_not_a_number", "x,y,yaw\n0,0,0\n0.1,abc,0\n", 3, "field 'y' (column 2): 'abc' is not a number", false},
      {"cell_with_unit", "x,y,yaw\n0,0,0\n0.1m,0,0\n", 3, "field 'x' (column 1): '0.1m'", false},
      {"cell_empty", "x,y,yaw\n0,,0\n", 2, "field 'y' (column 2): '' is empty", false},
      {"cell_out_of_range", "x,y,yaw\n0,0,1e999\n", 2, "field 'yaw' (column 3): '1e999' is out of the range", false},
      {"cell_control_byte", "x,y,yaw\n0,0,0\n0\x01,0,0\n"s, 3, "'0\\x01' is not a number", false},
      {"cell_nul_byte", "x,y,yaw\n0,0,0\n0,\0,0\n"s, 3, "field 'y' (column 2): '\\x00'", false},
      {"nan", "x,y,yaw\n0,0,0\nnan,0,0\n0.1,0,0\n", 3, "field 'x' (column 1): 'nan' is not finite", true},
      {"inf_time", "x,y,yaw,t\n0,0,0,0\n0.1,0,0,inf\n0.2,0,0,1\n", 3, "field 't' (column 4): 'inf' is not finite", true},
      {"minus_inf_yaw", "t,x,y,yaw\n0,0,0,0\n1,0.1,0,-inf\n2,0.2,0,0\n", 3, "field 'yaw' (column 4)", true},
      {"repeated_time", "x,y,yaw,t\n0,0,0,0\n0.1,0,0,0.5\n0.2,0,0,0.5\n0.3,0,0,1\n", 4, "field 't' (column 4): '0.5' repeats the time of line 3", true},
      {"unsorted_time", "x,y,yaw,t\n0,0,0,0\n0.1,0,0,1\n0.2,0,0,0.5\n", 4, "field 't' (column 4): '0.5' is earlier than the time of line 3", false},
      {"duplicate_row", "x,y,yaw\n0,0,0\n0,0,0\n0.1,0,0\n", 3, "repeats line 2 exactly", true},
      {"speed_jump", "x,y,yaw,t\n0,0,0,0\n0.1,0,0,0.1\n2.1,0,0,1.1\n4.1,0,0,1.2\n", 4, "above the robot's 1.1 m/s", false},
      {"yaw_rate_jump", "x,y,yaw,t\n0,0,0,0\n0,0,1.5,0.1\n", 3, "rad/s", false},
      {"untimed_step_jump", "x,y,yaw\n0,0,0\n0.5,0,0\n1.6,0,0\n", 4, "a step of 1.1 m, longer than 1 m", false},
      {"untimed_yaw_jump", "x,y,yaw\n0,0,0\n0.1,0,1.0\n", 3, "yaw turns 57.3 deg", false},
      {"one_pose", "x,y,yaw\n1,2,0.5\n", 0, "fewer than two distinct poses (1 row(s))", false},
      {"two_equal_poses_within_rounding", "x,y,yaw\n1,2,0.5\n1.0000000000001,2,0.5\n", 0, "fewer than two distinct poses (2 row(s))", false},
      {"crlf_and_bom_line_numbers", "\xEF\xBB\xBFx,y,yaw\r\n0,0,0\r\n# note\r\n1,a,0\r\n", 4, "field 'y' (column 2): 'a'", false},
  };
}

}  // namespace

TEST(RecordedPathBadFiles, EachNamesItsLineAndField) {
  const auto opt = paperOptions();
  for (const BadCase& c : badCases()) {
    SCOPED_TRACE(c.name);
    const std::string msg = errorOf(c.text, opt);
    ASSERT_FALSE(msg.empty()) << "accepted";
    std::string prefix = "rec.csv: ";
    if (c.line > 0) prefix = "rec.csv:" + std::to_string(c.line) + ": ";
    EXPECT_EQ(msg.rfind(prefix, 0), 0u) << msg;
    EXPECT_NE(msg.find(c.field), std::string::npos) << msg;
  }
}

TEST(RecordedPathBadFiles, OnlyTheDocumentedProblemsAreRepairable) {
  const auto opt = paperOptions(true);
  for (const BadCase& c : badCases()) {
    SCOPED_TRACE(c.name);
    const std::string msg = errorOf(c.text, opt);
    if (c.repairable) {
      EXPECT_EQ(msg, "");
      const RecordedPath p = parseRecordedPath(c.text, "rec.csv", opt);
      EXPECT_EQ(p.repairs.total(), 1);
      EXPECT_NO_THROW(fourws::io::checkRecordedPathInvariants(p, opt));
    } else {
      EXPECT_NE(msg, "") << "--repair must not hide this problem";
    }
  }
}

TEST(RecordedPathBadFiles, MissingFileNamesIt) {
  try {
    fourws::io::readRecordedPath("/nonexistent/dir/rec.csv");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/dir/rec.csv: cannot open the path file");
  }
  try {
    fourws::io::readRecordedPath("/tmp");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "/tmp: is a directory, not a path file");
  }
}

TEST(RecordedPathAccepts, CrlfBomCommentsBlanksSpacesAndColumnOrder) {
  const std::string text =
      "\xEF\xBB\xBF# exported by some planner\r\n"
      "\r\n"
      " yaw , t,x ,y\r\n"
      "0, 0 ,0,0\r\n"
      "  # a comment between rows\r\n"
      "+0.1,0.5,0.2,-0.1\r\n"
      "0.2,1.5e0,4e-1,-.2\r\n"
      "\r\n\r\n\n";
  const RecordedPath p = parseRecordedPath(text, "rec.csv", paperOptions());
  ASSERT_EQ(p.poses.size(), 3u);
  ASSERT_TRUE(p.timed());
  EXPECT_EQ(p.lines, (std::vector<long>{4, 6, 7}));
  EXPECT_DOUBLE_EQ(p.poses[1].x, 0.2);
  EXPECT_DOUBLE_EQ(p.poses[1].y, -0.1);
  EXPECT_DOUBLE_EQ(p.poses[1].yaw, 0.1);
  EXPECT_DOUBLE_EQ(p.poses[2].y, -0.2);
  EXPECT_DOUBLE_EQ(p.times[2], 1.5);
  EXPECT_EQ(p.repairs.total(), 0);
  EXPECT_TRUE(p.warnings.empty());
}

TEST(RecordedPathAccepts, ExtraColumnsOnlyWhenAllowedAndThenWithAWarning) {
  const std::string text = "x,y,yaw,v\n0,0,0,fast\n0.1,0,0,1\n";
  RecordedPathOptions o = paperOptions();
  EXPECT_NE(errorOf(text, o), "");
  o.allow_extra_columns = true;
  const RecordedPath p = parseRecordedPath(text, "rec.csv", o);
  EXPECT_EQ(p.poses.size(), 2u);
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_NE(p.warnings[0].find("rec.csv:1: header column 4: column 'v' ignored"),
            std::string::npos);
}

TEST(RecordedPathAccepts, AnyFiniteYawIsWrappedCountedAndReported) {
  // 3.141593 is pi logged with 6 decimals (pi + 3.5e-7); -3.14159265359 a printed -pi; 3.3
  // simply past pi. None needs --repair.
  const RecordedPath p = parseRecordedPath(
      "x,y,yaw\n0,0,3.141593\n0.1,0,-3.14159265359\n0.2,0,3.3\n0.3,0,3\n", "rec.csv",
      paperOptions());
  ASSERT_EQ(p.poses.size(), 4u);
  EXPECT_NEAR(p.poses[0].yaw, 3.141593 - 2 * fourws::kPi, 1e-15);
  EXPECT_NEAR(p.poses[1].yaw, -3.14159265359 + 2 * fourws::kPi, 1e-15);
  EXPECT_NEAR(p.poses[2].yaw, 3.3 - 2 * fourws::kPi, 1e-15);
  EXPECT_EQ(p.poses[3].yaw, 3.0);
  EXPECT_EQ(p.wrapped_yaws, 3);
  EXPECT_EQ(p.repairs.total(), 0);
  ASSERT_EQ(p.warnings.size(), 1u);
  // The value is printed with every digit it has: 3.141593, not 3.14159.
  EXPECT_NE(p.warnings[0].find("rec.csv:2: 3 yaw value(s) outside (-pi, pi] wrapped into it "
                               "(the first: 3.141593 -> -3.1415923071795864)"),
            std::string::npos)
      << p.warnings[0];
  EXPECT_NO_THROW(fourws::io::checkRecordedPathInvariants(p, paperOptions()));

  // An unwrapped odometry heading, well past 2 pi.
  const RecordedPath q =
      parseRecordedPath("x,y,yaw\n0,0,6.5\n0.1,0,6.6\n", "odom.csv", paperOptions());
  EXPECT_NEAR(q.poses[0].yaw, 6.5 - 2 * fourws::kPi, 1e-15);
  EXPECT_NEAR(q.poses[1].yaw, 6.6 - 2 * fourws::kPi, 1e-15);
  EXPECT_EQ(q.wrapped_yaws, 2);
  for (const auto& pose : q.poses) EXPECT_TRUE(pose.yaw > -fourws::kPi && pose.yaw <= fourws::kPi);
}

TEST(RecordedPathRepairs, EachRepairIsCounted) {
  const std::string text =
      "x,y,yaw,t\n"
      "0,0,0,0\n"
      "0,0,0,0\n"          // duplicate row
      "0,0,0,0\n"          // duplicate row
      "0.1,0,0,0.5\n"
      "0.15,0,0,0.5\n"     // repeated time: dropped, the first row of t = 0.5 kept
      "nan,0,0,0.7\n"      // NaN
      "0.2,0,6.3,1\n"      // yaw wrapped: 6.3 - 2 pi
      "0.3,0,-6.2,1.5\n";  // yaw wrapped: -6.2 + 2 pi
  const RecordedPathOptions o = paperOptions(true);
  const RecordedPath p = parseRecordedPath(text, "rec.csv", o);
  EXPECT_EQ(p.repairs.duplicate_rows, 2);
  EXPECT_EQ(p.repairs.repeated_times, 1);
  EXPECT_EQ(p.repairs.non_finite_rows, 1);
  EXPECT_EQ(p.wrapped_yaws, 2);  // not a repair: always done
  EXPECT_EQ(p.repairs.total(), 4);
  ASSERT_EQ(p.poses.size(), 4u);
  EXPECT_EQ(p.lines, (std::vector<long>{2, 5, 8, 9}));
  EXPECT_DOUBLE_EQ(p.poses[1].x, 0.1);  // the first row of the repeated time
  EXPECT_NEAR(p.poses[2].yaw, 6.3 - 2 * fourws::kPi, 1e-12);
  EXPECT_NEAR(p.poses[3].yaw, -6.2 + 2 * fourws::kPi, 1e-12);
  EXPECT_NO_THROW(fourws::io::checkRecordedPathInvariants(p, o));
}

TEST(RecordedPathRepairs, RepairsThatLeaveTooLittleAreStillAnError) {
  const std::string msg = errorOf("x,y,yaw\n0,0,0\nnan,0,0\n0,0,0\n", paperOptions(true));
  EXPECT_EQ(msg, "rec.csv: fewer than two distinct poses (1 row(s) after the repairs): a path "
                 "needs a start and a different end");
}

TEST(RecordedPathLimits, ForRobotUsesSpeedAndYawRateLimits) {
  const fourws::RobotGeometry geometry = fourws::RobotGeometry::paper();
  const fourws::RobotLimits limits = fourws::RobotLimits::paper();
  const auto o = RecordedPathOptions::forRobot(geometry, limits, 0.25);
  const double p = geometry.p();
  EXPECT_DOUBLE_EQ(o.max_speed, 1.25 * limits.v_max);
  EXPECT_DOUBLE_EQ(o.max_yaw_rate,
                   1.25 * std::min(limits.v_max / p, std::sqrt(limits.mu * limits.g / p)));
  EXPECT_THROW(RecordedPathOptions::forRobot(geometry, limits, -0.1), std::invalid_argument);
  EXPECT_THROW(RecordedPathOptions::forRobot(geometry, limits, std::nan("")), std::invalid_argument);
  // Just below the limit passes, just above fails.
  const double v = 0.99 * o.max_speed, w = 0.99 * o.max_yaw_rate;
  char buf[256];
  std::snprintf(buf, sizeof buf, "x,y,yaw,t\n0,0,0,0\n%.17g,0,0,1\n%.17g,0,%.17g,2\n", v, v, w);
  EXPECT_EQ(errorOf(buf, o), "");
  std::snprintf(buf, sizeof buf, "x,y,yaw,t\n0,0,0,0\n%.17g,0,0,1\n", 1.01 * o.max_speed);
  EXPECT_NE(errorOf(buf, o).find("rec.csv:3: a jump from line 2"), std::string::npos);
}

// Random valid paths, written with random formatting, read back to the same numbers.
TEST(RecordedPathProperty, RandomFilesReadBackExactly) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> step(-0.3, 0.3), yaw(-0.5, 0.5), u(0.0, 1.0);
  const auto o = paperOptions();
  for (int trial = 0; trial < 300; ++trial) {
    const bool timed = trial % 2 == 1;
    const int n = 2 + static_cast<int>(u(rng) * 40);
    std::vector<Pose2> poses{{u(rng), u(rng), 0.0}};
    std::vector<double> times{u(rng) * 100};
    for (int k = 1; k < n; ++k) {
      const Pose2& b = poses.back();
      poses.push_back({b.x + step(rng), b.y + step(rng),
                       fourws::wrapToPi(b.yaw + yaw(rng) * 0.3)});
      times.push_back(times.back() + 0.5 + u(rng));
    }
    const std::string eol = trial % 3 == 0 ? "\r\n" : "\n";
    std::string text = trial % 5 == 0 ? "\xEF\xBB\xBF" : "";
    text += "# trial " + std::to_string(trial) + eol;
    text += timed ? "t, yaw ,x,y" + eol : "x,y,yaw" + eol;
    for (int k = 0; k < n; ++k) {
      char row[160];
      if (timed)
        std::snprintf(row, sizeof row, "%.17g, %.17g ,%.17g,%.17g", times[k], poses[k].yaw,
                      poses[k].x, poses[k].y);
      else
        std::snprintf(row, sizeof row, "%.17g,%.17g,%.17g", poses[k].x, poses[k].y,
                      poses[k].yaw);
      text += row + eol;
      if (u(rng) < 0.1) text += "# comment" + eol;
      if (u(rng) < 0.1) text += eol;
    }
    SCOPED_TRACE(text);
    const RecordedPath p = parseRecordedPath(text, "rec.csv", o);
    ASSERT_EQ(p.poses.size(), static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      EXPECT_EQ(p.poses[k].x, poses[k].x);
      EXPECT_EQ(p.poses[k].y, poses[k].y);
      EXPECT_EQ(p.poses[k].yaw, poses[k].yaw);
      if (timed) {
        EXPECT_EQ(p.times[k], times[k]);
      }
    }
    EXPECT_EQ(p.timed(), timed);
    EXPECT_NO_THROW(fourws::io::checkRecordedPathInvariants(p, o));
  }
}

// What writePathCsv writes reads back without a warning and to the same yaw, at the ends of
// (-pi, pi] too (12 digits turned a yaw of pi into 3.14159265359, above pi: wrapped, warned).
TEST(RecordedPathProperty, WrittenPathsReadBackWithoutWrapping) {
  const double pi = fourws::kPi;
  std::vector<Pose2> poses{{0.0, 0.0, pi}, {0.01, 0.0, std::nextafter(pi, 0.0)},
                           {0.02, 0.0, std::nextafter(-pi, 0.0)}, {0.03, 0.0, 0.0}};
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> yaw(-pi, pi);
  for (int k = 0; k < 200; ++k) poses.push_back({0.04 + 0.01 * k, 0.0, k % 2 ? yaw(rng) : pi - 1e-13 * k});
  std::ostringstream out;
  fourws::io::writePathCsv(out, poses);
  RecordedPathOptions o;  // the yaw jumps between rows are not the point here
  o.max_yaw_step = std::numeric_limits<double>::infinity();
  const RecordedPath p = parseRecordedPath(out.str(), "written.csv", o);
  EXPECT_EQ(p.wrapped_yaws, 0);
  EXPECT_TRUE(p.warnings.empty()) << p.warnings.front();
  ASSERT_EQ(p.poses.size(), poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) EXPECT_EQ(p.poses[k].yaw, poses[k].yaw) << k;
}

// Random byte corruptions of a valid file: a path that keeps the invariants, or an
// std::invalid_argument starting with the source name; never anything else.
TEST(RecordedPathProperty, CorruptedFilesParseOrThrowInvalidArgument) {
  const std::string base =
      "# recorded\nx,y,yaw,t\n0,0,0,0\n0.1,0,0.05,0.5\n0.2,0.01,0.1,1.0\n0.3,0.02,0.1,1.5\n";
  const char alphabet[] = ",\n\r#.-+e0123456789naifxyt \t\xEF\xBB\xBF";
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text = base;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % (text.size() + 1);
      const char ch = alphabet[rng() % (sizeof alphabet - 1)];
      switch (rng() % 3) {
        case 0: text.insert(at, 1, ch); break;
        case 1: if (at < text.size()) text.erase(at, 1); break;
        default: if (at < text.size()) text[at] = ch; break;
      }
    }
    for (const bool repair : {false, true}) {
      const RecordedPathOptions o = paperOptions(repair);
      try {
        const RecordedPath p = parseRecordedPath(text, "rec.csv", o);
        EXPECT_NO_THROW(fourws::io::checkRecordedPathInvariants(p, o)) << text;
      } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()).rfind("rec.csv", 0), 0u) << e.what();
      }
    }
  }
}
