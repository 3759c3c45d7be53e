// One line of progress for long work on a terminal: done/total, the rate and the time left,
// redrawn in place on standard error a few times a second and cleared at the end. Nothing at all
// when standard error is not a terminal or the command prints JSON, so pipes and tests see no
// change.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>

namespace omnicaster {

class ProgressLine {
 public:
  // `what` names the work ("render tour.toml"), `unit` what is counted ("frames"); `seconds` is
  // the clock (the steady clock by default; tests give their own).
  ProgressLine(std::string what, long total, std::string unit, bool enabled, std::ostream& err,
               std::function<double()> seconds = {});
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // `done` of the total so far; redraws when a quarter of a second has passed since the last.
  void update(long done);
  // Clears the line (also on destruction, so an error message starts on a clean line).
  void finish();

  // The line for `done` of `total` after `elapsed` seconds, e.g.
  // "render tour.toml: 120/901 frames, 36.2 frames/s, 22 s left".
  static std::string text(const std::string& what, long done, long total, const std::string& unit,
                          double elapsed);
  // Whether standard error is a terminal.
  static bool stderr_is_terminal();

 private:
  std::string what_, unit_;
  long total_;
  bool enabled_;
  std::ostream& err_;
  std::function<double()> seconds_;
  double start_ = 0.0, last_draw_ = 0.0;
  bool drawn_ = false;
};

}  // namespace omnicaster
