#include "app/reports/json_output.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

namespace omnicaster {

nlohmann::json json_number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

void append_csv_line(std::string& out, std::span<const double> values) {
  std::array<char, 32> buffer{};
  for (std::size_t j = 0; j < values.size(); ++j) {
    if (j > 0) out += ',';
    if (!std::isfinite(values[j])) continue;
    const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), values[j]).ptr;
    out.append(buffer.data(), end);
  }
  out += '\n';
}

void append_csv_header(std::string& out, std::span<const std::string> columns) {
  for (std::size_t j = 0; j < columns.size(); ++j) (out += j ? "," : "") += columns[j];
  out += '\n';
}

std::string column(std::string_view text, int width) {
  const auto size = static_cast<int>(text.size());
  return std::string(static_cast<std::size_t>(std::max(1, width - size)), ' ') + std::string(text);
}

std::string Table::csv() const {
  std::string out;
  append_csv_header(out, columns);
  for (const auto& row : rows) append_csv_line(out, row);
  return out;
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
