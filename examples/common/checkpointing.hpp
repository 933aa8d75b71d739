#pragma once
// The examples' checkpoint flags and their use in a run loop:
//   --checkpoint FILE      the complete state at the end time (and at every --checkpoint-every);
//                          a '*' in FILE becomes the step number (a series), otherwise FILE is replaced
//   --checkpoint-every S   also write one at the first step end at or after each multiple of S
//   --restart FILE         continue from a checkpoint (same example, variant, dimension and spacing)
// A run restarted from a periodic checkpoint and run to the same end time writes a final checkpoint
// byte-identical to the uninterrupted run's for the same thread count (tests/examples/restart.test.cpp).
#include <demps/core/errors.hpp>
#include <demps/core/timer.hpp>
#include <demps/io/checkpoint.hpp>
#include <demps/io/cli.hpp>

#include <cmath>
#include <cstdio>
#include <string>

namespace demps::examples {

struct CheckpointFlags {
  std::string checkpoint, restart;
  double every = 0;
};

inline void add_checkpoint_flags(io::CommandLine& cli, CheckpointFlags& f) {
  cli.add("--checkpoint", f.checkpoint, "write the complete state to FILE at the end ('*' in FILE: the step number)");
  cli.add("--checkpoint-every", f.every, "also write a checkpoint every S simulated seconds (needs --checkpoint)")
      .at_least(0.0)
      .at_most(1e6);
  cli.add("--restart", f.restart, "continue from the checkpoint FILE");
}

/// Cross-flag checks, once, before anything runs.
inline void validate(const CheckpointFlags& f) {
  if (f.every > 0 && f.checkpoint.empty())
    throw InvalidParameter("--checkpoint-every", fmt::format("{}", f.every), "only together with --checkpoint FILE");
}

/// Writes the periodic and the final checkpoints of one run.
class Checkpointer {
public:
  explicit Checkpointer(const CheckpointFlags& f) : f_(f) { validate(f); }

  /// After each step: a checkpoint at the first step end at or after each multiple of every (the
  /// multiples are counted from t = 0, so a restarted run writes at the same steps as the original).
  template <class Solver>
  void after_step(const Solver& s, double& output_seconds) {
    if (!(f_.every > 0)) return;
    const double t = double(s.time());
    if (next_ < 0) next_ = first_multiple_after(t);
    if (t < next_ - 1e-12 * f_.every) return;
    write(s, output_seconds);
    next_ = first_multiple_after(t);
  }
  /// At the end of the run (after the last step).
  template <class Solver>
  void finish(const Solver& s, double& output_seconds) {
    if (!f_.checkpoint.empty()) write(s, output_seconds);
  }
  int written() const noexcept { return written_; }
  const std::string& last_path() const noexcept { return last_; }

  /// Writes s to the checkpoint path of its step, atomically; a checkpoint of the same step twice (the
  /// periodic one falling on the last step) is written once.
  template <class Solver>
  void write(const Solver& s, double& output_seconds) {
    if (s.steps() == last_step_) return;
    ScopedTimer t(output_seconds);
    const auto path = io::checkpoint_path(f_.checkpoint, long(s.steps()));
    io::write_checkpoint(path, s);
    last_ = path.string();
    last_step_ = long(s.steps());
    ++written_;
  }

private:
  double first_multiple_after(double t) const { return (std::floor(t / f_.every + 1e-9) + 1) * f_.every; }

  CheckpointFlags f_;
  double next_ = -1;
  long last_step_ = -1;
  int written_ = 0;
  std::string last_;
};

/// The line a restarted run prints.
template <class Solver>
void report_restart(const std::string& path, const Solver& solver) {
  std::printf("restarted from %s at t = %.6g s, step %ld\n", path.c_str(), double(solver.time()), long(solver.steps()));
}

/// Loads --restart into solver when given (returns whether it did) and says so.
template <class Solver>
bool restart_if_asked(const CheckpointFlags& f, Solver& solver) {
  if (f.restart.empty()) return false;
  io::read_checkpoint(f.restart, solver);
  report_restart(f.restart, solver);
  return true;
}

/// The first multiple of every at or after t: where a periodic output (VTK frame, sample) resumes after a
/// restart at t, so that it falls on the same times as in the run that was never stopped.
inline double first_multiple_from(double t, double every) { return std::ceil(t / every - 1e-9) * every; }

}  // namespace demps::examples
