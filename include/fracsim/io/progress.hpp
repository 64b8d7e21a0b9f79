#pragma once
// Progress of a long run on standard error: steps, simulated time, steps per second and the time
// left. On a terminal one line is rewritten in place; otherwise (a log file, a batch job) a
// plain line is written every so often. `fracsim --quiet` turns it off; tests and benchmarks
// run without it.

#include <chrono>
#include <iosfwd>

namespace fracsim {

/// Reports the steps of a run as they are taken (rank 0 only; the others pass no stream).
class Progress {
public:
  /// `stream` null: quiet. `inPlace`: rewrite one line (a terminal). `interval`: seconds of wall
  /// time between two reports.
  explicit Progress(std::ostream* stream = nullptr, bool inPlace = false, double interval = 0.0);

  /// Starts a phase of `steps` steps up to `finalTime` [s] (a scheme's whole run).
  void start(long steps, double finalTime);
  /// Step `step` (1-based) reached time t [s]; reports when the interval has passed.
  void step(long step, double t);
  /// Ends the phase: a last report, and the line ends.
  void finish();
  /// The steps taken since start() (after a restart, not those before it).
  long stepsTaken() const { return first_ < 0 ? 0 : done_ - first_; }

private:
  /// Writes the current state.
  void report(bool last);

  std::ostream* stream_;
  bool inPlace_;
  double interval_;
  long steps_ = 0, done_ = 0, first_ = -1; ///< first_: the step before the first reported
  double finalTime_ = 0.0, time_ = 0.0;
  std::chrono::steady_clock::time_point started_, reported_;
  bool active_ = false;
};

} // namespace fracsim
