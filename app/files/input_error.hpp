// Bad user input (a robot file, a demo script, a --set override): where it is and what is wrong.
// The CLI prints "omnicaster: " + what() and exits with code 2 (app/README.md, Errors and outputs).
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace omnicaster {

class InputError : public std::runtime_error {
 public:
  // `file` names the input ("robots/x.toml", "--set geometry.count=3"); `line` is 1-based, or 0
  // when the input has no lines or the line is unknown. what() is "<file>:<line>: <message>", or
  // "<file>: <message>" when line is 0.
  InputError(std::string file, int line, std::string message)
      : std::runtime_error(format(file, line, message)),
        file_(std::move(file)),
        line_(line),
        message_(std::move(message)) {}

  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }
  // The message alone, without the location.
  const std::string& message() const noexcept { return message_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& message) {
    if (line > 0) return file + ":" + std::to_string(line) + ": " + message;
    return file + ": " + message;
  }

  std::string file_;
  int line_;
  std::string message_;
};

}  // namespace omnicaster
