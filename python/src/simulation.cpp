// The plants (kinematic, MuJoCo) for the caller's own loop, and simulate(): wheel commands in,
// the plant's trajectory out.
#include <cmath>
#include <memory>
#include <string>

#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "fourws/config/robot_plant.hpp"
#include "fourws/tracking/tracker.hpp"
#include "robot_arg.hpp"

namespace fourws::python {
namespace {

using namespace pybind11::literals;

// A plant with the robot it models (for its slip residual).
struct PyPlant {
  std::unique_ptr<sim::Plant> plant;
  RobotConfig robot;
  std::string actuators;
  std::uint64_t seed = 0;
};

PyPlant makePyPlant(const py::object& robot, const std::string& kind, const std::string& actuators,
                    std::uint64_t seed, const py::object& start, const py::object& start_delta) {
  RobotConfig r = robotArg(robot);
  const config::PlantKind k = config::parsePlantKind(kind);
  const sim::ActuatorModel act = actuatorsArg(actuators, r);
  const Pose2 p0 = poseArg(start, "start");
  const PerWheel<double> d0 = wheelsArg(start_delta, "start_delta");
  std::unique_ptr<sim::Plant> plant;
  {
    py::gil_scoped_release release;
    plant = config::makePlant(k, r, act, seed, p0, d0);
  }
  return PyPlant{std::move(plant), std::move(r), actuators, seed};
}

// Columns of simulate()'s trajectory (SIMULATION_COLUMNS in fourws/__init__.py): t, x, y, yaw,
// vx, vy, omega, slip, delta1..4, V1..4, then per wheel slip_speed, slip_angle, normal_force,
// utilization (zero on the kinematic plant).
constexpr py::ssize_t kSimColumns = 32;

void writeStateRow(double* row, const sim::PlantState& s, double slip) {
  const double head[8] = {s.t, s.pose.x, s.pose.y, s.pose.yaw, s.twist.vx, s.twist.vy, s.twist.omega, slip};
  for (double v : head) *row++ = v;
  for (const auto& w : s.wheels) *row++ = w.delta;
  for (const auto& w : s.wheels) *row++ = w.V;
  for (const auto& c : s.contact) *row++ = c.slip_speed;
  for (const auto& c : s.contact) *row++ = c.slip_angle;
  for (const auto& c : s.contact) *row++ = c.normal_force;
  for (const auto& c : s.contact) *row++ = c.utilization;
}

py::dict stateDict(const sim::PlantState& s) {
  PerWheel<double> delta{}, rate{}, V{};
  for (std::size_t k = 0; k < 4; ++k) {
    delta[k] = s.wheels[k].delta;
    rate[k] = s.wheels[k].delta_rate;
    V[k] = s.wheels[k].V;
  }
  return py::dict("t"_a = s.t, "pose"_a = py::make_tuple(s.pose.x, s.pose.y, s.pose.yaw),
                  "twist"_a = py::make_tuple(s.twist.vx, s.twist.vy, s.twist.omega),
                  "delta"_a = wheelsArray(delta), "delta_rate"_a = wheelsArray(rate),
                  "V"_a = wheelsArray(V));
}

// Steps the plant through the commands (one row each, or one row held for `steps` periods).
py::dict simulate(DoubleArray delta_in, DoubleArray V_in, double dt, const py::object& steps_in,
                  const py::object& robot, const std::string& plant_kind,
                  const std::string& actuators, std::uint64_t seed, const py::object& start,
                  const py::object& start_delta) {
  if (!std::isfinite(dt) || !(dt > 0.0))
    throw std::invalid_argument("dt = " + std::string(py::str(py::float_(dt))) +
                                ": must be finite and > 0 s");
  const WheelRows delta(std::move(delta_in), "delta"), V(std::move(V_in), "V");
  if (delta.rows() != V.rows() || delta.isSingle() != V.isSingle())
    throw std::invalid_argument("V: shape does not match delta's");
  py::ssize_t n = delta.rows();
  if (delta.isSingle()) {
    if (steps_in.is_none())
      throw std::invalid_argument("steps: required when delta and V are one command of shape (4,)");
    n = steps_in.cast<py::ssize_t>();
    if (n < 1) throw std::invalid_argument("steps = " + std::to_string(n) + ": must be >= 1");
  } else if (!steps_in.is_none()) {
    throw std::invalid_argument("steps: only with one command of shape (4,); (N, 4) commands give N steps");
  }
  PyPlant p = makePyPlant(robot, plant_kind, actuators, seed, start, start_delta);
  py::array_t<double> traj({n + 1, kSimColumns});
  double* out = traj.mutable_data();
  std::string error;
  {
    py::gil_scoped_release release;
    const RobotGeometry& geom = p.robot.geometry;
    writeStateRow(out, p.plant->state(), 0.0);
    for (py::ssize_t i = 0; i < n; ++i) {
      const py::ssize_t row = delta.isSingle() ? 0 : i;
      PerWheel<double> d{}, v{};
      for (std::size_t k = 0; k < 4; ++k) {
        d[k] = delta.row(row)[k];
        v[k] = V.row(row)[k];
      }
      try {
        p.plant->step(d, v, dt);
      } catch (const std::invalid_argument& e) {
        error = (delta.isSingle() ? std::string() : "step " + std::to_string(i) + ": ") + e.what();
        break;
      }
      writeStateRow(out + (i + 1) * kSimColumns, p.plant->state(), sim::wheelSlipResidual(*p.plant, geom));
    }
  }
  if (!error.empty()) throw std::invalid_argument(error);
  const sim::PlantState& s = p.plant->state();
  py::dict summary("command"_a = "simulate", "plant"_a = std::string(p.plant->name()),
                   "robot"_a = p.robot.name, "actuators"_a = actuators, "seed"_a = seed,
                   "dt"_a = dt, "steps"_a = n, "duration"_a = s.t,
                   "final_pose"_a = py::make_tuple(s.pose.x, s.pose.y, s.pose.yaw));
  return py::dict("trajectory"_a = traj, "summary"_a = summary);
}

}  // namespace

void bindSimulation(py::module_& m) {
  py::class_<PyPlant>(m, "Plant", R"doc(
A simulated robot for the caller's own loop: kind 'kinematic' (the body follows the wheels'
least-squares twist, exact) or 'mujoco' (rigid bodies, servos, tyres on a floor). Commands
(delta_i, V_i) pass through the seeded actuator model ('robot', 'default' or 'ideal').

>>> plant = fourws.Plant(robot="robots/paper.yaml", kind="mujoco")
>>> plant.step(delta, V, 0.02); plant.state["pose"]
)doc")
      .def(py::init(&makePyPlant), "robot"_a = py::none(), "kind"_a = "kinematic",
           "actuators"_a = "robot", "seed"_a = 0, "start"_a = py::make_tuple(0.0, 0.0, 0.0),
           "start_delta"_a = py::none(),
           "Raises ValueError naming the field (plant, actuators, start, robot file keys).")
      .def(
          "step",
          [](PyPlant& p, const py::object& delta, const py::object& V, double dt) {
            const PerWheel<double> d = wheelsArg(delta, "delta"), v = wheelsArg(V, "V");
            py::gil_scoped_release release;
            p.plant->step(d, v, dt);
          },
          "delta"_a, "V"_a, "dt"_a, "Applies the commanded angles and speeds (4 each) for dt s.")
      .def(
          "reset",
          [](PyPlant& p, const py::object& pose, const py::object& start_delta) {
            p.plant->reset(poseArg(pose, "pose"), wheelsArg(start_delta, "start_delta"));
          },
          "pose"_a = py::make_tuple(0.0, 0.0, 0.0), "start_delta"_a = py::none(),
          "Back to t = 0 at pose, at rest; the seeded noise restarts.")
      .def_property_readonly("state", [](const PyPlant& p) { return stateDict(p.plant->state()); },
                             "dict: t, pose, twist (body frame), delta, delta_rate, V")
      .def_property_readonly("slip", [](const PyPlant& p) {
        return sim::wheelSlipResidual(*p.plant, p.robot.geometry);
      }, "slip residual of the wheel states, m/s")
      .def(
          "tracker_input",
          [](const PyPlant& p) {
            const sim::PlantState& s = p.plant->state();
            tracking::TrackerInput in;
            in.t = s.t;
            in.pose = s.pose;
            for (std::size_t k = 0; k < 4; ++k) {
              in.delta[k] = s.wheels[k].delta;
              in.delta_rate[k] = s.wheels[k].delta_rate;
              in.V[k] = s.wheels[k].V;
            }
            return in;
          },
          "The state as a TrackerInput (exact measurements).")
      .def_property_readonly("name", [](const PyPlant& p) { return std::string(p.plant->name()); });

  m.def("_simulate", &simulate, "delta"_a, "V"_a, "dt"_a = 0.02, "steps"_a = py::none(),
        "robot"_a = py::none(), "plant"_a = "kinematic", "actuators"_a = "robot", "seed"_a = 0,
        "start"_a = py::make_tuple(0.0, 0.0, 0.0), "start_delta"_a = py::none());
}

}  // namespace fourws::python
