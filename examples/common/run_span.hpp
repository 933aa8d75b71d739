#pragma once
// The wall time of one invocation of an example and the steps it made, for its summary.
#include <demps/core/timer.hpp>

namespace demps::examples {

/// What one invocation did, from its start (t = 0, or the checkpoint it restarted from) to its end. A
/// restored solver's timings start at zero while its step counters resume from the checkpoint, so the
/// summary's steps and throughput must come from here to match the timings and the wall time.
struct RunSpan {
  double wall_seconds = 0;
  long steps = 0;      ///< fluid (outer) steps
  long dem_steps = 0;  ///< DEM sub-steps; 0 without grains
};

/// Started once the solver is set up (after a restart): records its step counters and starts the wall
/// clock; span(solver) reads both off at the end.
class RunClock {
public:
  template <class Solver>
  explicit RunClock(const Solver& s) : steps0_(long(s.steps())), dem_steps0_(dem_steps(s)) {}

  template <class Solver>
  RunSpan span(const Solver& s) const {
    return {wall_.seconds(), long(s.steps()) - steps0_, dem_steps(s) - dem_steps0_};
  }
  long steps_at_start() const noexcept { return steps0_; }
  long dem_steps_at_start() const noexcept { return dem_steps0_; }

private:
  template <class Solver>
  static long dem_steps(const Solver& s) {
    if constexpr (requires { s.grains().steps(); }) return long(s.grains().steps());
    else return 0;
  }
  Stopwatch wall_;
  long steps0_, dem_steps0_;
};

}  // namespace demps::examples
