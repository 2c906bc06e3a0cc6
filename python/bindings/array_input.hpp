/// @file array_input.hpp
/// @brief Per-cycle inputs from Python in one C copy: a scan's ranges and a path arrive as
///        numpy arrays (or lists, which numpy converts in C), not element by element through
///        pybind11's list casters (a 348-point path took ~100 us that way, half a cycle).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstring>
#include <string>
#include <vector>

#include "dynamic_gap/geometry.hpp"

namespace dynamic_gap::python {

using DoubleArray = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;

/// A 1-D array of numbers as a vector; ValueError naming `name` otherwise.
inline std::vector<double> vector_from(const DoubleArray& a, const char* name) {
  if (a.ndim() != 1) {
    throw pybind11::value_error(std::string(name) + " must be a 1-D sequence of numbers (got " +
                                std::to_string(a.ndim()) + " dimensions)");
  }
  std::vector<double> out(static_cast<std::size_t>(a.shape(0)));
  if (!out.empty()) std::memcpy(out.data(), a.data(), out.size() * sizeof(double));
  return out;
}

/// An (N, 2) array of points (or an empty sequence) as a vector; ValueError naming `name`.
inline std::vector<Vec2> points_from(const DoubleArray& a, const char* name) {
  if (a.size() == 0) return {};
  if (a.ndim() != 2 || a.shape(1) != 2) {
    throw pybind11::value_error(std::string(name) + " must be a sequence of (x, y) points, an (N, 2) array");
  }
  std::vector<Vec2> out(static_cast<std::size_t>(a.shape(0)));
  const double* p = a.data();
  for (Vec2& v : out) {
    v = Vec2(p[0], p[1]);
    p += 2;
  }
  return out;
}

}  // namespace dynamic_gap::python
