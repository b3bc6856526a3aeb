#include "plant_options.hpp"

#include <stdexcept>

namespace fourws::cli {

void addPlantOptions(CLI::App* sub, PlantArgs& args) {
  sub->add_option("--plant", args.plant,
                  "plant: mujoco (rigid bodies, tyres, servos) or kinematic (the tracker's own "
                  "model, exact)")
      ->check(CLI::IsMember({"kinematic", "mujoco"}))
      ->capture_default_str();
  sub->add_option("--sensors", args.sensors,
                  "what the tracker measures: default (20 ms old pose with 3 mm / 0.2 deg noise "
                  "brought forward by odometry, quantised noisy encoders) or ideal (the truth)")
      ->check(CLI::IsMember({"ideal", "default"}))
      ->capture_default_str();
}

config::PlantKind plantKindFromArgs(const PlantArgs& args) {
  try {
    return config::parsePlantKind(args.plant);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--plant: ") + e.what());
  }
}

std::unique_ptr<sim::Plant> makeRunPlant(const PlantArgs& args, const RobotConfig& robot,
                                         const sim::ActuatorModel& act, std::uint64_t seed) {
  return config::makePlant(plantKindFromArgs(args), robot, act, seed);
}

sim::SensorOptions sensorsFromArgs(const PlantArgs& args) {
  try {
    return sim::sensorOptions(sim::parseSensorPreset(args.sensors));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--sensors: ") + e.what());
  }
}

nlohmann::json plantJson(const PlantArgs& args) {
  const sim::SensorOptions s = sensorsFromArgs(args);
  return {{"plant", args.plant},
          {"sensors", args.sensors},
          {"sensor_model",
           {{"pose_latency", s.pose_latency},
            {"pose_noise_xy", s.pose_noise_xy},
            {"pose_noise_yaw", s.pose_noise_yaw},
            {"steer_resolution", s.steer_resolution},
            {"steer_noise", s.steer_noise},
            {"wheel_speed_resolution", s.wheel_speed_resolution},
            {"wheel_speed_noise", s.wheel_speed_noise}}}};
}

}  // namespace fourws::cli
