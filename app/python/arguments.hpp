// Python arguments as the model's types, with one clear error naming the argument: vectors of
// the right length, finite numbers (app/python/README.md, Bad input).
#pragma once

#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include <string>

namespace omnicaster::python {

// A 1-D sequence or array of exactly `size` finite numbers (size < 0: any length).
// @throws InputError "<name>: expected ..., got shape (...)".
Eigen::VectorXd vector_argument(const pybind11::handle& value, const std::string& name,
                                Eigen::Index size, const std::string& what);
// A finite number. @throws InputError naming `name`.
double number_argument(const pybind11::handle& value, const std::string& name);

}  // namespace omnicaster::python
