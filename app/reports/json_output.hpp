// The reports' shared output forms: numbers, vectors and matrices as JSON (non-finite as null),
// and a table of named numeric columns as CSV or JSON.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace omnicaster {

// A finite number, else null.
nlohmann::json json_number(double value);
// A matrix as a list of rows.
template <typename Derived>
nlohmann::json json_rows(const Eigen::MatrixBase<Derived>& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(json_number(m(i, j)));
    rows.push_back(row);
  }
  return rows;
}
template <typename Derived>
nlohmann::json json_vector(const Eigen::MatrixBase<Derived>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(json_number(v[i]));
  return out;
}

// One CSV line of numbers, each the shortest text that reads back to it; an empty cell where a
// value is undefined (NaN) and for ±inf, so that no cell reads "nan" or "inf".
void append_csv_line(std::string& out, std::span<const double> values);
// The header line of `columns`.
void append_csv_header(std::string& out, std::span<const std::string> columns);

// `text` right-aligned in `width` columns of a terminal table, after at least one space: a wide
// number widens its column instead of running into the one before.
std::string column(std::string_view text, int width);

// A table of named numeric columns, written as CSV or as JSON arrays per column.
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  std::string csv() const;
  nlohmann::json json_columns() const;
};

}  // namespace omnicaster
