// Bad robot files: each class of error gets a std::invalid_argument whose message starts with
// the file name and names the key (dotted path) and what is wrong. Table-driven, each case
// written to its own temp file and loaded with loadRobotConfig.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>

#include "fourws/config/robot_config.hpp"
#include "robot_test_util.hpp"

namespace fourws {
namespace {

const char* const kBase =
    "name: test\n"
    "L: 0.5\n"
    "W: 0.4\n"
    "footprint:\n"
    "  length: 0.6\n"
    "  width: 0.5\n"
    "  margin: 0.05\n"
    "v_max: 1.0\n"
    "mu: 0.6\n"
    "steer_rate_max: 2.0\n"
    "actuators:\n"
    "  preset: default\n";

struct BadCase {
  const char* what;
  const char* find;      // replaced (first occurrence) in kBase; "" = nothing replaced
  const char* replace;
  const char* append;    // appended to the text
  const char* key;       // "key 'KEY'" must be in the message; nullptr: a file-level error
  const char* fragment;  // must also be in the message
};

std::string makeText(const BadCase& c) {
  std::string s = kBase;
  if (*c.find) {
    const auto at = s.find(c.find);
    EXPECT_NE(at, std::string::npos) << c.what << ": bad test, '" << c.find << "' not in base";
    if (at != std::string::npos) s.replace(at, std::string(c.find).size(), c.replace);
  }
  return s + c.append;
}

const BadCase kCases[] = {
    // Missing required values.
    {"missing L", "L: 0.5\n", "", "", "L", "missing (required)"},
    {"missing W", "W: 0.4\n", "", "", "W", "missing"},
    {"missing footprint", "footprint:\n  length: 0.6\n  width: 0.5\n  margin: 0.05\n", "", "",
     "footprint", "missing"},
    {"missing footprint.length", "  length: 0.6\n", "", "", "footprint.length", "missing"},
    {"missing footprint.width", "  width: 0.5\n", "", "", "footprint.width", "missing"},
    {"missing v_max", "v_max: 1.0\n", "", "", "v_max", "missing"},
    {"missing mu", "mu: 0.6\n", "", "", "mu", "missing"},
    {"missing steer_rate_max", "steer_rate_max: 2.0\n", "", "", "steer_rate_max", "missing"},
    {"missing actuators", "actuators:\n  preset: default\n", "", "", "actuators", "missing"},
    {"missing actuators.preset", "  preset: default\n", "  steer_lag_tau: 0.1\n", "",
     "actuators.preset", "missing"},
    {"key without value", "L: 0.5", "L:", "", "L", "has no value"},
    {"key with null value", "L: 0.5", "L: ~", "", "L", "has no value"},
    {"optional key without value", "", "", "g:\n", "g", "has no value"},
    {"misspelt required key", "v_max: 1.0", "v_mx: 1.0", "", "v_max", "'v_mx' a misspelling"},
    {"misspelt nested key", "  length: 0.6", "  lenght: 0.6", "", "footprint.length",
     "misspelling"},
    // Unknown keys, anywhere.
    {"unknown top-level key", "", "", "colour: red\n", "colour", "unknown key"},
    {"unknown key suggests", "", "", "drive_acel_max: 1\n", "drive_acel_max",
     "did you mean 'drive_accel_max'"},
    {"unknown footprint key", "  margin: 0.05\n", "  margin: 0.05\n  height: 0.3\n", "",
     "footprint.height", "unknown key"},
    {"unknown actuators key", "", "", "  turbo: true\n", "actuators.turbo", "unknown key"},
    {"limit under actuators", "", "", "  steer_rate_max: 3\n", "actuators.steer_rate_max",
     "top level"},
    {"range under actuators", "", "", "  steer_range_min: -1\n", "actuators.steer_range_min",
     "top level"},
    {"unknown tracker key", "", "", "tracker:\n  speed: 3\n", "tracker.speed", "unknown key"},
    {"tracker.limits", "", "", "tracker:\n  limits: {v_max: 2}\n", "tracker.limits",
     "top level"},
    {"tracker.geometry", "", "", "tracker:\n  geometry: {L: 1}\n", "tracker.geometry", "L and W"},
    {"unknown weights key", "", "", "tracker:\n  weights:\n    speed: 1\n",
     "tracker.weights.speed", "unknown key"},
    {"unknown solver key", "", "", "tracker:\n  solver: {kind: ipopt}\n", "tracker.solver.kind",
     "unknown key"},
    {"duplicate key", "", "", "L: 0.6\n", "L", "duplicate key (first given on line 2)"},
    {"duplicate nested key", "  width: 0.5\n", "  width: 0.5\n  width: 0.7\n", "",
     "footprint.width", "duplicate"},
    // Wrong types.
    {"string for a number", "L: 0.5", "L: half", "", "L", "expected a number in m, got 'half'"},
    {"quoted number", "L: 0.5", "L: \"0.5\"", "", "L", "without quotes"},
    {"list for a number", "L: 0.5", "L: [0.5]", "", "L", "got a list of 1"},
    {"map for a number", "mu: 0.6", "mu: {value: 0.6}", "", "mu", "got a map"},
    {"decimal comma", "L: 0.5", "L: 0,5", "", "L", "expected a number"},
    {"hex number", "L: 0.5", "L: 0x10", "", "L", "expected a number"},
    {"number too large", "L: 0.5", "L: 1e999", "", "L", "out of the range"},
    {"trailing garbage", "v_max: 1.0", "v_max: 1.0m/s", "", "v_max", "expected a number"},
    {"footprint not a map", "footprint:\n  length: 0.6\n  width: 0.5\n  margin: 0.05\n",
     "footprint: 0.6\n", "", "footprint", "expected a map"},
    {"footprint a list", "footprint:\n  length: 0.6\n  width: 0.5\n  margin: 0.05\n",
     "footprint: [0.6, 0.5]\n", "", "footprint", "expected a map"},
    {"actuators not a map", "actuators:\n  preset: default\n", "actuators: default\n", "",
     "actuators", "expected a map"},
    {"tracker not a map", "", "", "tracker: fast\n", "tracker", "expected a map"},
    {"name a list", "name: test", "name: [a, b]", "", "name", "expected a name"},
    {"empty name", "name: test", "name: \"\"", "", "name", "must not be empty"},
    {"preset unknown", "  preset: default", "  preset: fast", "", "actuators.preset",
     "not a preset (ideal or default)"},
    {"preset a map", "  preset: default", "  preset: {a: 1}", "", "actuators.preset",
     "expected a name"},
    {"integer with fraction", "", "", "tracker:\n  solver: {horizon: 2.5}\n",
     "tracker.solver.horizon", "expected an integer"},
    {"integer overflow", "", "", "tracker:\n  solver: {max_iterations: 99999999999}\n",
     "tracker.solver.max_iterations", "out of range"},
    {"angle with bad degrees", "", "", "steer_range: [-90deg, ninetydeg]\n", "steer_range[1]",
     "expected an angle"},
    {"angle a map", "", "", "tracker:\n  resteer_angle: {deg: 30}\n", "tracker.resteer_angle",
     "expected an angle"},
    {"range not a list", "", "", "steer_range: 1.57\n", "steer_range", "a list of 2"},
    {"range of three", "", "", "steer_range: [-1, 0, 1]\n", "steer_range", "a list of 2"},
    {"range a map", "", "", "steer_range: {min: -1, max: 1}\n", "steer_range", "a list of 2"},
    {"bias of three", "", "", "  steer_bias: [0, 0, 0]\n", "actuators.steer_bias",
     "a list of 4"},
    // Non-physical values.
    {"negative L", "L: 0.5", "L: -0.5", "", "L", "= -0.5: must be > 0 m"},
    {"zero W", "W: 0.4", "W: 0", "", "W", "= 0: must be > 0 m"},
    {"NaN L", "L: 0.5", "L: .nan", "", "L", "NaN"},
    {"NaN spelled NaN", "mu: 0.6", "mu: .NaN", "", "mu", "NaN"},
    {"infinite L", "L: 0.5", "L: .inf", "", "L", "= inf: must be finite"},
    {"L in millimetres", "L: 0.5", "L: 500", "", "L", "not millimetres"},
    {"footprint shorter than L", "  length: 0.6", "  length: 0.45", "", "footprint.length",
     ">= L = 0.5 (the wheels would stick out of the body)"},
    {"footprint narrower than W", "  width: 0.5", "  width: 0.3", "", "footprint.width",
     ">= W = 0.4"},
    {"negative margin", "  margin: 0.05", "  margin: -0.01", "", "footprint.margin", ">= 0 m"},
    {"zero v_max", "v_max: 1.0", "v_max: 0", "", "v_max", "> 0 m/s"},
    {"infinite v_max", "v_max: 1.0", "v_max: .inf", "", "v_max", "finite"},
    {"negative mu", "mu: 0.6", "mu: -0.6", "", "mu", "> 0"},
    {"zero g", "", "", "g: 0\n", "g", "> 0 m/s^2"},
    {"negative steer rate", "steer_rate_max: 2.0", "steer_rate_max: -2", "", "steer_rate_max",
     "> 0 rad/s"},
    {"zero steer accel", "", "", "steer_accel_max: 0\n", "steer_accel_max", "> 0"},
    {"infinite drive accel", "", "", "drive_accel_max: .inf\n", "drive_accel_max", "finite"},
    {"range without 0 (above)", "", "", "steer_range: [0.1, 1]\n", "steer_range[0]",
     "must contain 0"},
    {"range without 0 (below)", "", "", "steer_range: [-1, -0.1]\n", "steer_range[1]",
     "must contain 0"},
    {"range below -pi", "", "", "steer_range: [-4, 1]\n", "steer_range[0]", "(-pi, 0]"},
    {"range exactly -pi", "", "", "steer_range: [-180deg, 90deg]\n", "steer_range[0]",
     "(-pi, 0]"},
    {"range above pi", "", "", "steer_range: [-1, 200deg]\n", "steer_range[1]", "[0, pi]"},
    {"empty range", "", "", "steer_range: [0, 0]\n", "steer_range[1]", "empty range"},
    {"NaN in range", "", "", "steer_range: [.nan, 1]\n", "steer_range[0]", "NaN"},
    {"infinite degrees", "", "", "steer_range: [-1, 1e308deg]\n", "steer_range[1]",
     "must be finite"},
    {"degrees out of range", "", "", "steer_range: [-1, 1e400deg]\n", "steer_range[1]",
     "expected an angle"},
    {"negative lag", "", "", "  steer_lag_tau: -0.1\n", "actuators.steer_lag_tau", ">= 0 s"},
    {"drive speed below v_max", "", "", "  drive_speed_max: 0.5\n", "actuators.drive_speed_max",
     ">= v_max = 1"},
    {"preset drive speed below v_max", "v_max: 1.0", "v_max: 2.0", "",
     "actuators.drive_speed_max", "the preset's"},
    {"zero drive speed", "", "", "  drive_speed_max: 0\n", "actuators.drive_speed_max", "> 0"},
    {"NaN bias", "", "", "  steer_bias: [0, 0, 0, .nan]\n", "actuators.steer_bias[3]", "NaN"},
    {"negative bias sigma", "", "", "  steer_bias_sigma: -1deg\n", "actuators.steer_bias_sigma",
     "(-1 deg): must be >= 0"},
    {"NaN noise", "", "", "  steer_noise_sigma: .nan\n", "actuators.steer_noise_sigma", "NaN"},
    {"negative speed noise", "", "", "  speed_noise_sigma: -0.1\n",
     "actuators.speed_noise_sigma", ">= 0 m/s"},
    // Tracker values, checked by TrackerConfig::validate() and named by their key.
    {"zero dt", "", "", "tracker:\n  dt: 0\n", "tracker.dt", "in [1e-4, 1] s"},
    {"huge dt", "", "", "tracker:\n  dt: 2\n", "tracker.dt", "in [1e-4, 1] s"},
    {"NaN dt", "", "", "tracker:\n  dt: .nan\n", "tracker.dt", "NaN"},
    {"horizon too long", "", "", "tracker:\n  solver: {horizon: 7}\n", "tracker.solver.horizon",
     "[1, 6]"},
    {"receding horizon of one step", "", "", "tracker:\n  solver: {horizon_steps: 1}\n",
     "tracker.solver.horizon_steps", "[2, 100]"},
    {"zero iterations", "", "", "tracker:\n  solver: {max_iterations: 0}\n",
     "tracker.solver.max_iterations", ">= 1"},
    {"zero cpu time", "", "", "tracker:\n  solver: {max_cpu_time: 0}\n",
     "tracker.solver.max_cpu_time", "> 0"},
    {"negative weight", "", "", "tracker:\n  weights: {heading: -1}\n", "tracker.weights.heading",
     ">= 0"},
    {"nothing tracked", "", "",
     "tracker:\n  weights: {cross_track: 0, along_track: 0, heading: 0}\n",
     "tracker.weights.cross_track", "nothing would be tracked"},
    {"hysteresis too large", "", "", "tracker:\n  flip_hysteresis: 30deg\n",
     "tracker.flip_hysteresis", "[0, 0.3]"},
    {"zero restep angle", "", "", "tracker:\n  resteer_angle: 0\n", "tracker.resteer_angle",
     "(0, pi]"},
    {"margin above 1", "", "", "tracker:\n  reference_margin: 1.5\n", "tracker.reference_margin",
     "(0, 1]"},
    {"negative flip drift", "", "", "tracker:\n  flip_drift: -0.001\n", "tracker.flip_drift", ">= 0"},
    {"lag share above 1", "", "", "tracker:\n  steer_lag_share: 1.5\n", "tracker.steer_lag_share",
     "[0, 1]"},
    {"negative lag share", "", "", "tracker:\n  steer_lag_share: -0.1\n", "tracker.steer_lag_share",
     "[0, 1]"},
    {"lag share not a number", "", "", "tracker:\n  steer_lag_share: half\n", "tracker.steer_lag_share",
     ""},
    {"negative slip compensation time", "", "", "tracker:\n  slip_compensation_time: -1\n",
     "tracker.slip_compensation_time", "[0, 100]"},
    {"slip compensation time not a number", "", "", "tracker:\n  slip_compensation_time: soon\n",
     "tracker.slip_compensation_time", ""},
    {"negative align tolerance", "", "", "tracker:\n  align_tolerance: -1deg\n",
     "tracker.align_tolerance", "> 0"},
    {"negative finish timeout", "", "", "tracker:\n  finish_timeout: -1\n",
     "tracker.finish_timeout", ">= 0"},
    {"infinite finish tolerance", "", "", "tracker:\n  finish_position_tolerance: .inf\n",
     "tracker.finish_position_tolerance", "finite"},
    // The physical plant's section.
    {"dynamics not a map", "", "", "dynamics: 3\n", "dynamics", "a map"},
    {"unknown dynamics key", "", "", "dynamics:\n  wheel_radus: 0.1\n", "dynamics.wheel_radus",
     "did you mean 'wheel_radius'"},
    {"dynamics mass key", "", "", "dynamics:\n  mass: 30\n", "dynamics.mass", "body_mass"},
    {"dynamics mu key", "", "", "dynamics:\n  mu: 0.3\n", "dynamics.mu", "mu_ground"},
    {"duplicate dynamics key", "", "", "dynamics:\n  wheel_radius: 0.1\n  wheel_radius: 0.2\n",
     "dynamics.wheel_radius", "duplicate"},
    {"zero wheel radius", "", "", "dynamics:\n  wheel_radius: 0\n", "dynamics.wheel_radius", "> 0 m"},
    {"wheel radius in mm", "", "", "dynamics:\n  wheel_radius: 100\n", "dynamics.wheel_radius",
     "at most 2 m (robot files are in metres"},
    {"quoted body mass", "", "", "dynamics:\n  body_mass: \"24\"\n", "dynamics.body_mass",
     "quoted string"},
    {"negative mu_ground", "", "", "dynamics:\n  mu_ground: -0.2\n", "dynamics.mu_ground", "> 0"},
    {"nan steer_kp", "", "", "dynamics:\n  steer_kp: .nan\n", "dynamics.steer_kp", ""},
    {"infinite drive torque", "", "", "dynamics:\n  drive_torque_max: .inf\n",
     "dynamics.drive_torque_max", ""},
    {"zero yaw inertia", "", "", "dynamics:\n  body_yaw_inertia: 0\n", "dynamics.body_yaw_inertia",
     "> 0"},
    {"body box in the floor", "", "", "dynamics:\n  body_height: 0.5\n  com_height: 0.2\n",
     "dynamics.com_height", "body_height / 2"},
    {"dynamics key without value", "", "", "dynamics:\n  wheel_width:\n", "dynamics.wheel_width",
     "no value"},
    // Files that are not robot maps.
    {"YAML syntax error", "L: 0.5", "L: [0.5", "", nullptr, "YAML syntax error"},
    {"bad indentation", "  width: 0.5", "     width: 0.5", "", nullptr, "YAML syntax error"},
    {"tab indentation", "  width: 0.5", "\twidth: 0.5", "", nullptr, "YAML syntax error"},
    {"a list as a key", "", "", "[a, b]: 1\n", nullptr, "a key must be a name"},
    {"two documents", "", "", "---\nL: 1\n", nullptr, "a second YAML document"},
};

class BadRobotFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadRobotFile, ErrorNamesFileAndKey) {
  const BadCase& c = GetParam();
  const std::string path = test::writeTemp(makeText(c), "bad");
  try {
    (void)loadRobotConfig(path);
    FAIL() << c.what << ": accepted\n" << makeText(c);
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(path + ": ", 0), 0u) << c.what << ": " << m;
    if (c.key) {
      std::ostringstream key_os;  // (a stream: g++ 12's false -Wrestrict on chained +)
      key_os << "key '" << c.key << "'";
      const std::string key = key_os.str();
      EXPECT_NE(m.find(key), std::string::npos) << c.what << ": no " << key << " in: " << m;
    }
    EXPECT_NE(m.find(c.fragment), std::string::npos)
        << c.what << ": no '" << c.fragment << "' in: " << m;
  }
}

std::string caseName(const ::testing::TestParamInfo<BadCase>& info) {
  std::string s = info.param.what;
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  std::ostringstream os;
  os << info.index << "_" << s;
  return os.str();
}

INSTANTIATE_TEST_SUITE_P(Cases, BadRobotFile, ::testing::ValuesIn(kCases), caseName);

TEST(BadRobotFile, TheBaseOfTheTableIsValid) {
  const std::string path = test::writeTemp(kBase, "base");
  EXPECT_NO_THROW((void)loadRobotConfig(path));
}

void expectFileError(const std::string& text, const std::string& fragment) {
  const std::string path = test::writeTemp(text, "file");
  try {
    (void)loadRobotConfig(path);
    FAIL() << "accepted: '" << text << "'";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(path + ": ", 0), 0u) << m;
    EXPECT_NE(m.find(fragment), std::string::npos) << "no '" << fragment << "' in: " << m;
  }
}

TEST(BadRobotFile, EmptyAndNonMapFiles) {
  expectFileError("", "the file is empty");
  expectFileError("   \n\n", "the file is empty");
  expectFileError("# only a comment\n", "the file is empty");
  expectFileError("~\n", "the file is empty");
  expectFileError("---\n# nothing\n...\n", "the file is empty");
  // A lone ',' makes yaml-cpp 0.7's LoadAll loop forever (jbeder/yaml-cpp#1040): an error here.
  expectFileError(",\n", "no YAML value could be read");
  expectFileError("L: 0.5\n---\n,\n", "a second YAML document");
  expectFileError("paper\n", "expected a map of robot keys");
  expectFileError("- L: 0.5\n- W: 0.4\n", "expected a map of robot keys");
  expectFileError("0.5\n", "expected a map of robot keys");
}

TEST(BadRobotFile, SyntaxErrorGivesLineAndColumn) {
  expectFileError("name: x\nL: 0.5\nW: [0.4\n", "line ");
  expectFileError("name: x\nL: 0.5\nW: [0.4\n", ", column ");
  expectFileError("name: x\nL: 0.5\n  W: 0.4\n", "line 3");
}

TEST(BadRobotFile, ValueErrorsGiveTheLineOfTheKey) {
  std::string text = kBase;
  text.replace(text.find("mu: 0.6"), 7, "mu: -1");  // line 9 of kBase
  expectFileError(text, "line 9: key 'mu' = -1");
  std::string fp = kBase;
  fp.replace(fp.find("  width: 0.5"), 12, "  width: 0.1");  // line 6
  expectFileError(fp, "line 6: key 'footprint.width' = 0.1");
}

TEST(BadRobotFile, DynamicsErrorsGiveTheLineOfTheKey) {
  // Line 14: a cross-field check of sim::Dynamics::validate(), re-thrown with the file's key.
  expectFileError(std::string(kBase) + "dynamics:\n  com_height: 0.01\n",
                  "line 14: key 'dynamics.com_height' = 0.01: must be > body_height / 2");
  expectFileError(std::string(kBase) + "dynamics:\n  body_mass: 0\n",
                  "line 14: key 'dynamics.body_mass' = 0: must be > 0 kg");
}

TEST(BadRobotFile, MissingUnreadableAndDirectory) {
  const std::string missing = "/nonexistent/dir/robot.yaml";
  try {
    (void)loadRobotConfig(missing);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot read the robot file: no such file");
  }
  const std::string dir = std::filesystem::path(test::writeTemp("x")).parent_path().string();
  try {
    (void)loadRobotConfig(dir);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(dir + ": cannot read the robot file: it is a directory"),
              std::string::npos)
        << e.what();
  }
}

TEST(BadRobotFile, ParseNamesTheGivenSource) {
  try {
    (void)parseRobotConfig("L: -1\n", "inline.yaml");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "inline.yaml: line 1: key 'L' = -1: must be > 0 m");
  }
}

}  // namespace
}  // namespace fourws
