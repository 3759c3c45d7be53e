// Shared by the TOML input parsers (robot files, demo scripts): one-line message text, nearest-name
// suggestions, error locations from toml++ nodes, numbers, and reading a whole file. Header-only
// (inline) so that each parser's library needs no extra source file.
#pragma once

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <toml++/toml.h>

#include "app/files/input_error.hpp"
#include "core/base/name_table.hpp"
#include "core/base/number_text.hpp"
#include "core/base/physical_range.hpp"
#include "core/base/units.hpp"

namespace omnicaster::toml_helpers {

// ---- text helpers for messages (which must stay on one line)

// `text` with control characters escaped as \xNN.
inline std::string printable(std::string_view text) {
  constexpr std::string_view kHex = "0123456789abcdef";
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f) {
      out += c;
    } else {
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 0xf];
    }
  }
  return out;
}

inline std::string in_quotes(std::string_view text) {
  // built by appending: g++ 12 warns falsely (-Wrestrict) on "'" + std::string&& at -O2
  std::string out = "'";
  out += printable(text);
  out += '\'';
  return out;
}

inline std::string join(std::span<const std::string_view> words) {
  std::string out;
  for (const std::string_view w : words) out += (out.empty() ? "" : ", ") + std::string(w);
  return out;
}

// The shortest text that reads back to `v` ("20", "20.000001", "1e-05", "nan").
inline std::string exact_text(double v) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return std::string(buffer.data(), result.ptr);
}

// The same, always a TOML float ("20.0").
inline std::string float_text(double v) {
  std::string text = exact_text(v);
  if (text.find_first_of(".en") == std::string::npos) text += ".0";
  return text;
}

// Degrees that convert back to exactly `radians` (a neighbour of the rounded quotient), where one
// exists; else the rounded quotient.
inline double degrees_for(double radians) {
  const double guess = rad_to_deg(radians);
  if (!std::isfinite(guess) || deg_to_rad(guess) == radians) return guess;
  double up = guess;
  double down = guess;
  for (int step = 0; step < 2; ++step) {
    up = std::nextafter(up, HUGE_VAL);
    down = std::nextafter(down, -HUGE_VAL);
    if (deg_to_rad(up) == radians) return up;
    if (deg_to_rad(down) == radians) return down;
  }
  return guess;
}

inline bool contains(std::span<const std::string_view> words, std::string_view word) {
  return std::ranges::find(words, word) != words.end();
}

// `text` without leading and trailing blanks and tabs.
inline std::string trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

// Letters, digits, '_' and '-' only: what `--set` and `set` take as a string without quotes
// (operational_space).
inline bool is_bare_word(std::string_view text) {
  return !text.empty() && std::ranges::all_of(text, [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

// ---- suggestions for misspelt names

// Optimal string alignment distance: insertions, deletions, substitutions, adjacent swaps.
inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t w = b.size() + 1;
  std::vector<std::size_t> d((a.size() + 1) * w);
  for (std::size_t i = 0; i <= a.size(); ++i) d[i * w] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      std::size_t best =
          std::min({d[(i - 1) * w + j] + 1, d[i * w + j - 1] + 1, d[(i - 1) * w + j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        best = std::min(best, d[(i - 2) * w + j - 2] + 1);
      }
      d[i * w + j] = best;
    }
  }
  return d.back();
}

// The known word closest to `word`, when it is close enough to be a typo of it.
inline std::optional<std::string_view> nearest(std::string_view word,
                                               std::span<const std::string_view> known) {
  const std::size_t allowed = std::max<std::size_t>(1, word.size() / 3);
  std::optional<std::string_view> best;
  std::size_t best_distance = allowed + 1;
  for (const std::string_view candidate : known) {
    const std::size_t length_gap =
        std::max(word.size(), candidate.size()) - std::min(word.size(), candidate.size());
    if (length_gap > allowed) continue;  // the distance is at least the length gap
    const std::size_t distance = edit_distance(word, candidate);
    if (distance < best_distance && distance < word.size()) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

// ---- where an error points

// "'a', 'b' or 'c'".
inline std::string quoted_alternatives(std::span<const std::string_view> names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += in_quotes(names[i]);
  }
  return out;
}

// " (did you mean 'x'?)" when a known word is near `word`, else `otherwise`.
inline std::string did_you_mean_or(std::string_view word, std::span<const std::string_view> known,
                                   const std::string& otherwise) {
  if (const auto near = nearest(word, known))
    return " (did you mean '" + std::string(*near) + "'?)";
  return otherwise;
}

// Turns the node an error is about into the error's file and line. Nodes parsed from an override
// carry the override's label as their source path; all other nodes belong to the file.
class Locator {
 public:
  explicit Locator(std::string_view file) : file_(file) {}

  std::string_view file() const { return file_; }

  // The node's line, or for a null node (or one the parser did not place) line 1 of the file.
  [[noreturn]] void fail(const toml::node* node, const std::string& message) const {
    if (node != nullptr) {
      const toml::source_region& source = node->source();
      if (source.path && *source.path != file_) throw InputError(*source.path, 0, message);
      if (source.begin.line > 0) {
        throw InputError(std::string(file_), static_cast<int>(source.begin.line), message);
      }
    }
    throw InputError(std::string(file_), 1, message);
  }

 private:
  std::string_view file_;
};

inline std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

// A TOML basic string.
inline std::string toml_string(std::string_view text) {
  constexpr std::string_view kHex = "0123456789abcdef";
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (u < 0x20 || u == 0x7f) {
          out += "\\u00";
          out += kHex[u >> 4];
          out += kHex[u & 0xf];
        } else {
          out += c;
        }
    }
  }
  out += '"';
  return out;
}

// The node's line in its file (1 for a node the parser did not place).
inline int line_of(const toml::node& node) {
  return std::max(1, static_cast<int>(node.source().begin.line));
}

// A finite number (integer or float) from `node`, which is the value of the dotted `key`.
inline double to_number(const toml::node& node, const std::string& key, const Locator& at) {
  std::optional<double> value;
  if (const auto* i = node.as_integer()) value = static_cast<double>(i->get());
  if (const auto* f = node.as_floating_point()) value = f->get();
  if (!value) at.fail(&node, key + ": expected a number, got " + type_name(node));
  if (!std::isfinite(*value)) {
    at.fail(&node, key + ": must be a finite number, got " + number_text(*value));
  }
  return *value;
}

// A finite number within `range` from `node`, the value of `key`.
inline double number_in(const toml::node& node, const std::string& key, const PhysicalRange& range,
                        const Locator& at) {
  const double v = to_number(node, key, at);
  if (const std::string problem = range_problem(v, range); !problem.empty())
    at.fail(&node, key + ": " + problem);
  return v;
}

// `count` finite numbers within `range` from the array `node` (the value of `key`); `what`
// says what they are ("one steer angle per module"). An element's error names key[i].
inline std::vector<double> numbers_of(const toml::node& node, const std::string& key,
                                      std::size_t count, std::string_view what,
                                      const PhysicalRange& range, const Locator& at) {
  const toml::array* list = node.as_array();
  const std::string expected = std::to_string(count) + " numbers (" + std::string(what) + ")";
  if (list == nullptr) {
    at.fail(&node, key + ": expected an array of " + expected + ", got " + type_name(node));
  }
  if (list->size() != count) {
    at.fail(&node, key + ": expected " + expected + ", got " + std::to_string(list->size()));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) {
    const std::string name = key + "[" + std::to_string(i) + "]";
    out.push_back(to_number(*list->get(i), name, at));
    if (const std::string problem = range_problem(out.back(), range); !problem.empty()) {
      at.fail(list->get(i), name + ": " + problem);
    }
  }
  return out;
}

// ---- documents and files

// The string `node`, or an error naming `key`.
inline const std::string& string_of(const toml::node& node, const std::string& key,
                                    const Locator& at) {
  const auto* text = node.as_string();
  if (text == nullptr) at.fail(&node, key + ": expected a string, got " + type_name(node));
  return text->get();
}

// The string `node` as one of `known`; `what` names one ("mode", "camera").
inline std::string_view choice_of(const toml::node& node, const std::string& key,
                                  std::string_view what, std::span<const std::string_view> known,
                                  const Locator& at) {
  const std::string& name = string_of(node, key, at);
  const auto it = std::ranges::find(known, name);
  if (it != known.end()) return *it;
  at.fail(&node,
          key + ": unknown " + std::string(what) + " " + in_quotes(name) +
              did_you_mean_or(name, known, " (expected " + quoted_alternatives(known) + ")"));
}

// The value of an enum that `table` names.
template <typename Enum, std::size_t N>
Enum choice_of(const toml::node& node, const std::string& key, std::string_view what,
               const NameTable<Enum, N>& table, const Locator& at) {
  const std::array<std::string_view, N> names = table.names();
  return *table.find(choice_of(node, key, what, names, at));
}

// The TOML document `text`, its nodes sourced to `source_name`.
// @throws InputError "TOML syntax error: …" at the line of the error.
inline toml::table parse_document(std::string_view text, const std::string& source_name) {
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    const int line = static_cast<int>(e.source().begin.line);
    throw InputError(source_name, std::max(line, 1),
                     "TOML syntax error: " + printable(e.description()));
  }
}

// The whole file at `path`; `name` names it in errors, `what` says what it is ("robot file").
// @throws InputError "cannot read the <what>: …" with line 0.
inline std::string read_text_file(const std::filesystem::path& path, const std::string& name,
                                  std::string_view what) {
  const std::string prefix = "cannot read the " + std::string(what) + ": ";
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(name, 0, prefix + "it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(name, 0, prefix + std::generic_category().message(errno));
  // read in blocks up to a bound: a device such as /dev/zero never ends
  constexpr std::size_t kMaxInputFile = std::size_t{16} << 20;
  std::string text;
  std::array<char, 1 << 16> block{};
  while (in.read(block.data(), block.size()) || in.gcount() > 0) {
    text.append(block.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxInputFile) {
      throw InputError(name, 0, prefix + "larger than 16 MiB (not a " + std::string(what) + "?)");
    }
  }
  if (in.bad()) throw InputError(name, 0, prefix + "read error");
  return text;
}

// The file's required top-level `name`, a string (robot and world files).
inline std::string read_name(const toml::table& root, const Locator& at) {
  const toml::node* node = root.get("name");
  if (node == nullptr) at.fail(nullptr, "missing required key 'name'");
  const auto* name = node->as_string();
  if (name == nullptr) at.fail(node, "name: expected a string, got " + type_name(*node));
  return name->get();
}

}  // namespace omnicaster::toml_helpers
