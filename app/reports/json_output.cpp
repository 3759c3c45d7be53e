#include "app/reports/json_output.hpp"

#include <cmath>
#include <sstream>

namespace omnicaster {

nlohmann::json json_number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

std::string Table::csv() const {
  std::ostringstream os;
  os.precision(17);
  for (std::size_t j = 0; j < columns.size(); ++j) os << (j ? "," : "") << columns[j];
  os << '\n';
  for (const auto& row : rows) {
    for (std::size_t j = 0; j < row.size(); ++j) os << (j ? "," : "") << row[j];
    os << '\n';
  }
  return os.str();
}

nlohmann::json Table::json_columns() const {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t j = 0; j < columns.size(); ++j) {
    nlohmann::json column = nlohmann::json::array();
    for (const auto& row : rows) column.push_back(json_number(row[j]));
    out[columns[j]] = column;
  }
  return out;
}

}  // namespace omnicaster
