#pragma once
/// @file fault_injector.hpp
/// A script of faults (sim/faults.hpp) applied to a plant and its sensors as run time passes,
/// for runTracking and users' own test rigs; and what became of them in a run.

#include <optional>
#include <string>
#include <vector>

#include "fourws/sim/faults.hpp"
#include "fourws/sim/plant.hpp"
#include "fourws/sim/sensors.hpp"

namespace fourws::eval {

class FaultInjector {
 public:
  /// @throws std::invalid_argument from each fault's validate() (naming faultN.t/.wheel).
  explicit FaultInjector(std::vector<sim::Fault> faults = {});

  /// Applies every fault whose time has come (fault.t <= t) and ends a pose dropout
  /// kPoseDropoutSeconds after it began. Call once per control step, before measuring, with
  /// the plant's time. @throws std::invalid_argument when the plant cannot model a fault
  /// (slippery on the kinematic plant).
  void apply(double t, sim::Plant& plant, sim::Sensors& sensors);
  /// Starts the script over (after the plant's and the sensors' reset()).
  void reset();

  const std::vector<sim::Fault>& faults() const { return faults_; }
  /// The earliest fault's time, if any.
  std::optional<double> firstTime() const;

  /// Whether `plant` can model every fault of the script (it is tried on the plant, whose
  /// faults are cleared afterwards). @throws std::invalid_argument naming the fault and why.
  void requireSupported(sim::Plant& plant) const;

 private:
  std::vector<sim::Fault> faults_;  ///< by time
  std::vector<bool> applied_;
  sim::PlantFaults plant_faults_;
  sim::SensorFaults sensor_faults_;
  double dropout_until_ = -1.0;
};

/// What happened to the faults of a run (runTracking), or to a run without any (a detection
/// there is a false alarm).
struct FaultReport {
  std::vector<sim::Fault> injected;
  std::optional<double> t;  ///< the first fault's time
  bool detected = false;    ///< the tracker answered a fault result
  double detected_at = 0.0; ///< s, the step it did
  std::string result;       ///< the tracker's result then ("error_actuator", ...), "" if none
  std::string check;        ///< FaultDiagnosis::check
  int wheel = -1;           ///< FaultDiagnosis::wheel (0..3, -1)
  double value = 0.0, bound = 0.0;  ///< FaultDiagnosis::value, bound: what tripped, and the bound
  /// After detection: the true body speed (|v| + p |omega|) fell below 1 cm/s, at stopped_at.
  bool stopped = false;
  double stopped_at = 0.0;
  /// m the true body origin travelled from the first fault (or, without one, the detection)
  /// to the stop, or to the end of the run when it did not stop.
  double distance_after = 0.0;
};

}  // namespace fourws::eval
