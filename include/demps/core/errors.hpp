#pragma once
// The two ways a demps run refuses to go on: bad input (before the first step) and a numerical failure
// (during the run). Messages always name the parameter or quantity, its value and what was allowed.
#include <cmath>
#include <cstddef>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>
#include <string>

namespace demps {

/// A runtime parameter outside its allowed range. Thrown by validation, before the first step.
class InvalidParameter : public std::invalid_argument {
public:
  InvalidParameter(std::string name, std::string value, std::string allowed)
      : std::invalid_argument(fmt::format("invalid parameter '{}' = {}: allowed {}", name, value, allowed)),
        name_(std::move(name)), value_(std::move(value)), allowed_(std::move(allowed)) {}
  const std::string& name() const noexcept { return name_; }
  const std::string& value() const noexcept { return value_; }
  const std::string& allowed() const noexcept { return allowed_; }

private:
  std::string name_, value_, allowed_;
};

/// A run that went unstable: names what diverged, the step, the simulated time and the particle.
class NumericalFailure : public std::runtime_error {
public:
  static constexpr long no_particle = -1;
  NumericalFailure(std::string what, long step, double time, long particle = no_particle)
      : std::runtime_error(particle == no_particle
                               ? fmt::format("numerical failure: {} at step {} (t = {:.6g} s)", what, step, time)
                               : fmt::format("numerical failure: {} at step {} (t = {:.6g} s), particle {}", what,
                                             step, time, particle)),
        quantity_(std::move(what)), step_(step), time_(time), particle_(particle) {}
  const std::string& quantity() const noexcept { return quantity_; }
  long step() const noexcept { return step_; }
  double time() const noexcept { return time_; }
  long particle() const noexcept { return particle_; }

private:
  std::string quantity_;
  long step_;
  double time_;
  long particle_;
};

/// Runs f; a NumericalFailure thrown without a step (by a part that does not know it, e.g. the neighbour
/// search, which reports a particle by its index) is rethrown with the step, the simulated time and the
/// particle's id (ids[index]).
template <class F, class Ids>
void with_step_context(F&& f, long step, double time, const Ids& ids) {
  try {
    f();
  } catch (const NumericalFailure& e) {
    if (e.step() >= 0) throw;
    const long i = e.particle();
    const long pid = (i >= 0 && std::size_t(i) < ids.size()) ? long(ids[std::size_t(i)]) : i;
    throw NumericalFailure(e.quantity(), step, time, pid);
  }
}

namespace check {

/// value must be finite and > 0.
template <class T>
void positive(const char* name, T value) {
  if (!(std::isfinite(static_cast<double>(value)) && value > T(0)))
    throw InvalidParameter(name, fmt::format("{}", value), "a finite value > 0");
}

/// value must be finite and >= 0.
template <class T>
void non_negative(const char* name, T value) {
  if (!(std::isfinite(static_cast<double>(value)) && value >= T(0)))
    throw InvalidParameter(name, fmt::format("{}", value), "a finite value >= 0");
}

/// value must be finite and lie in the closed range [lo, hi].
template <class T>
void in_closed(const char* name, T value, T lo, T hi) {
  if (!(std::isfinite(static_cast<double>(value)) && value >= lo && value <= hi))
    throw InvalidParameter(name, fmt::format("{}", value), fmt::format("[{}, {}]", lo, hi));
}

/// value must be finite and lie in the half-open range (lo, hi].
template <class T>
void in_left_open(const char* name, T value, T lo, T hi) {
  if (!(std::isfinite(static_cast<double>(value)) && value > lo && value <= hi))
    throw InvalidParameter(name, fmt::format("{}", value), fmt::format("({}, {}]", lo, hi));
}

/// value must be finite and lie in the half-open range [lo, hi).
template <class T>
void in_right_open(const char* name, T value, T lo, T hi) {
  if (!(std::isfinite(static_cast<double>(value)) && value >= lo && value < hi))
    throw InvalidParameter(name, fmt::format("{}", value), fmt::format("[{}, {})", lo, hi));
}

/// value must be finite.
template <class T>
void finite(const char* name, T value) {
  if (!std::isfinite(static_cast<double>(value)))
    throw InvalidParameter(name, fmt::format("{}", value), "a finite value");
}

}  // namespace check
}  // namespace demps
