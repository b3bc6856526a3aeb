// The robot YAML schema (docs/robot-config.md): reads every key strictly, checks what a single
// key can be checked for, builds the library structs, then RobotConfig::validate().
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "fourws/config/robot_config.hpp"
#include "yaml_fields.hpp"

namespace fourws {
namespace {

using config::detail::Infinity;
using config::detail::MapFields;
using config::detail::YamlSource;
using config::detail::formatNumber;
using config::detail::indexedKey;
using config::detail::readAngle;
using config::detail::readInt;
using config::detail::readList;
using config::detail::readName;
using config::detail::readNumber;
using config::detail::requireMap;

constexpr double kMaxLength = 100.0;  // m: a larger figure is almost surely millimetres
constexpr double kMaxWheelSize = 2.0;    // m: wheel radius and width (a larger one is mm)
constexpr double kMaxBodyHeight = 10.0;  // m: body box and centre of mass heights
constexpr std::size_t kMaxFileBytes = 1 << 20;

// Readers of one key of a map, with the checks a single value can have.
class Reader {
 public:
  Reader(YamlSource& src, MapFields& fields) : src_(src), f_(fields) {}

  // A length in metres: > 0 (or >= 0), finite, at most `max` (kMaxLength by default).
  double length(const std::string& key, bool required, double fallback, bool allow_zero = false,
                double max = kMaxLength) {
    const auto n = f_.take(key, required);
    if (!n) return fallback;
    const std::string k = f_.keyOf(key);
    const double v = readNumber(src_, k, *n, "m");
    if (allow_zero ? v < 0.0 : !(v > 0.0)) src_.failValue(k, v, allow_zero ? ">= 0 m" : "> 0 m");
    if (v > max)
      src_.failValue(k, v, "at most " + formatNumber(max) +
                               " m (robot files are in metres, not millimetres)");
    return v;
  }

  double positive(const std::string& key, const char* unit, bool required, double fallback,
                  Infinity inf = Infinity::Reject) {
    const auto n = f_.take(key, required);
    if (!n) return fallback;
    const std::string k = f_.keyOf(key);
    const double v = readNumber(src_, k, *n, unit, inf);
    if (!(v > 0.0)) src_.failValue(k, v, std::string("> 0 ") + unit);
    return v;
  }

  double nonNegative(const std::string& key, const char* unit, double fallback) {
    const auto n = f_.take(key);
    if (!n) return fallback;
    const std::string k = f_.keyOf(key);
    const double v = readNumber(src_, k, *n, unit);
    if (v < 0.0) src_.failValue(k, v, std::string(">= 0 ") + unit);
    return v;
  }

  // A number whose range the library struct's validate() checks (named after the key).
  double number(const std::string& key, const char* unit, double fallback,
                Infinity inf = Infinity::Reject) {
    const auto n = f_.take(key);
    return n ? readNumber(src_, f_.keyOf(key), *n, unit, inf) : fallback;
  }

  double angle(const std::string& key, double fallback) {
    const auto n = f_.take(key);
    return n ? readAngle(src_, f_.keyOf(key), *n) : fallback;
  }

  double nonNegativeAngle(const std::string& key, double fallback) {
    const double v = angle(key, fallback);
    if (v < 0.0) src_.failAngle(f_.keyOf(key), v, ">= 0");
    return v;
  }

  int integer(const std::string& key, int fallback) {
    const auto n = f_.take(key);
    return n ? readInt(src_, f_.keyOf(key), *n) : fallback;
  }

  bool flag(const std::string& key, bool fallback) {
    const auto n = f_.take(key);
    if (!n) return fallback;
    const std::string k = f_.keyOf(key);
    if (!n->IsScalar() || (n->Scalar() != "true" && n->Scalar() != "false"))
      src_.fail(k, "must be true or false");
    return n->Scalar() == "true";
  }

  // A nested map, or nullopt when absent.
  std::optional<MapFields> map(const std::string& key, bool required) {
    const auto n = f_.take(key, required);
    if (!n) return std::nullopt;
    requireMap(src_, f_.keyOf(key), *n);
    return MapFields(src_, *n, f_.keyOf(key));
  }

 private:
  YamlSource& src_;
  MapFields& f_;
};

void readFootprint(YamlSource& src, Reader& top, RobotConfig& c) {
  MapFields f = *top.map("footprint", true);
  Reader r(src, f);
  const double length = r.length("length", true, 0.0);
  const double width = r.length("width", true, 0.0);
  const double margin = r.length("margin", false, 0.0, true);
  f.finish();
  const auto needs = [](const char* what, double v) {
    std::ostringstream os;
    os << ">= " << what << " = " << formatNumber(v) << " (the wheels would stick out of the body)";
    return os.str();
  };
  if (length < c.geometry.L()) src.failValue("footprint.length", length, needs("L", c.geometry.L()));
  if (width < c.geometry.W()) src.failValue("footprint.width", width, needs("W", c.geometry.W()));
  c.footprint = maps::Footprint(length, width, margin);
}

void readSteerRange(YamlSource& src, MapFields& top, RobotLimits& lim) {
  const auto n = top.take("steer_range");
  if (!n) return;  // the RobotLimits default, [-pi/2, pi/2]
  const auto items = readList(src, "steer_range", *n, 2);
  const double lo = readAngle(src, "steer_range[0]", items[0]);
  const double hi = readAngle(src, "steer_range[1]", items[1]);
  if (!(lo <= 0.0 && lo > -kPi))
    src.failAngle("steer_range[0]", lo, "in (-pi, 0] (the range must contain 0)");
  if (!(hi >= 0.0 && hi <= kPi))
    src.failAngle("steer_range[1]", hi, "in [0, pi] (the range must contain 0)");
  if (!(hi > lo)) src.failAngle("steer_range[1]", hi, "> steer_range[0] (an empty range)");
  lim.steer_min = lo;
  lim.steer_max = hi;
}

// The actuator section: a preset (its motors and its steering lag), then overrides. The other
// limits are top-level keys, shared with the tracker. Returns the steering lag and whether
// drive_speed_max was given (else it is the preset's).
struct Actuators {
  double steer_lag_tau;
  bool drive_speed_given;
};
Actuators readActuators(YamlSource& src, Reader& top, RobotConfig& c) {
  MapFields f = *top.map("actuators", true);
  const auto preset = f.take("preset", true);
  const std::string name = readName(src, "actuators.preset", *preset);
  sim::ActuatorModel base;
  if (name == "ideal") {
    base = sim::ActuatorModel::ideal();
  } else if (name == "default") {
    base = sim::ActuatorModel::defaults();
  } else {
    src.fail("actuators.preset", "'" + name + "' is not a preset (ideal or default)");
  }
  Reader r(src, f);
  auto& m = c.motors;
  m = base.motors;
  const bool drive_speed_given = f.has("drive_speed_max");
  const double lag = r.nonNegative("steer_lag_tau", "s", base.limits.steer_lag_tau);
  m.drive_speed_max = r.positive("drive_speed_max", "m/s", false, m.drive_speed_max, Infinity::Allow);
  if (const auto n = f.take("steer_bias")) {
    const auto items = readList(src, "actuators.steer_bias", *n, kWheels);
    for (std::size_t i = 0; i < items.size(); ++i)
      m.steer_bias[i] = readAngle(src, indexedKey("actuators.steer_bias", i), items[i]);
  }
  m.steer_bias_sigma = r.nonNegativeAngle("steer_bias_sigma", m.steer_bias_sigma);
  m.steer_noise_sigma = r.nonNegativeAngle("steer_noise_sigma", m.steer_noise_sigma);
  m.speed_noise_sigma = r.nonNegative("speed_noise_sigma", "m/s", m.speed_noise_sigma);
  const std::string shared = ": the simulator and the tracker share it (one robot, one figure)";
  f.finish({{"steer_rate_max", "set steer_rate_max at the top level" + shared},
            {"steer_accel_max", "set steer_accel_max at the top level" + shared},
            {"drive_accel_max", "set drive_accel_max at the top level" + shared},
            {"steer_range", "set steer_range at the top level" + shared},
            {"steer_range_min", "set steer_range: [min, max] at the top level" + shared},
            {"steer_range_max", "set steer_range: [min, max] at the top level" + shared}});
  return {lag, drive_speed_given};
}

void readTracker(YamlSource& src, Reader& top, RobotConfig& c) {
  auto section = top.map("tracker", false);
  if (!section) return;
  MapFields& f = *section;
  Reader r(src, f);
  auto& t = c.tuning;
  t.dt = r.number("dt", "s", t.dt);
  if (auto w = r.map("weights", false)) {
    Reader rw(src, *w);
    t.weights.cross_track = rw.number("cross_track", "1/m^2", t.weights.cross_track);
    t.weights.along_track = rw.number("along_track", "1/m^2", t.weights.along_track);
    t.weights.heading = rw.number("heading", "1/(rad m)^2", t.weights.heading);
    t.weights.twist = rw.number("twist", "(s/m)^2", t.weights.twist);
    t.weights.icr = rw.number("icr", "", t.weights.icr);
    t.weights.icr_change = rw.number("icr_change", "", t.weights.icr_change);
    t.weights.steering = rw.number("steering", "(s/rad)^2", t.weights.steering);
    t.weights.terminal = rw.number("terminal", "", t.weights.terminal);
    w->finish();
  }
  if (auto s = r.map("solver", false)) {
    Reader rs(src, *s);
    t.solver.horizon = rs.integer("horizon", t.solver.horizon);
    t.solver.horizon_step = rs.number("horizon_step", "s", t.solver.horizon_step);
    t.solver.horizon_steps = rs.integer("horizon_steps", t.solver.horizon_steps);
    t.solver.horizon_dt = rs.number("horizon_dt", "s", t.solver.horizon_dt);
    t.solver.nlopt_horizon_steps = rs.integer("nlopt_horizon_steps", t.solver.nlopt_horizon_steps);
    t.solver.max_iterations = rs.integer("max_iterations", t.solver.max_iterations);
    t.solver.max_cpu_time = rs.number("max_cpu_time", "s", t.solver.max_cpu_time);
    s->finish();
  }
  t.flip_hysteresis = r.angle("flip_hysteresis", t.flip_hysteresis);
  t.flip_drift = r.number("flip_drift", "m", t.flip_drift, Infinity::Allow);
  t.resteer_angle = r.angle("resteer_angle", t.resteer_angle);
  t.reference_margin = r.number("reference_margin", "", t.reference_margin);
  t.recovery_time_constant =
      r.number("recovery_time_constant", "", t.recovery_time_constant);
  t.steer_lag_share = r.number("steer_lag_share", "", t.steer_lag_share);
  t.slip_compensation_time = r.number("slip_compensation_time", "s", t.slip_compensation_time);
  t.align_tolerance = r.angle("align_tolerance", t.align_tolerance);
  t.finish_position_tolerance = r.number("finish_position_tolerance", "m", t.finish_position_tolerance);
  t.finish_heading_tolerance = r.angle("finish_heading_tolerance", t.finish_heading_tolerance);
  t.finish_timeout = r.number("finish_timeout", "s", t.finish_timeout);
  if (auto fm = r.map("faults", false)) {
    Reader rf(src, *fm);
    auto& d = t.faults;
    d.enabled = rf.flag("enabled", d.enabled);
    d.max_cross_track = rf.number("max_cross_track", "m", d.max_cross_track);
    d.max_heading_error = rf.angle("max_heading_error", d.max_heading_error);
    d.steer_tolerance = rf.angle("steer_tolerance", d.steer_tolerance);
    d.steer_stall_rate = rf.number("steer_stall_rate", "rad/s", d.steer_stall_rate);
    d.speed_tolerance = rf.number("speed_tolerance", "m/s", d.speed_tolerance);
    d.actuator_time = rf.number("actuator_time", "s", d.actuator_time);
    d.drive_response_time = rf.number("drive_response_time", "s", d.drive_response_time);
    d.drive_torque_min = rf.number("drive_torque_min", "N m", d.drive_torque_min);
    d.drive_torque_active = rf.number("drive_torque_active", "N m", d.drive_torque_active);
    d.drive_idle_time = rf.number("drive_idle_time", "s", d.drive_idle_time);
    d.pose_timeout = rf.number("pose_timeout", "s", d.pose_timeout);
    d.pose_jump_speed = rf.number("pose_jump_speed", "m/s", d.pose_jump_speed);
    d.pose_jump_yaw_rate = rf.number("pose_jump_yaw_rate", "rad/s", d.pose_jump_yaw_rate);
    d.slip_speed = rf.number("slip_speed", "m/s", d.slip_speed);
    d.slip_time = rf.number("slip_time", "s", d.slip_time);
    fm->finish();
  }
  f.finish({{"limits",
             "the tracker's limits are the robot's: set v_max, mu, g, steer_rate_max, "
             "steer_accel_max, drive_accel_max at the top level and steer_lag_tau under actuators"},
            {"geometry", "the tracker's geometry is the robot's: set L and W at the top level"}});
}

// The physical plant's section (sim::Dynamics, one key per field). Optional, as is every key
// in it: the library's defaults (dynamics.hpp, all assumptions), mu_ground the robot's mu.
void readDynamics(YamlSource& src, Reader& top, RobotConfig& c) {
  sim::Dynamics& d = c.dynamics;
  d = sim::Dynamics{};
  d.mu_ground = c.limits.mu;
  auto section = top.map("dynamics", false);
  if (!section) return;
  MapFields& f = *section;
  Reader r(src, f);
  d.body_mass = r.positive("body_mass", "kg", false, d.body_mass);
  d.body_height = r.length("body_height", false, d.body_height, false, kMaxBodyHeight);
  d.com_height = r.length("com_height", false, d.com_height, false, kMaxBodyHeight);
  if (f.has("body_yaw_inertia"))
    d.body_yaw_inertia = r.positive("body_yaw_inertia", "kg m^2", false, 0.0);
  d.wheel_radius = r.length("wheel_radius", false, d.wheel_radius, false, kMaxWheelSize);
  d.wheel_width = r.length("wheel_width", false, d.wheel_width, false, kMaxWheelSize);
  d.wheel_mass = r.positive("wheel_mass", "kg", false, d.wheel_mass);
  d.steer_module_mass = r.positive("steer_module_mass", "kg", false, d.steer_module_mass);
  d.steer_kp = r.positive("steer_kp", "N m/rad", false, d.steer_kp);
  d.steer_kv = r.positive("steer_kv", "N m s/rad", false, d.steer_kv);
  d.steer_torque_max = r.positive("steer_torque_max", "N m", false, d.steer_torque_max);
  d.drive_kv = r.positive("drive_kv", "N m s/rad", false, d.drive_kv);
  d.drive_torque_max = r.positive("drive_torque_max", "N m", false, d.drive_torque_max);
  d.mu_ground = r.positive("mu_ground", "", false, d.mu_ground);
  f.finish({{"mass", "give body_mass (the chassis without the four modules), wheel_mass and "
                     "steer_module_mass"},
            {"mu", "the tracker's mu is the top-level key; the floor's true friction is "
                   "dynamics.mu_ground"}});
}

// Remembers where the last document started; ignores everything else.
class DocumentMarks : public YAML::EventHandler {
 public:
  YAML::Mark last = YAML::Mark::null_mark();
  void OnDocumentStart(const YAML::Mark& mark) override { last = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// Anything besides blanks, comments, document markers and a null ("~", "null")?
bool hasContent(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    const auto last = line.find_last_not_of(" \t\r");
    const std::string t = line.substr(first, last - first + 1);
    if (t != "---" && t != "..." && t != "~" && t != "null" && t != "Null" && t != "NULL")
      return true;
  }
  return false;
}

std::string defaultName(const std::string& source_name) {
  std::string stem = std::filesystem::path(source_name).stem().string();
  for (const char ch : stem) {
    const auto u = static_cast<unsigned char>(ch);
    if (u < 0x20 || u == 0x7f) return "robot";
  }
  return stem.empty() ? "robot" : stem;
}

}  // namespace

RobotConfig parseRobotConfig(const std::string& yaml_text, const std::string& source_name) {
  YamlSource src(source_name);
  YAML::Node root;
  YAML::Mark second_document = YAML::Mark::null_mark();
  bool has_second_document = false;
  try {
    root = YAML::Load(yaml_text);
    // Not YAML::LoadAll: yaml-cpp 0.7 loops forever, allocating, on some malformed streams
    // (a lone ",": jbeder/yaml-cpp#1040, fixed upstream by #1319). One event pass over at most
    // two documents tells whether there is a second one.
    std::istringstream in(yaml_text);
    YAML::Parser parser(in);
    DocumentMarks marks;
    if (parser.HandleNextDocument(marks) && parser.HandleNextDocument(marks)) {
      has_second_document = true;
      second_document = marks.last;
    }
  } catch (const YAML::ParserException& e) {
    src.failAt(e.mark, "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    src.failAt(e.mark, "YAML error: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) {
    if (hasContent(yaml_text))
      src.failFile("no YAML value could be read from the file (a robot file is a map of keys: "
                   "name, L, W, footprint, ...)");
    src.failFile("the file is empty (a robot file is a map of keys: name, L, W, footprint, ...)");
  }
  if (has_second_document)
    src.failAt(second_document, "a second YAML document (a robot file holds exactly one)");
  if (!root.IsMap())
    src.failFile("expected a map of robot keys (name, L, W, footprint, ...) at the top level, got " +
                 config::detail::describe(root));

  RobotConfig c;
  MapFields top(src, root, "");
  Reader r(src, top);
  if (const auto n = top.take("name")) {
    c.name = readName(src, "name", *n);
  } else {
    c.name = defaultName(source_name);
  }
  const double L = r.length("L", true, 0.0);
  const double W = r.length("W", true, 0.0);
  c.geometry = RobotGeometry(L, W);
  readFootprint(src, r, c);
  // The robot's limits, once: top-level keys, the steering range, the actuators' lag.
  RobotLimits& lim = c.limits;
  lim.v_max = r.positive("v_max", "m/s", true, 0.0);
  lim.mu = r.positive("mu", "", true, 0.0);
  lim.g = r.positive("g", "m/s^2", false, 9.81);
  lim.steer_rate_max = r.positive("steer_rate_max", "rad/s", true, 0.0);
  const RobotLimits defaults{};
  lim.steer_accel_max = r.positive("steer_accel_max", "rad/s^2", false, defaults.steer_accel_max);
  lim.drive_accel_max = r.positive("drive_accel_max", "m/s^2", false, defaults.drive_accel_max);
  const Actuators act = readActuators(src, r, c);
  lim.steer_lag_tau = act.steer_lag_tau;
  readSteerRange(src, top, lim);
  if (!(c.motors.drive_speed_max >= lim.v_max)) {
    std::ostringstream os;
    os << ">= v_max = " << formatNumber(lim.v_max)
       << " (the tracker would command wheel speeds the motors cannot reach"
       << (act.drive_speed_given ? "" : "; the value is the preset's, set actuators.drive_speed_max")
       << ")";
    src.failValue("actuators.drive_speed_max", c.motors.drive_speed_max, os.str());
  }

  readTracker(src, r, c);
  readDynamics(src, r, c);
  top.finish({{"steer_range_min", "use steer_range: [min, max]"},
              {"steer_range_max", "use steer_range: [min, max]"},
              {"limits", "set the limits as top-level keys (v_max, mu, steer_rate_max, ...)"}});

  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    const std::size_t eq = m.find(" = ");
    if (eq == std::string::npos) src.failFile(m);
    src.failValueText(m.substr(0, eq), m.substr(eq + 3));
  }
  return c;
}

RobotConfig loadRobotConfig(const std::string& path) {
  YamlSource src(path);
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) src.failFile("cannot read the robot file: no such file");
  if (std::filesystem::is_directory(status))
    src.failFile("cannot read the robot file: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) src.failFile("cannot read the robot file: it cannot be opened");
  std::string text;
  char buf[4096];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes) src.failFile("larger than 1 MiB: not a robot file");
  }
  if (in.bad()) src.failFile("cannot read the robot file: read error");
  return parseRobotConfig(text, path);
}

}  // namespace fourws
