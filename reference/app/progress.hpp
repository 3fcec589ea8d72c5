#pragma once
// Progress on stderr. On a terminal one line, rewritten in place; otherwise
// (stderr to a file or a pipe) a whole line every 10% of the run or every
// 30 s, whichever comes first, so that a log shows the run moving.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <string>

#include <fmt/format.h>

namespace granref::app {

class ProgressPrinter {
 public:
  ProgressPrinter() : tty_(::isatty(STDERR_FILENO)), last_(std::chrono::steady_clock::now()) {}
  bool tty() const { return tty_; }
  void operator()(const char* phase, double t, double t_max) {
    const std::string line = fmt::format("[{}] {} = {:.0f} / {:.0f}", phase, what_, t, t_max);
    if (tty_) {
      std::cerr << "\r" << line << "   " << std::flush;
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    const int tenth = t_max > 0 ? int(std::floor(10.0 * t / t_max)) : 0;
    if (phase != phase_ || tenth > tenth_ || now - last_ >= std::chrono::seconds(30)) {
      std::cerr << line << fmt::format(" ({:.0f}%)\n", t_max > 0 ? 100.0 * t / t_max : 0.0) << std::flush;
      phase_ = phase;
      tenth_ = tenth;
      last_ = now;
    }
  }
  // The name of the clock the lines count (t for a driven run, tau for a replica).
  ProgressPrinter& counting(const char* what) {
    what_ = what;
    return *this;
  }
  void end_line() const {
    if (tty_) std::cerr << "\n";
  }

 private:
  bool tty_;
  std::string phase_, what_ = "t";
  int tenth_ = -1;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace granref::app
