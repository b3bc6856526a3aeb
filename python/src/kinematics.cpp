// Geometry, limits, the maneuver algorithms (ICR -> wheels), saturation and the forward problem
// (wheels -> ICR, twist). Every batch function takes scalars or (N,) / (N, 4) arrays and loops
// in C++ with the GIL released; an invalid element raises ValueError with the library's message
// ("element 3: R = nan: must be >= 0 (or inf)").
#include <cmath>
#include <optional>
#include <string>

#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "fourws/forward.hpp"
#include "fourws/geometry.hpp"
#include "fourws/icr.hpp"
#include "fourws/limits.hpp"
#include "fourws/maneuver.hpp"
#include "fourws/saturation.hpp"

namespace fourws::python {
namespace {

using namespace pybind11::literals;

// The direction index d as given: integers are read as they are, floats must be exactly 0 or 1.
class Directions {
 public:
  explicit Directions(const py::object& d) {
    py::array a = py::array::ensure(d);
    if (!a) throw std::invalid_argument("d: expected 0, 1 or an array of them");
    const char kind = a.dtype().kind();
    if (kind == 'i' || kind == 'u' || kind == 'b') {
      ints_ = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(a);
      init(ints_, ints_.data());
    } else {
      doubles_ = DoubleArray::ensure(a);
      if (!doubles_) throw std::invalid_argument("d: expected 0, 1 or an array of them");
      init(doubles_, doubles_.data());
    }
  }
  // The direction of element i, or nullopt when it is neither 0 nor 1.
  std::optional<Direction> operator[](py::ssize_t i) const {
    const double v = int_data_ ? static_cast<double>(int_data_[i * stride_]) : dbl_data_[i * stride_];
    if (v == 0.0) return Direction::Anticlockwise;
    if (v == 1.0) return Direction::Clockwise;
    return std::nullopt;
  }
  double raw(py::ssize_t i) const {
    return int_data_ ? static_cast<double>(int_data_[i * stride_]) : dbl_data_[i * stride_];
  }
  py::ssize_t size() const { return size_; }
  bool isScalar() const { return scalar_; }

 private:
  void init(const py::array& a, const void* data) {
    if (a.ndim() > 1)
      throw std::invalid_argument("d: expected a scalar or an array of shape (N,), got shape " +
                                  shapeText(a));
    size_ = a.size();
    scalar_ = a.ndim() == 0;
    stride_ = size_ == 1 ? 0 : 1;
    if (a.dtype().kind() == 'f') dbl_data_ = static_cast<const double*>(data);
    else int_data_ = static_cast<const long long*>(data);
  }
  py::array_t<long long, py::array::c_style | py::array::forcecast> ints_;
  DoubleArray doubles_;
  const long long* int_data_ = nullptr;
  const double* dbl_data_ = nullptr;
  py::ssize_t size_ = 0, stride_ = 0;
  bool scalar_ = false;
};

// Runs body(i) for i in [0, n) with the GIL released. The first std::invalid_argument stops the
// loop and is raised (as ValueError) with its element named: "element 3: R = nan: ...".
template <class Body>
void forEachElement(py::ssize_t n, bool scalar, Body&& body) {
  std::string error;
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i) {
      try {
        body(i);
      } catch (const std::invalid_argument& e) {
        error = (scalar ? std::string() : "element " + std::to_string(i) + ": ") + e.what();
        break;
      }
    }
  }
  if (!error.empty()) throw std::invalid_argument(error);
}

void copyWheels(const PerWheel<double>& from, double* to) {
  for (std::size_t k = 0; k < 4; ++k) to[k] = from[k];
}

PerWheel<double> rowWheels(const double* row) {
  return {row[0], row[1], row[2], row[3]};
}

Algorithm parseAlgorithm(const std::string& name) {
  if (name == "constrained") return Algorithm::Constrained;
  if (name == "generic") return Algorithm::Generic;
  throw std::invalid_argument("algorithm = '" + name + "': must be 'constrained' or 'generic'");
}

// The shared body of constrained_maneuver, generic_maneuver and maneuver (full: also r,
// singular and omega).
py::tuple maneuverBatch(const RobotGeometry& geom, DoubleArray R_in, DoubleArray beta_in,
                        const py::object& d_in, const py::object& V_in,
                        const py::object& omega_in, Algorithm algorithm, bool full) {
  if (V_in.is_none() == omega_in.is_none())
    throw std::invalid_argument(
        "V, omega: give exactly one of them (a point turn, R = 0, needs omega)");
  const bool rate_is_omega = V_in.is_none();
  const char* rate_name = rate_is_omega ? "omega" : "V";
  const Column R(std::move(R_in), "R"), beta(std::move(beta_in), "beta");
  const Directions d(d_in);
  const Column rate(py::cast<DoubleArray>(rate_is_omega ? omega_in : V_in), rate_name);
  py::ssize_t n = broadcastLength({{&R, "R"}, {&beta, "beta"}, {&rate, rate_name}});
  if (d.size() != 1) {
    if (n != 1 && d.size() != n)
      throw std::invalid_argument("d: length " + std::to_string(d.size()) +
                                  " does not match the other inputs' length " + std::to_string(n));
    n = d.size();
  }
  const bool scalar = R.isScalar() && beta.isScalar() && d.isScalar() && rate.isScalar();
  py::array_t<double> delta = newRows(n, 4, scalar), V = newRows(n, 4, scalar);
  py::array_t<double> r, omega;
  py::array_t<bool> singular;
  if (full) {
    r = newRows(n, 4, scalar);
    omega = newElements<double>(n, scalar);
    singular = scalar ? py::array_t<bool>({py::ssize_t{4}}) : py::array_t<bool>({n, py::ssize_t{4}});
  }
  double* delta_out = delta.mutable_data();
  double* V_out = V.mutable_data();
  double* r_out = full ? r.mutable_data() : nullptr;
  double* omega_out = full ? omega.mutable_data() : nullptr;
  bool* singular_out = full ? singular.mutable_data() : nullptr;
  forEachElement(n, scalar, [&](py::ssize_t i) {
    const std::optional<Direction> dir = d[i];
    if (!dir)
      throw std::invalid_argument("d = " + std::to_string(d.raw(i)) +
                                  ": must be 0 (anticlockwise) or 1 (clockwise)");
    const Icr icr = Icr::polar(R[i], beta[i], *dir);
    const IcrMotion motion = rate_is_omega ? IcrMotion::withOmega(icr, rate[i])
                                           : IcrMotion::withSpeed(icr, rate[i]);
    const WheelCommands c = algorithm == Algorithm::Constrained ? constrainedManeuver(geom, motion)
                                                                : genericManeuver(geom, motion);
    copyWheels(c.delta, delta_out + 4 * i);
    copyWheels(c.V, V_out + 4 * i);
    if (!full) return;
    copyWheels(c.r, r_out + 4 * i);
    for (std::size_t k = 0; k < 4; ++k) singular_out[4 * i + static_cast<py::ssize_t>(k)] = c.singular[k];
    omega_out[i] = c.omega;
  });
  if (full) return py::make_tuple(delta, V, r, singular, omega);
  return py::make_tuple(delta, V);
}

// saturate over (4,) or (N, 4) wheel speeds V and radii r: (V scaled, scale, wheel, limit code).
py::tuple saturateBatch(DoubleArray V_in, DoubleArray r_in, const RobotLimits& limits) {
  limits.validateWheel();
  const WheelRows V(std::move(V_in), "V"), r(std::move(r_in), "r");
  if (V.rows() != r.rows() || V.isSingle() != r.isSingle())
    throw std::invalid_argument("r: shape does not match V's");
  const py::ssize_t n = V.rows();
  const bool single = V.isSingle();
  py::array_t<double> V_out = newRows(n, 4, single), scale = newElements<double>(n, single);
  py::array_t<int> wheel = newElements<int>(n, single), limit = newElements<int>(n, single);
  double* vo = V_out.mutable_data();
  double* so = scale.mutable_data();
  int* wo = wheel.mutable_data();
  int* lo = limit.mutable_data();
  forEachElement(n, single, [&](py::ssize_t i) {
    WheelCommands c;
    c.V = rowWheels(V.row(i));
    c.r = rowWheels(r.row(i));
    for (std::size_t k = 0; k < 4; ++k) {
      if (std::isnan(c.V[k])) throw std::invalid_argument("V" + std::to_string(k + 1) + " = nan");
      if (!(c.r[k] >= 0.0))
        throw std::invalid_argument("r" + std::to_string(k + 1) + " = " + std::to_string(c.r[k]) +
                                    ": must be >= 0");
    }
    const Saturation sat = computeSaturation(c, limits);
    copyWheels(applySaturation(c, sat).V, vo + 4 * i);
    so[i] = sat.scale;
    wo[i] = sat.wheel;
    lo[i] = static_cast<int>(sat.limit);
  });
  return py::make_tuple(V_out, scale, wheel, limit);
}

// icr_from_steering over (4,) or (N, 4) angles: (kind code, R, beta, residual, wheels_used).
py::tuple icrFromSteeringBatch(const RobotGeometry& geom, DoubleArray delta_in,
                               const py::object& ignore_in) {
  const WheelRows delta(std::move(delta_in), "delta");
  PerWheel<bool> ignore{};
  if (!ignore_in.is_none()) {
    const auto v = py::cast<std::vector<bool>>(ignore_in);
    if (v.size() != 4) throw std::invalid_argument("ignore: expected 4 booleans (wheels 1..4)");
    for (std::size_t k = 0; k < 4; ++k) ignore[k] = v[k];
  }
  const py::ssize_t n = delta.rows();
  const bool single = delta.isSingle();
  py::array_t<int> kind = newElements<int>(n, single), used = newElements<int>(n, single);
  py::array_t<double> R = newElements<double>(n, single), beta = newElements<double>(n, single),
                      residual = newElements<double>(n, single);
  int* ko = kind.mutable_data();
  int* uo = used.mutable_data();
  double *Ro = R.mutable_data(), *bo = beta.mutable_data(), *ro = residual.mutable_data();
  forEachElement(n, single, [&](py::ssize_t i) {
    const IcrEstimate e = icrFromSteering(geom, rowWheels(delta.row(i)), ignore);
    ko[i] = static_cast<int>(e.kind);
    Ro[i] = e.R;
    bo[i] = e.beta;
    ro[i] = e.residual;
    uo[i] = e.wheels_used;
  });
  return py::make_tuple(kind, R, beta, residual, used);
}

// twist_from_wheels over (4,) or (N, 4) wheel states: (twist (N, 3), residual (N,)).
py::tuple twistFromWheelsBatch(const RobotGeometry& geom, DoubleArray delta_in, DoubleArray V_in) {
  const WheelRows delta(std::move(delta_in), "delta"), V(std::move(V_in), "V");
  if (delta.rows() != V.rows() || delta.isSingle() != V.isSingle())
    throw std::invalid_argument("V: shape does not match delta's");
  const py::ssize_t n = delta.rows();
  const bool single = delta.isSingle();
  py::array_t<double> twist = newRows(n, 3, single), residual = newElements<double>(n, single);
  double *to = twist.mutable_data(), *ro = residual.mutable_data();
  forEachElement(n, single, [&](py::ssize_t i) {
    const TwistEstimate e = twistFromWheels(geom, rowWheels(delta.row(i)), rowWheels(V.row(i)));
    to[3 * i] = e.twist.vx;
    to[3 * i + 1] = e.twist.vy;
    to[3 * i + 2] = e.twist.omega;
    ro[i] = e.residual;
  });
  return py::make_tuple(twist, residual);
}

// icr_from_twist over scalars or (N,) arrays: (R, beta, d, V, omega) of IcrMotion::fromTwist.
py::tuple icrFromTwistBatch(DoubleArray vx_in, DoubleArray vy_in, DoubleArray omega_in) {
  const Column vx(std::move(vx_in), "vx"), vy(std::move(vy_in), "vy"),
      om(std::move(omega_in), "omega");
  const py::ssize_t n = broadcastLength({{&vx, "vx"}, {&vy, "vy"}, {&om, "omega"}});
  const bool scalar = vx.isScalar() && vy.isScalar() && om.isScalar();
  py::array_t<double> R = newElements<double>(n, scalar), beta = newElements<double>(n, scalar),
                      V = newElements<double>(n, scalar), omega = newElements<double>(n, scalar);
  py::array_t<int> d = newElements<int>(n, scalar);
  double *Ro = R.mutable_data(), *bo = beta.mutable_data(), *Vo = V.mutable_data(),
         *oo = omega.mutable_data();
  int* dout = d.mutable_data();
  forEachElement(n, scalar, [&](py::ssize_t i) {
    const IcrMotion m = IcrMotion::fromTwist({vx[i], vy[i], om[i]});
    Ro[i] = m.icr.R();
    bo[i] = m.icr.beta();
    dout[i] = static_cast<int>(m.icr.direction());
    Vo[i] = m.V;
    oo[i] = m.omega;
  });
  return py::make_tuple(R, beta, d, V, omega);
}

RobotLimits makeLimits(double v_max, double mu, double g, double steer_min, double steer_max,
                       double steer_rate_max, double steer_accel_max, double steer_lag_tau,
                       double drive_accel_max) {
  const RobotLimits l{.v_max = v_max, .mu = mu, .g = g, .steer_min = steer_min,
                      .steer_max = steer_max, .steer_rate_max = steer_rate_max,
                      .steer_accel_max = steer_accel_max, .steer_lag_tau = steer_lag_tau,
                      .drive_accel_max = drive_accel_max};
  l.validate();
  return l;
}

}  // namespace

void bindKinematics(py::module_& m) {
  py::class_<RobotGeometry>(m, "RobotGeometry", R"doc(
Geometry of a 4WS4WD robot: axle distance L and track width W (m, between wheel contact
points). Body frame: origin at the centre of the contact points, x forward, y left; wheels
1..4 (index 0..3) front-left, front-right, rear-left, rear-right.

>>> geom = fourws.RobotGeometry(L=0.522, W=0.593)   # or RobotGeometry.paper()
)doc")
      .def(py::init<double, double>(), "L"_a, "W"_a,
           "Raises ValueError naming L or W when not finite and > 0.")
      .def_static("paper", &RobotGeometry::paper, "The seed paper's robot: L = 0.522 m, W = 0.593 m.")
      .def_property_readonly("L", &RobotGeometry::L, "axle distance, m")
      .def_property_readonly("W", &RobotGeometry::W, "track width, m")
      .def_property_readonly("p", &RobotGeometry::p, "distance origin - contact point, m")
      .def_property_readonly("gamma0", &RobotGeometry::gamma0, "atan(W / L), rad")
      .def_property_readonly(
          "wheels",
          [](const RobotGeometry& g) {
            py::array_t<double> out({py::ssize_t{4}, py::ssize_t{2}});
            for (int i = 0; i < 4; ++i) {
              out.mutable_at(i, 0) = g.wheel(i).x();
              out.mutable_at(i, 1) = g.wheel(i).y();
            }
            return out;
          },
          "contact points of wheels 1..4 in the body frame, shape (4, 2), m")
      .def("__repr__", [](const RobotGeometry& g) {
        return "RobotGeometry(L=" + std::string(py::str(py::float_(g.L()))) +
               ", W=" + std::string(py::str(py::float_(g.W()))) + ")";
      });

  const RobotLimits dflt;
  py::class_<RobotLimits>(m, "RobotLimits", R"doc(
The robot's limits (SI units), validated at construction. v_max, mu and the rate and
acceleration limits may be inf (no limit). Defaults: the paper robot as the project assumes it.
)doc")
      .def(py::init(&makeLimits), "v_max"_a = dflt.v_max, "mu"_a = dflt.mu, "g"_a = dflt.g,
           "steer_min"_a = dflt.steer_min, "steer_max"_a = dflt.steer_max,
           "steer_rate_max"_a = dflt.steer_rate_max, "steer_accel_max"_a = dflt.steer_accel_max,
           "steer_lag_tau"_a = dflt.steer_lag_tau, "drive_accel_max"_a = dflt.drive_accel_max,
           "Raises ValueError naming the field and value.")
      .def_static("paper", &RobotLimits::paper)
      .def_static("unlimited", &RobotLimits::unlimited)
      .def_static("wheel_only", &RobotLimits::wheelOnly, "v_max"_a, "mu"_a, "g"_a = 9.81,
                  "Only the per-wheel speed limits of eqs. 44/56 (for saturate).")
      .def_readonly("v_max", &RobotLimits::v_max)
      .def_readonly("mu", &RobotLimits::mu)
      .def_readonly("g", &RobotLimits::g)
      .def_readonly("steer_min", &RobotLimits::steer_min)
      .def_readonly("steer_max", &RobotLimits::steer_max)
      .def_readonly("steer_rate_max", &RobotLimits::steer_rate_max)
      .def_readonly("steer_accel_max", &RobotLimits::steer_accel_max)
      .def_readonly("steer_lag_tau", &RobotLimits::steer_lag_tau)
      .def_readonly("drive_accel_max", &RobotLimits::drive_accel_max)
      .def("__repr__", [](const RobotLimits& l) {
        auto f = [](double v) { return std::string(py::str(py::float_(v))); };
        return "RobotLimits(v_max=" + f(l.v_max) + ", mu=" + f(l.mu) + ", g=" + f(l.g) +
               ", steer_min=" + f(l.steer_min) + ", steer_max=" + f(l.steer_max) +
               ", steer_rate_max=" + f(l.steer_rate_max) + ", steer_accel_max=" +
               f(l.steer_accel_max) + ", steer_lag_tau=" + f(l.steer_lag_tau) +
               ", drive_accel_max=" + f(l.drive_accel_max) + ")";
      });

  m.def(
      "_maneuver",
      [](const RobotGeometry& geom, DoubleArray R, DoubleArray beta, const py::object& d,
         const py::object& V, const py::object& omega, const std::string& algorithm, bool full) {
        return maneuverBatch(geom, std::move(R), std::move(beta), d, V, omega,
                             parseAlgorithm(algorithm), full);
      },
      "geom"_a, "R"_a, "beta"_a, "d"_a, "V"_a = py::none(), "omega"_a = py::none(),
      "algorithm"_a = "constrained", "full"_a = false);
  m.def("_saturate", &saturateBatch, "V"_a, "r"_a, "limits"_a);
  m.def("_icr_from_steering", &icrFromSteeringBatch, "geom"_a, "delta"_a, "ignore"_a = py::none());
  m.def("twist_from_wheels", &twistFromWheelsBatch, "geom"_a, "delta"_a, "V"_a, R"doc(
Least-squares body twist (vx, vy, omega) from wheel states delta, V of shape (4,) or (N, 4).
Returns (twist, residual): shape (3,) / (N, 3) and () / (N,); the residual (m/s, RMS over the
wheels) measures the slip the wheel states force on a rigid body.
)doc");
  m.def("_icr_from_twist", &icrFromTwistBatch, "vx"_a, "vy"_a, "omega"_a);
  m.attr("inf") = kInf;
}

}  // namespace fourws::python
