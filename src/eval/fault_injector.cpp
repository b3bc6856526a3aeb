#include "fourws/eval/fault_injector.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fourws::eval {

FaultInjector::FaultInjector(std::vector<sim::Fault> faults) : faults_(std::move(faults)) {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    try {
      faults_[i].validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("fault" + std::to_string(i + 1) + ": " + e.what());
    }
  }
  std::stable_sort(faults_.begin(), faults_.end(),
                   [](const sim::Fault& a, const sim::Fault& b) { return a.t < b.t; });
  applied_.assign(faults_.size(), false);
}

void FaultInjector::reset() {
  applied_.assign(faults_.size(), false);
  plant_faults_ = {};
  sensor_faults_ = {};
  dropout_until_ = -1.0;
}

std::optional<double> FaultInjector::firstTime() const {
  if (faults_.empty()) return std::nullopt;
  return faults_.front().t;
}

void FaultInjector::requireSupported(sim::Plant& plant) const {
  for (const sim::Fault& f : faults_) {
    if (f.kind != sim::FaultKind::Slippery) continue;
    sim::PlantFaults probe;
    probe.friction_scale = sim::kSlipperyFrictionScale;
    try {
      plant.setFaults(probe);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("fault " + sim::toString(f) + ": the " +
                                  std::string(plant.name()) + " plant cannot model it (" +
                                  e.what() + ")");
    }
    plant.setFaults(sim::PlantFaults{});
  }
}

void FaultInjector::apply(double t, sim::Plant& plant, sim::Sensors& sensors) {
  bool plant_changed = false, sensors_changed = false;
  if (dropout_until_ >= 0.0 && t >= dropout_until_ - 1e-9) {
    sensor_faults_.pose_dropout = false;
    dropout_until_ = -1.0;
    sensors_changed = true;
  }
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const sim::Fault& f = faults_[i];
    if (applied_[i] || f.t > t + 1e-9) continue;
    applied_[i] = true;
    const auto w = static_cast<std::size_t>(f.wheel);
    switch (f.kind) {
      case sim::FaultKind::SteerStuck: plant_faults_.steer_stuck[w] = true; plant_changed = true; break;
      case sim::FaultKind::DriveLost: plant_faults_.drive_lost[w] = true; plant_changed = true; break;
      case sim::FaultKind::Slippery:
        plant_faults_.friction_scale = sim::kSlipperyFrictionScale;
        plant_changed = true;
        break;
      case sim::FaultKind::PoseDropout:
        sensor_faults_.pose_dropout = true;
        dropout_until_ = f.t + sim::kPoseDropoutSeconds;
        sensors_changed = true;
        break;
      case sim::FaultKind::PoseJump: {
        // To the robot's left as it stands now, and turned.
        const double yaw = plant.state().pose.yaw;
        sensor_faults_.pose_offset.x -= sim::kPoseJumpMetres * std::sin(yaw);
        sensor_faults_.pose_offset.y += sim::kPoseJumpMetres * std::cos(yaw);
        sensor_faults_.pose_offset.yaw += sim::kPoseJumpRadians;
        sensors_changed = true;
        break;
      }
    }
  }
  if (plant_changed) plant.setFaults(plant_faults_);
  if (sensors_changed) sensors.setFaults(sensor_faults_);
}

}  // namespace fourws::eval
