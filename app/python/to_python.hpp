// Report JSON as Python objects for the package (app/python/README.md): objects as dicts, lists of
// numbers as numpy arrays (null as NaN), lists of equal-length number lists as 2-D arrays, the
// rest as lists.
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "app/reports/json_output.hpp"

namespace omnicaster::python {

pybind11::object to_python(const nlohmann::json& value);
// A table's columns as a dict of 1-D float arrays, by column name.
pybind11::dict columns_to_python(const Table& table);

}  // namespace omnicaster::python
