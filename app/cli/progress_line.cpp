#include "app/cli/progress_line.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>

namespace omnicaster {

namespace {

constexpr double kRedrawInterval = 0.25;  // [s]
constexpr const char* kClearToEnd = "\033[K";

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

ProgressLine::ProgressLine(std::string what, long total, std::string unit, bool enabled,
                           std::ostream& err, std::function<double()> seconds)
    : what_(std::move(what)),
      unit_(std::move(unit)),
      total_(total),
      enabled_(enabled),
      err_(err),
      seconds_(seconds ? std::move(seconds) : steady_seconds) {
  start_ = last_draw_ = seconds_();
}

ProgressLine::~ProgressLine() {
  finish();
}

void ProgressLine::update(long done) {
  if (!enabled_) return;
  const double now = seconds_();
  if (now - last_draw_ < kRedrawInterval) return;
  last_draw_ = now;
  err_ << '\r' << text(what_, done, total_, unit_, now - start_) << kClearToEnd << std::flush;
  drawn_ = true;
}

void ProgressLine::finish() {
  if (!drawn_) return;
  err_ << '\r' << kClearToEnd << std::flush;
  drawn_ = false;
}

std::string ProgressLine::text(const std::string& what, long done, long total,
                               const std::string& unit, double elapsed) {
  char line[160];
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
  // three significant digits, but no exponent for fast work
  const int n = std::snprintf(
      line, sizeof line, rate >= 100 ? "%s: %ld/%ld %s, %.0f %s/s" : "%s: %ld/%ld %s, %.3g %s/s",
      what.c_str(), done, total, unit.c_str(), rate, unit.c_str());
  std::string out(line, static_cast<std::size_t>(std::max(n, 0)) < sizeof line
                            ? static_cast<std::size_t>(std::max(n, 0))
                            : sizeof line - 1);
  if (rate > 0 && total > done) {
    out += ", " + std::to_string(std::lround(static_cast<double>(total - done) / rate)) + " s left";
  }
  return out;
}

bool ProgressLine::stderr_is_terminal() {
  return isatty(STDERR_FILENO) == 1;
}

}  // namespace omnicaster
