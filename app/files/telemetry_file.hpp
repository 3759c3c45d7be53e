// Telemetry CSV read back (what `simulate --telemetry` writes, app/cli/README.md, Telemetry): a
// header of column names, then rows of numbers, an empty cell where a value is undefined. For
// figures, calibration and trajectories from a run recorded earlier. Read line by line, each line
// at most kMaxTelemetryLine bytes, and only the columns asked for are kept.
#pragma once

#include <filesystem>
#include <functional>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

namespace omnicaster {

inline constexpr std::size_t kMaxTelemetryLine = std::size_t{1} << 20;  // 1 MiB

struct TelemetryTable {
  std::string source;                     // the file's name in errors
  std::vector<std::string> header;        // every column the file has, in order
  std::vector<std::string> columns;       // the columns kept, in order
  std::vector<std::vector<double>> rows;  // one per data line, a value per kept column (NaN: empty)
  std::vector<int> lines;                 // each row's line in the file (1-based)

  // The index of kept column `name`.
  // @throws InputError naming the file and the missing column (and what it is needed for).
  std::size_t column(std::string_view name, std::string_view needed_for) const;
  // Row `row`'s line in the file, 0 when it was not read from one.
  int line(std::size_t row) const { return row < lines.size() ? lines[row] : 0; }
  // Whether the file has column `name` (kept or not).
  bool has(std::string_view name) const;
};

// Which columns to keep; empty keeps all.
using ColumnFilter = std::function<bool(std::string_view name)>;

// Reads CSV from `in`; `source` names it in errors. A kept cell is a finite number or empty.
// @throws InputError at the line of the first problem: no header, an empty or repeated column
//   name, a line longer than kMaxTelemetryLine, a row with another number of cells than the
//   header, a kept cell that is not a finite number ("nan" and "inf" included), no rows at all.
TelemetryTable read_telemetry_csv(std::istream& in, const std::string& source,
                                  const ColumnFilter& keep = {});
// The same from text.
TelemetryTable parse_telemetry_csv(std::string_view text, const std::string& source,
                                   const ColumnFilter& keep = {});

// @throws InputError naming the file when it cannot be read (a directory, missing); as
//   read_telemetry_csv otherwise.
TelemetryTable load_telemetry_csv(const std::filesystem::path& path, const ColumnFilter& keep = {});

}  // namespace omnicaster
