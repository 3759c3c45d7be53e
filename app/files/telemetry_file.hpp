// Telemetry CSV read back (what `simulate --telemetry` writes, README.md, simulate): a header of
// column names, then rows of numbers. For figures and calibration from a run recorded earlier.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace omnicaster {

struct TelemetryTable {
  std::string source;                     // the file's name in errors
  std::vector<std::string> columns;       // the header's names, in order
  std::vector<std::vector<double>> rows;  // one per data line, each as long as `columns`
  std::vector<int> lines;                 // each row's line in the file (1-based)

  // The index of column `name`.
  // @throws InputError naming the file and the missing column (and what it is needed for).
  std::size_t column(std::string_view name, std::string_view needed_for) const;
};

// Parses CSV text; `source` names it in errors. Cells are numbers (nan and inf as C++ reads them).
// @throws InputError at the line of the first problem: no header, a row with another number of
//   cells than the header, a cell that is not a number, no rows at all.
TelemetryTable parse_telemetry_csv(std::string_view text, const std::string& source);

// @throws InputError naming the file when it cannot be read; as parse_telemetry_csv otherwise.
TelemetryTable load_telemetry_csv(const std::filesystem::path& path);

}  // namespace omnicaster
