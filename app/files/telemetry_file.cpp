#include "app/files/telemetry_file.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

#include "app/files/input_error.hpp"

namespace omnicaster {

namespace {

std::vector<std::string_view> cells_of(std::string_view line) {
  std::vector<std::string_view> out;
  for (;;) {
    const std::size_t comma = line.find(',');
    out.push_back(line.substr(0, comma));
    if (comma == std::string_view::npos) return out;
    line.remove_prefix(comma + 1);
  }
}

}  // namespace

std::size_t TelemetryTable::column(std::string_view name, std::string_view needed_for) const {
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (columns[k] == name) return k;
  }
  throw InputError(source, 1,
                   "no column '" + std::string(name) + "' (" + std::string(needed_for) +
                       " needs it; the telemetry of `omnicaster simulate --telemetry` has it)");
}

TelemetryTable parse_telemetry_csv(std::string_view text, const std::string& source) {
  TelemetryTable t;
  t.source = source;
  int line_number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    const std::vector<std::string_view> cells = cells_of(line);
    if (t.columns.empty()) {
      for (const std::string_view c : cells) {
        if (c.empty()) throw InputError(source, line_number, "an empty column name in the header");
        t.columns.emplace_back(c);
      }
      continue;
    }
    if (cells.size() != t.columns.size()) {
      throw InputError(source, line_number,
                       "expected " + std::to_string(t.columns.size()) +
                           " cells (one per column), got " + std::to_string(cells.size()));
    }
    std::vector<double> row;
    row.reserve(cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k) {
      // from_chars reads "nan" and "inf", which the telemetry writes, as strtod does (a leading
      // '+' aside), without a copy or the locale
      double v = 0.0;
      const std::string_view cell = cells[k];
      const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (cell.empty() || error != std::errc() || end != cell.data() + cell.size()) {
        throw InputError(
            source, line_number,
            "column '" + t.columns[k] + "': not a number: '" + std::string(cell) + "'");
      }
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
    t.lines.push_back(line_number);
  }
  if (t.columns.empty()) throw InputError(source, 1, "no header line (an empty file)");
  if (t.rows.empty()) throw InputError(source, line_number, "no rows after the header");
  return t;
}

TelemetryTable load_telemetry_csv(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "cannot read the telemetry file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_telemetry_csv(text.str(), path.string());
}

}  // namespace omnicaster
