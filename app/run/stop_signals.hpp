// SIGINT and SIGTERM turned into a request to stop that long runs poll (simulate, render, the
// window), so that they end cleanly: outputs finished or removed, never half-written.
#pragma once

#include <signal.h>

#include <stdexcept>
#include <string>

namespace omnicaster {

// While alive, SIGINT and SIGTERM only record that they arrived (the previous handlers come back
// when it is destroyed). One at a time per process.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // The first signal received since construction: SIGINT, SIGTERM, or 0 for none.
  int received() const;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

// A run stopped by a signal. what() says where it stopped and what was kept; the program exits
// with 128 + signal (130 for SIGINT, 143 for SIGTERM), as a shell reports a signalled process.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& where);
  int signal() const { return signal_; }
  int exit_code() const { return 128 + signal_; }

 private:
  int signal_;
};

// "SIGINT", "SIGTERM" or "signal N".
std::string signal_name(int signal);

}  // namespace omnicaster
