#include "arrays.hpp"

#include <cmath>
#include <sstream>

namespace fourws::python {

std::string shapeText(const py::array& a) {
  std::ostringstream os;
  os << '(';
  for (py::ssize_t k = 0; k < a.ndim(); ++k) os << (k ? ", " : "") << a.shape(k);
  os << (a.ndim() == 1 ? ",)" : ")");
  return os.str();
}

Column::Column(DoubleArray a, const char* name) : array_(std::move(a)) {
  if (array_.ndim() > 1)
    throw std::invalid_argument(std::string(name) +
                                ": expected a scalar or an array of shape (N,), got shape " +
                                shapeText(array_));
  data_ = array_.data();
  size_ = array_.size();
  scalar_ = array_.ndim() == 0;
  stride_ = size_ == 1 ? 0 : 1;
}

py::ssize_t broadcastLength(std::initializer_list<std::pair<const Column*, const char*>> cols) {
  py::ssize_t n = 1;
  const char* first = nullptr;
  for (const auto& [c, name] : cols) {
    if (!c || c->size() == 1) continue;
    if (first && c->size() != n)
      throw std::invalid_argument(std::string(name) + ": length " + std::to_string(c->size()) +
                                  " does not match " + first + "'s length " + std::to_string(n));
    n = c->size();
    first = name;
  }
  return n;
}

WheelRows::WheelRows(DoubleArray a, const char* name) : array_(std::move(a)) {
  const bool ok = (array_.ndim() == 1 && array_.shape(0) == 4) ||
                  (array_.ndim() == 2 && array_.shape(1) == 4);
  if (!ok)
    throw std::invalid_argument(std::string(name) +
                                ": expected an array of shape (4,) or (N, 4), got shape " +
                                shapeText(array_));
  data_ = array_.data();
  single_ = array_.ndim() == 1;
  rows_ = single_ ? 1 : array_.shape(0);
}

py::array_t<double> newRows(py::ssize_t n, py::ssize_t cols, bool single) {
  if (single) return py::array_t<double>({cols});
  return py::array_t<double>({n, cols});
}

Pose2 poseArg(const py::handle& obj, const char* name) {
  DoubleArray a;
  try {
    a = py::cast<DoubleArray>(obj);
  } catch (const py::cast_error&) {
    throw std::invalid_argument(std::string(name) + ": expected (x, y, yaw), got " +
                                std::string(py::str(py::repr(obj))));
  }
  if (a.ndim() != 1 || a.shape(0) != 3)
    throw std::invalid_argument(std::string(name) + ": expected (x, y, yaw), got shape " +
                                shapeText(a));
  return {a.at(0), a.at(1), a.at(2)};
}

PerWheel<double> wheelsArg(const py::handle& obj, const char* name) {
  PerWheel<double> w{};
  if (obj.is_none()) return w;
  DoubleArray a = py::cast<DoubleArray>(obj);
  if (a.ndim() != 1 || a.shape(0) != 4)
    throw std::invalid_argument(std::string(name) + ": expected 4 values (wheels 1..4), got shape " +
                                shapeText(a));
  for (std::size_t k = 0; k < 4; ++k) w[k] = a.at(static_cast<py::ssize_t>(k));
  return w;
}

std::vector<Pose2> pathArg(const py::handle& obj, const char* name) {
  DoubleArray a = py::cast<DoubleArray>(obj);
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw std::invalid_argument(std::string(name) +
                                ": expected an array of shape (N, 3) (x, y, yaw), got shape " +
                                shapeText(a));
  std::vector<Pose2> poses(static_cast<std::size_t>(a.shape(0)));
  const double* p = a.data();
  for (auto& q : poses) {
    q = {p[0], p[1], p[2]};
    p += 3;
  }
  return poses;
}

py::array_t<double> posesArray(const std::vector<Pose2>& poses) {
  py::array_t<double> out({static_cast<py::ssize_t>(poses.size()), py::ssize_t{3}});
  double* p = out.mutable_data();
  for (const Pose2& q : poses) {
    p[0] = q.x;
    p[1] = q.y;
    p[2] = q.yaw;
    p += 3;
  }
  return out;
}

py::array_t<double> wheelsArray(const PerWheel<double>& w) {
  py::array_t<double> out({py::ssize_t{4}});
  for (std::size_t k = 0; k < 4; ++k) out.mutable_data()[k] = w[k];
  return out;
}

}  // namespace fourws::python
