#pragma once
// Statistical steadiness of a scalar time series (e.g. the cross-sectional mean grain velocity of the
// paper's Fig. 2, which "approximately converges to the equilibrium" after 7 s while fluctuating).
//
// Criterion, with W = window samples and the series x_1 .. x_n (n >= 2W), sampled at a fixed interval:
//   m_last = mean of x_{n-W+1} .. x_n,   m_prev = mean of x_{n-2W+1} .. x_{n-W},
//   scale  = max(|m_last + m_prev| / 2, scale_floor)   (the long-time level of the series),
//   steady when |m_last - m_prev| <= tolerance * scale.
// The windows must be long against the fluctuation's correlation time: for white noise of standard
// deviation sigma the difference of the two means has standard deviation sigma sqrt(2 / W), which must be
// well below tolerance * scale or the verdict flickers. scale_floor keeps a series that relaxes to 0 from
// being judged against a vanishing level. docs/theory/diagnostics.md.
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"
#include "demps/diagnostics/detail/inputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <fmt/format.h>
#include <limits>
#include <vector>

namespace demps::diagnostics {

template <Scalar T>
struct SteadyStateParameters {
  std::size_t window = 0;  ///< W, samples per window, >= 1
  T tolerance = T(0.05);   ///< allowed |m_last - m_prev| relative to the level, > 0
  T scale_floor = T(0);    ///< smallest level the change is measured against, >= 0

  void validate() const {
    if (window < 1) throw InvalidParameter("steady.window", fmt::format("{}", window), "an integer >= 1 (samples)");
    check::positive("steady.tolerance", tolerance);
    check::non_negative("steady.scale_floor", scale_floor);
  }
};

/// What the detector concluded from the last 2W samples.
template <Scalar T>
struct SteadyStateVerdict {
  bool ready = false;   ///< at least 2W samples seen (otherwise steady is false and the means are NaN)
  bool steady = false;  ///< ready and relative_change <= tolerance
  T mean_previous = std::numeric_limits<T>::quiet_NaN();  ///< m_prev
  T mean_last = std::numeric_limits<T>::quiet_NaN();      ///< m_last
  T scale = std::numeric_limits<T>::quiet_NaN();          ///< max(|m_last + m_prev| / 2, scale_floor)
  T relative_change = std::numeric_limits<T>::quiet_NaN();  ///< |m_last - m_prev| / scale (0 if both are 0)
  std::size_t samples = 0;  ///< samples seen in total
};

/// Keeps the last 2W values (ring buffer, O(W) memory) and judges them on request.
template <Scalar T>
class SteadyStateDetector {
public:
  explicit SteadyStateDetector(SteadyStateParameters<T> p) : p_(p) {
    p_.validate();
    ring_.assign(2 * p_.window, T(0));
  }

  /// Appends one value of the series. A non-finite value is refused (it would poison both means).
  void add(T value) {
    if (!std::isfinite(static_cast<double>(value)))
      throw InvalidParameter("steady-state sample", fmt::format("{} (sample {})", value, seen_), "a finite value");
    ring_[seen_ % ring_.size()] = value;
    ++seen_;
  }

  std::size_t samples() const noexcept { return seen_; }
  const SteadyStateParameters<T>& parameters() const noexcept { return p_; }
  bool steady() const { return verdict().steady; }

  SteadyStateVerdict<T> verdict() const {
    SteadyStateVerdict<T> v;
    v.samples = seen_;
    const std::size_t W = p_.window;
    if (seen_ < 2 * W) return v;
    using Acc = detail::accumulator_t<T>;
    Acc prev = 0, last = 0;
    // The oldest of the kept 2W values sits at seen_ % 2W.
    for (std::size_t j = 0; j < 2 * W; ++j) {
      const Acc x = ring_[(seen_ + j) % ring_.size()];
      (j < W ? prev : last) += x;
    }
    prev /= Acc(W);
    last /= Acc(W);
    const Acc scale = std::max(std::abs(prev + last) / Acc(2), Acc(p_.scale_floor));
    const Acc change = std::abs(last - prev);
    v.ready = true;
    v.mean_previous = T(prev);
    v.mean_last = T(last);
    v.scale = T(scale);
    v.relative_change = change == Acc(0) ? T(0) : T(change / scale);  // scale 0 with a change: +inf
    v.steady = change <= Acc(p_.tolerance) * scale;
    return v;
  }

private:
  SteadyStateParameters<T> p_;
  std::vector<T> ring_;
  std::size_t seen_ = 0;
};

}  // namespace demps::diagnostics
