#include "app/files/telemetry_file.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "app/files/input_error.hpp"
#include "app/files/toml_helpers.hpp"

namespace omnicaster {

namespace {

using toml_helpers::printable;

// The lines of a stream, each at most kMaxTelemetryLine bytes, read in blocks.
class LineReader {
 public:
  LineReader(std::istream& in, const std::string& source) : in_(in), source_(source) {}

  // The next line without its "\n" (or "\r\n"), or false at the end.
  bool next(std::string& line) {
    line.clear();
    for (;;) {
      if (at_ == end_ && !refill()) {
        if (line.empty()) return false;
        ++number_;
        break;
      }
      const char* newline = static_cast<const char*>(std::memchr(at_, '\n', end_ - at_));
      const char* stop = newline != nullptr ? newline : end_;
      if (line.size() + static_cast<std::size_t>(stop - at_) > kMaxTelemetryLine) {
        throw InputError(source_, number_ + 1,
                         "a line longer than " + std::to_string(kMaxTelemetryLine >> 20) +
                             " MiB (not a telemetry CSV?)");
      }
      line.append(at_, stop);
      at_ = stop;
      if (newline != nullptr) {
        ++at_;
        ++number_;
        break;
      }
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }

  int number() const { return number_; }

 private:
  bool refill() {
    if (!in_) return false;
    in_.read(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    if (in_.bad()) throw InputError(source_, 0, "cannot read the telemetry file: read error");
    at_ = buffer_.data();
    end_ = at_ + in_.gcount();
    return at_ != end_;
  }

  std::istream& in_;
  const std::string& source_;
  std::vector<char> buffer_ = std::vector<char>(1 << 16);
  const char* at_ = nullptr;
  const char* end_ = nullptr;
  int number_ = 0;
};

// The cells of one line, split at commas.
void split_cells(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  for (;;) {
    const std::size_t comma = line.find(',');
    out.push_back(line.substr(0, comma));
    if (comma == std::string_view::npos) return;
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

bool TelemetryTable::has(std::string_view name) const {
  return std::ranges::find(header, name) != header.end();
}

TelemetryTable read_telemetry_csv(std::istream& in, const std::string& source,
                                  const ColumnFilter& keep) {
  TelemetryTable t;
  t.source = source;
  LineReader reader(in, source);
  std::string line;
  std::vector<std::string_view> cells;
  std::vector<std::size_t> kept;  // the kept columns' places in a line
  while (reader.next(line)) {
    std::string_view text = line;
    // a byte-order mark (a spreadsheet's UTF-8) is not part of the first name
    if (reader.number() == 1 && text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
    if (text.empty()) continue;
    split_cells(text, cells);
    if (t.header.empty()) {
      for (std::size_t k = 0; k < cells.size(); ++k) {
        const std::string name(cells[k]);
        if (name.empty()) {
          throw InputError(source, reader.number(), "an empty column name in the header");
        }
        if (t.has(name)) {
          throw InputError(source, reader.number(),
                           "column '" + printable(name) + "' is named twice in the header");
        }
        t.header.push_back(name);
        if (!keep || keep(name)) {
          t.columns.push_back(name);
          kept.push_back(k);
        }
      }
      continue;
    }
    if (cells.size() != t.header.size()) {
      throw InputError(source, reader.number(),
                       "expected " + std::to_string(t.header.size()) +
                           " cells (one per column), got " + std::to_string(cells.size()));
    }
    std::vector<double> row;
    row.reserve(kept.size());
    for (std::size_t c = 0; c < kept.size(); ++c) {
      const std::string_view cell = cells[kept[c]];
      if (cell.empty()) {  // undefined at this step
        row.push_back(std::numeric_limits<double>::quiet_NaN());
        continue;
      }
      // from_chars: no copy and no locale; "nan", "inf" and what overflows a double are refused
      double v = 0.0;
      const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (error != std::errc() || end != cell.data() + cell.size() || !std::isfinite(v)) {
        throw InputError(source, reader.number(),
                         "column '" + printable(t.columns[c]) + "': not a finite number: '" +
                             printable(cell.substr(0, 40)) + "'");
      }
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
    t.lines.push_back(reader.number());
  }
  if (t.header.empty()) throw InputError(source, 1, "no header line (an empty file)");
  if (t.rows.empty()) throw InputError(source, reader.number(), "no rows after the header");
  return t;
}

TelemetryTable parse_telemetry_csv(std::string_view text, const std::string& source,
                                   const ColumnFilter& keep) {
  std::istringstream in{std::string(text)};
  return read_telemetry_csv(in, source, keep);
}

TelemetryTable load_telemetry_csv(const std::filesystem::path& path, const ColumnFilter& keep) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path.string(), 0, "cannot read the telemetry file: it is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path.string(), 0,
                     "cannot read the telemetry file: " + std::string(std::strerror(errno)));
  }
  return read_telemetry_csv(in, path.string(), keep);
}

}  // namespace omnicaster
