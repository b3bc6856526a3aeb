// `fourws plan --out`: the path CSV it writes reads back with every yaw in (-pi, pi], so that
// `fourws track` of the plan never has to wrap one (it did for yaw = pi, printed with 10 digits
// as 3.141592654).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "fourws/angles.hpp"

namespace fs = std::filesystem;

namespace {

int runPlan(const std::vector<std::string>& args) {
  CLI::App app;
  int code = -1;
  fourws::cli::addPlanCommand(app, code);
  std::vector<const char*> argv{"fourws", "plan"};
  for (const auto& a : args) argv.push_back(a.c_str());
  app.parse(static_cast<int>(argv.size()), argv.data());
  return code;
}

}  // namespace

TEST(PlanCommand, PathCsvKeepsAYawOfPiInRange) {
  const fs::path out = fs::temp_directory_path() / "fourws_plan_test_pi.csv";
  fs::remove(out);
  // Facing -x (yaw pi) the whole way: --heading fixed keeps the start's heading.
  ASSERT_EQ(runPlan({"--map", std::string(FOURWS_TEST_MAPS) + "/open_field.yaml", "--start",
                     "2,2,3.141592653589793", "--goal", "6,2,3.141592653589793", "--heading",
                     "fixed", "--time", "0.3", "--seed", "1", "--out", out.string(), "--quiet"}),
            0);
  std::ifstream f(out);
  std::string line;
  ASSERT_TRUE(std::getline(f, line));
  EXPECT_EQ(line, "x,y,yaw");
  int rows = 0, at_pi = 0;
  while (std::getline(f, line)) {
    const double yaw = std::strtod(line.substr(line.rfind(',') + 1).c_str(), nullptr);
    EXPECT_GT(yaw, -fourws::kPi) << line;
    EXPECT_LE(yaw, fourws::kPi) << line;
    at_pi += yaw == fourws::kPi;
    ++rows;
  }
  EXPECT_GT(rows, 2);
  EXPECT_GT(at_pi, 0);  // the case this is about: a yaw of exactly pi
  fs::remove(out);
}
