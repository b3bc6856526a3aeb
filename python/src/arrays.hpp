#pragma once
// numpy conversions shared by the bindings: inputs are taken as C-contiguous float64 arrays
// (forcecast: at most one conversion, none for float64 input), outputs are new arrays.

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "fourws/geometry.hpp"
#include "fourws/pose.hpp"

namespace fourws::python {

namespace py = pybind11;
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// "(2, 3)": an array's shape as Python prints it.
std::string shapeText(const py::array& a);

/// A scalar or (N,) input broadcast over N elements (a scalar or a length-1 array repeats).
class Column {
 public:
  Column(DoubleArray a, const char* name);
  double operator[](py::ssize_t i) const { return data_[i * stride_]; }
  py::ssize_t size() const { return size_; }
  bool isScalar() const { return scalar_; }

 private:
  DoubleArray array_;  // keeps the buffer alive
  const double* data_;
  py::ssize_t size_, stride_;
  bool scalar_;
};

/// The common length of the columns: all of length N or broadcasting (size 1).
/// @throws std::invalid_argument naming the column whose length disagrees.
py::ssize_t broadcastLength(std::initializer_list<std::pair<const Column*, const char*>> cols);

/// A per-wheel input of shape (4,) or (N, 4): `rows()` is N (1 for (4,)).
class WheelRows {
 public:
  WheelRows(DoubleArray a, const char* name);
  const double* row(py::ssize_t i) const { return data_ + 4 * i; }
  py::ssize_t rows() const { return rows_; }
  bool isSingle() const { return single_; }

 private:
  DoubleArray array_;
  const double* data_;
  py::ssize_t rows_;
  bool single_;
};

/// A new float64 array of shape (n, cols), or (cols,) when `single`.
py::array_t<double> newRows(py::ssize_t n, py::ssize_t cols, bool single);
/// A new array of shape (n,), or a 0-d array when `single`.
template <class T>
py::array_t<T> newElements(py::ssize_t n, bool single) {
  if (single) return py::array_t<T>(std::vector<py::ssize_t>{});
  return py::array_t<T>({n});
}

/// A pose from a sequence (x, y, yaw). @throws std::invalid_argument naming `name`.
Pose2 poseArg(const py::handle& obj, const char* name);
/// Four per-wheel values from a sequence of length 4 (None gives zeros).
PerWheel<double> wheelsArg(const py::handle& obj, const char* name);
/// A path (N, 3) of poses x, y, yaw. @throws std::invalid_argument naming `name`.
std::vector<Pose2> pathArg(const py::handle& obj, const char* name);
/// The (N, 3) array of poses.
py::array_t<double> posesArray(const std::vector<Pose2>& poses);
py::array_t<double> wheelsArray(const PerWheel<double>& w);

}  // namespace fourws::python
