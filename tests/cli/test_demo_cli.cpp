// `fourws demo`, the main job: the bundled default run on the MuJoCo plant writes its whole
// report folder (plots, animation, CSVs, summary), and bad input is a usage error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "fourws/planning/path_planner.hpp"

namespace fs = std::filesystem;

namespace {

int runDemo(const std::vector<std::string>& args) {
  CLI::App app;
  int code = -1;
  fourws::cli::addDemoCommand(app, code);
  std::vector<const char*> argv{"fourws", "demo"};
  for (const auto& a : args) argv.push_back(a.c_str());
  app.parse(static_cast<int>(argv.size()), argv.data());
  return code;
}

std::string head(const fs::path& file, std::size_t n) {
  std::ifstream f(file, std::ios::binary);
  std::string s(n, '\0');
  f.read(s.data(), static_cast<std::streamsize>(n));
  return s;
}

TEST(DemoCommand, WritesTheReportOfTheMujocoRun) {
  const fs::path out = fs::temp_directory_path() / "fourws_demo_test";
  fs::remove_all(out);
  ASSERT_EQ(runDemo({"--out", out.string(), "--quiet"}), 0);
  for (const char* f : {"report.md", "summary.json", "path.csv", "trajectory.csv",
                        "measurements.csv", "commands.csv", "plan.png", "run.png", "run.gif"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_EQ(head(out / "run.gif", 6), "GIF89a");
  EXPECT_EQ(head(out / "run.png", 4), "\x89PNG");
  std::ifstream js(out / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["plant"], "mujoco");
  EXPECT_EQ(j["sensors"], "default");
  const nlohmann::json& m = j["metrics"];
  EXPECT_TRUE(m["finished"].get<bool>());
  EXPECT_EQ(m["limit_violations"].get<long>(), 0);
  EXPECT_LT(m["max_cross_track"].get<double>(), 0.03);
  EXPECT_GT(m["friction_utilization_max"].get<double>(), 0.0);
  EXPECT_GT(j["plan"]["length"].get<double>(), j["plan"]["lower_bound"].get<double>() - 1e-9);
  // Planned by the default work counts, within their guard: a path anyone can plan again.
  EXPECT_TRUE(j["plan"]["repeatable"].get<bool>());
  EXPECT_GT(j["plan"]["planner_polls"].get<long>(), fourws::planning::PlanWork{}.planner_polls);
  EXPECT_LE(j["plan"]["planner_polls"].get<long>(), fourws::planning::PlanWork{}.planner_polls + 3);
  std::ifstream md(out / "report.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("![animation"), std::string::npos);
  EXPECT_NE(text.find("mujoco plant"), std::string::npos);
  fs::remove_all(out);
}

TEST(DemoCommand, BadInputIsAUsageError) {
  EXPECT_THROW(runDemo({"--scenario", "nowhere", "--out", "x"}), std::invalid_argument);
  EXPECT_THROW(runDemo({"--plant", "gazebo"}), CLI::ValidationError);
  EXPECT_THROW(runDemo({"--sensors", "perfect"}), CLI::ValidationError);
  EXPECT_THROW(runDemo({"--work", "5,x", "--out", "x"}), std::invalid_argument);
  EXPECT_THROW(runDemo({"--work", "0,10", "--out", "x"}), std::invalid_argument);
  EXPECT_THROW(runDemo({"--work", "5", "--out", "x"}), std::invalid_argument);
  EXPECT_THROW(runDemo({"--clock", "--work", "5,5", "--out", "x"}), std::invalid_argument);
}

}  // namespace
