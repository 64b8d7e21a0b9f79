#include "fracsim/io/progress.hpp"

#include <cstdio>
#include <ostream>

namespace fracsim {

Progress::Progress(std::ostream* stream, bool inPlace, double interval)
    : stream_(stream), inPlace_(inPlace), interval_(interval > 0.0 ? interval
                                                    : inPlace      ? 0.5
                                                                   : 10.0) {}

void Progress::start(long steps, double finalTime) {
  steps_ = steps;
  finalTime_ = finalTime;
  done_ = 0;
  first_ = -1;
  time_ = 0.0;
  started_ = reported_ = std::chrono::steady_clock::now();
  active_ = stream_ != nullptr;
}

void Progress::step(long step, double t) {
  // Counted also when quiet: the run-time report divides by it. A restarted run's first step
  // is not step 1.
  if (first_ < 0)
    first_ = step - 1;
  done_ = step;
  time_ = t;
  if (!active_)
    return;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - reported_).count() >= interval_) {
    reported_ = now;
    report(false);
  }
}

void Progress::finish() {
  if (!active_)
    return;
  report(true);
  active_ = false;
}

void Progress::report(bool last) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  const double rate = elapsed > 0.0 ? stepsTaken() / elapsed : 0.0;
  const double left = rate > 0.0 ? (steps_ - done_) / rate : 0.0;
  char line[160];
  std::snprintf(line, sizeof line,
                "fracsim: step %ld/%ld (%3.0f %%), t = %.4g of %.4g s, %.4g steps/s, %s %.0f s",
                done_, steps_, steps_ > 0 ? 100.0 * done_ / steps_ : 100.0, time_, finalTime_, rate,
                last ? "took" : "about", last ? elapsed : left);
  if (inPlace_)
    *stream_ << '\r' << line << "\033[K" << (last ? "\n" : "") << std::flush;
  else
    *stream_ << line << '\n' << std::flush;
}

} // namespace fracsim
