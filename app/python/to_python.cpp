#include "app/python/to_python.hpp"

#include <pybind11/numpy.h>

#include <limits>
#include <optional>

namespace omnicaster::python {

namespace py = pybind11;

namespace {

bool is_number_or_null(const nlohmann::json& v) {
  return v.is_number() || v.is_null();
}

double number_of(const nlohmann::json& v) {
  return v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
}

// The array's shape when it is a vector or matrix of numbers (some null): {n} or {rows, cols}.
std::optional<std::vector<py::ssize_t>> numeric_shape(const nlohmann::json& list) {
  if (list.empty()) return std::nullopt;
  bool any_number = false;
  bool all_scalars = true;
  for (const auto& v : list) {
    if (!is_number_or_null(v)) all_scalars = false;
    any_number = any_number || v.is_number();
  }
  if (all_scalars) {
    if (!any_number) return std::nullopt;  // only nulls: no type to give it
    return std::vector<py::ssize_t>{static_cast<py::ssize_t>(list.size())};
  }
  const std::size_t cols = list.front().is_array() ? list.front().size() : 0;
  if (cols == 0) return std::nullopt;
  for (const auto& row : list) {
    if (!row.is_array() || row.size() != cols) return std::nullopt;
    for (const auto& v : row) {
      if (!is_number_or_null(v)) return std::nullopt;
    }
  }
  return std::vector<py::ssize_t>{static_cast<py::ssize_t>(list.size()),
                                  static_cast<py::ssize_t>(cols)};
}

bool all_integers(const nlohmann::json& list) {
  for (const auto& v : list) {
    if (v.is_array()) {
      if (!all_integers(v)) return false;
    } else if (!v.is_number_integer()) {
      return false;
    }
  }
  return true;
}

template <typename T>
py::array numeric_array(const nlohmann::json& list, const std::vector<py::ssize_t>& shape) {
  py::array_t<T> out(shape);
  T* data = out.mutable_data();
  std::size_t k = 0;
  for (const auto& v : list) {
    if (v.is_array()) {
      for (const auto& x : v) data[k++] = static_cast<T>(x.is_null() ? 0 : x.get<T>());
    } else {
      data[k++] = static_cast<T>(v.get<T>());
    }
  }
  return out;
}

template <>
py::array numeric_array<double>(const nlohmann::json& list, const std::vector<py::ssize_t>& shape) {
  py::array_t<double> out(shape);
  double* data = out.mutable_data();
  std::size_t k = 0;
  for (const auto& v : list) {
    if (v.is_array()) {
      for (const auto& x : v) data[k++] = number_of(x);
    } else {
      data[k++] = number_of(v);
    }
  }
  return out;
}

}  // namespace

py::object to_python(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(value.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(value.get<long long>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(value.get<unsigned long long>());
    case nlohmann::json::value_t::number_float:
      return py::float_(value.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(value.get<std::string>());
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (const auto& [key, item] : value.items()) out[py::str(key)] = to_python(item);
      return out;
    }
    case nlohmann::json::value_t::array: {
      if (const auto shape = numeric_shape(value)) {
        return all_integers(value) ? numeric_array<long long>(value, *shape)
                                   : numeric_array<double>(value, *shape);
      }
      py::list out;
      for (const auto& item : value) out.append(to_python(item));
      return out;
    }
    default:
      return py::none();
  }
}

py::dict columns_to_python(const Table& table) {
  py::dict out;
  const auto rows = static_cast<py::ssize_t>(table.rows.size());
  for (std::size_t j = 0; j < table.columns.size(); ++j) {
    py::array_t<double> column(rows);
    double* data = column.mutable_data();
    for (py::ssize_t i = 0; i < rows; ++i) data[i] = table.rows[static_cast<std::size_t>(i)][j];
    out[py::str(table.columns[j])] = column;
  }
  return out;
}

}  // namespace omnicaster::python
