#include "app/python/arguments.hpp"

#include <pybind11/numpy.h>

#include <cmath>

#include "app/files/input_error.hpp"

namespace omnicaster::python {

namespace py = pybind11;

namespace {

// As numpy prints it: (3,) or (2, 2).
std::string shape_text(const py::array& a) {
  std::string out = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) {
    out += (k ? ", " : "") + std::to_string(a.shape(k));
  }
  return out + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

Eigen::VectorXd vector_argument(const py::handle& value, const std::string& name, Eigen::Index size,
                                const std::string& what) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  } catch (const py::error_already_set&) {
    a = {};
  }
  if (!a) throw InputError(name, 0, "expected " + what + " (numbers)");
  if (a.ndim() != 1 || (size >= 0 && a.shape(0) != size)) {
    throw InputError(name, 0, "expected " + what + ", got shape " + shape_text(a));
  }
  Eigen::VectorXd v(a.shape(0));
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    v[i] = a.at(i);
    if (!std::isfinite(v[i])) {
      throw InputError(name, 0, "element " + std::to_string(i) + " is not a finite number");
    }
  }
  return v;
}

double number_argument(const py::handle& value, const std::string& name) {
  double v = 0;
  try {
    v = py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>();
  } catch (const py::error_already_set&) {
    throw InputError(name, 0, "expected a number");
  }
  if (!std::isfinite(v)) throw InputError(name, 0, "must be a finite number");
  return v;
}

}  // namespace omnicaster::python
