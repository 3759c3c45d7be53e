// Shared by the parser tests: edit a valid text in one place, and check that parsing it is
// refused with one InputError at an exact place and message.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "app/files/input_error.hpp"
#include "core/model/robot_ranges.hpp"
#include "core/model/world.hpp"

namespace omnicaster::testing_input {

// The message for robot-file or world-file key `key` ("motors.drive.gear_ratio",
// "module[0].radius", "obstacle[1].size") out of its physical range, as the text `got`.
inline std::string out_of_range(const std::string& key, const std::string& got) {
  std::string range_key = key;
  for (const std::string_view table : {"motors.drive.", "motors.steer."}) {
    if (key.starts_with(table)) range_key = "motors." + key.substr(table.size());
  }
  for (const std::string_view list : {"module[", "obstacle["}) {
    if (key.starts_with(list)) {
      range_key = std::string(list.substr(0, list.size() - 1)) + key.substr(key.find(']') + 1);
    }
  }
  std::string range;
  for (const auto ranges : {robot_key_ranges(), world_key_ranges()}) {
    for (const KeyRange& r : ranges) {
      if (r.key == range_key) range = r.range.text();
    }
  }
  EXPECT_FALSE(range.empty()) << "no physical range for " << key;
  return key + ": must be within " + range + " (a physical range), got " + got;
}

// `text` with the one occurrence of `from` replaced by `to`.
inline std::string replaced(std::string text, std::string_view from, std::string_view to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in the text";
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' is ambiguous";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

enum class Match { exact, prefix };

// `parse()` throws one InputError at `file`:`line` whose message is `message` (or starts with it);
// what() is one line.
template <typename Parse>
::testing::AssertionResult refuses(Parse&& parse, const std::string& file, int line,
                                   std::string_view message, Match match) {
  try {
    (void)parse();
  } catch (const InputError& e) {
    const bool message_ok =
        match == Match::exact ? e.message() == message : e.message().starts_with(message);
    if (e.file() == file && e.line() == line && message_ok &&
        std::string_view(e.what()).find('\n') == std::string_view::npos) {
      return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure()
           << "got:    " << e.what()
           << "\nwanted: " << InputError(file, line, std::string(message)).what()
           << (match == Match::prefix ? "..." : "");
  }
  return ::testing::AssertionFailure() << "accepted, wanted an InputError: " << message;
}

}  // namespace omnicaster::testing_input
