#include "fourws/sim/faults.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "sim_validation.hpp"

namespace fourws::sim {

const char* toString(FaultKind kind) {
  switch (kind) {
    case FaultKind::SteerStuck: return "steer-stuck";
    case FaultKind::DriveLost: return "drive-lost";
    case FaultKind::PoseDropout: return "pose-dropout";
    case FaultKind::PoseJump: return "pose-jump";
    case FaultKind::Slippery: return "slippery";
  }
  return "unknown";
}

FaultKind parseFaultKind(const std::string& name) {
  for (FaultKind k : {FaultKind::SteerStuck, FaultKind::DriveLost, FaultKind::PoseDropout,
                      FaultKind::PoseJump, FaultKind::Slippery})
    if (name == toString(k)) return k;
  throw std::invalid_argument("fault kind = \"" + name +
                              "\": must be one of steer-stuck, drive-lost, pose-dropout, "
                              "pose-jump, slippery");
}

bool isWheelFault(FaultKind kind) {
  return kind == FaultKind::SteerStuck || kind == FaultKind::DriveLost;
}

bool isSensorFault(FaultKind kind) {
  return kind == FaultKind::PoseDropout || kind == FaultKind::PoseJump;
}

void Fault::validate() const {
  detail::requireFiniteNonNegative("fault.t", t);
  if (wheel < 0 || wheel >= kWheels || (!isWheelFault(kind) && wheel != 0)) {
    std::ostringstream os;
    os << "fault.wheel = " << wheel + 1 << ": "
       << (isWheelFault(kind) ? "must be 1..4" : "only steer-stuck and drive-lost take a wheel");
    throw std::invalid_argument(os.str());
  }
}

namespace {

[[noreturn]] void badSpec(const std::string& spec, const std::string& why) {
  throw std::invalid_argument("fault \"" + spec + "\": " + why +
                              " (KIND@T[:WHEEL], e.g. steer-stuck@2.5:3)");
}

}  // namespace

Fault parseFault(const std::string& spec) {
  const auto at = spec.find('@');
  if (at == std::string::npos) badSpec(spec, "no @T");
  Fault f;
  try {
    f.kind = parseFaultKind(spec.substr(0, at));
  } catch (const std::invalid_argument& e) {
    badSpec(spec, e.what());
  }
  const auto colon = spec.find(':', at);
  const std::string t_text = spec.substr(at + 1, colon == std::string::npos ? std::string::npos
                                                                             : colon - at - 1);
  char* end = nullptr;
  errno = 0;
  f.t = std::strtod(t_text.c_str(), &end);
  if (t_text.empty() || end != t_text.c_str() + t_text.size() || errno != 0 ||
      !std::isfinite(f.t) || f.t < 0.0)
    badSpec(spec, "T = \"" + t_text + "\" must be a time >= 0 in seconds");
  if (colon != std::string::npos) {
    if (!isWheelFault(f.kind)) badSpec(spec, "only steer-stuck and drive-lost take a wheel");
    const std::string w = spec.substr(colon + 1);
    if (w.size() != 1 || w[0] < '1' || w[0] > '4')
      badSpec(spec, "WHEEL = \"" + w + "\" must be 1, 2, 3 or 4");
    f.wheel = w[0] - '1';
  }
  return f;
}

std::string toString(const Fault& fault) {
  std::ostringstream os;
  os << toString(fault.kind) << '@' << fault.t;
  if (isWheelFault(fault.kind)) os << ':' << fault.wheel + 1;
  return os.str();
}

bool PlantFaults::any() const {
  for (std::size_t i = 0; i < kWheels; ++i)
    if (steer_stuck[i] || drive_lost[i]) return true;
  return friction_scale != 1.0;
}

void PlantFaults::validate() const {
  if (!(friction_scale > 0.0 && friction_scale <= 1.0))
    detail::invalid("friction_scale", friction_scale, "in (0, 1]");
}

}  // namespace fourws::sim
