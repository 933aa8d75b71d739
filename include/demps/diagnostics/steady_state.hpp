#pragma once
// Statistical steadiness of a scalar time series over a window, e.g. the cross-sectional mean grain velocity
// of the paper's Fig. 2 over the interval the profiles are averaged over. The question asked is whether the
// series drifts within the window by more than a tolerance, and the answer states how well the run's own
// fluctuation lets that be resolved.
//
// The samples (t_k, x_k), k = 1..n, are cut into B batches of consecutive samples (sizes differing by at
// most one). Batch means (tb_j, xb_j) of a batch much longer than the fluctuation's correlation time are
// nearly independent (the blocking method), so an ordinary least-squares line through them,
//   xb = a + b (t - tb_mean),   s^2 = sum_j r_j^2 / (B - 2),   se(b) = s / sqrt(sum_j (tb_j - tb_mean)^2),
// gives the trend b with a standard error that accounts for the correlation. The relative drift over the
// window and its confidence interval are
//   drift = b (t_n - t_1) / scale,   h = t_q(B - 2) se(b) (t_n - t_1) / scale,
//   scale = max(|mean of x|, scale_floor),  t_q = Student's t quantile at (1 + confidence) / 2,
// and the verdict an equivalence test (two one-sided tests, level (1 - confidence) / 2 each):
//   steady       when [drift - h, drift + h] lies inside [-tolerance, tolerance],
//   drifting     when it lies entirely outside (|drift| - h > tolerance),
//   undetermined otherwise: the fluctuation is too large to tell a drift of `tolerance` from none.
// The lag-1 correlation of the batch residuals is returned so that a caller can see when the batches are
// too short: independent batch means give about -2/B on average, and values well above that mean se(b) is
// underestimated. docs/theory/diagnostics.md.
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"
#include "demps/diagnostics/detail/inputs.hpp"
#include "demps/diagnostics/detail/student_t.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <fmt/format.h>
#include <limits>
#include <vector>

namespace demps::diagnostics {

template <Scalar T>
struct SteadyStateParameters {
  std::size_t batches = 8;  ///< B, >= 3 (a line through B points has B - 2 degrees of freedom)
  T tolerance = T(0.1);     ///< largest |relative drift| over the window still called steady, > 0
  T confidence = T(0.9);    ///< of the drift's interval, in (0, 1): 0.9 = two one-sided 5 % tests
  T scale_floor = T(0);     ///< smallest level the drift is measured against, >= 0

  void validate() const {
    if (batches < 3) throw InvalidParameter("steady.batches", fmt::format("{}", batches), "an integer >= 3");
    check::positive("steady.tolerance", tolerance);
    if (!(confidence > T(0) && confidence < T(1)))
      throw InvalidParameter("steady.confidence", fmt::format("{}", confidence), "a value in (0, 1)");
    check::non_negative("steady.scale_floor", scale_floor);
  }
};

enum class Steadiness {
  too_few_samples,  ///< fewer samples than batches, or a window of zero length
  undetermined,     ///< the interval straddles the tolerance
  steady,           ///< the interval lies within +-tolerance
  drifting,         ///< the interval lies beyond +-tolerance
};

inline const char* to_string(Steadiness s) {
  switch (s) {
    case Steadiness::too_few_samples: return "too few samples";
    case Steadiness::undetermined: return "undetermined";
    case Steadiness::steady: return "steady";
    case Steadiness::drifting: return "drifting";
  }
  return "?";
}

/// What the test concluded from the samples seen so far.
template <Scalar T>
struct SteadyStateVerdict {
  Steadiness steadiness = Steadiness::too_few_samples;
  T mean = std::numeric_limits<T>::quiet_NaN();         ///< of all samples in the window
  T scale = std::numeric_limits<T>::quiet_NaN();        ///< max(|mean|, scale_floor)
  T drift = std::numeric_limits<T>::quiet_NaN();        ///< b (t_n - t_1) / scale
  T drift_error = std::numeric_limits<T>::quiet_NaN();  ///< se(b) (t_n - t_1) / scale
  T half_width = std::numeric_limits<T>::quiet_NaN();   ///< h, of the interval drift +- h
  T batch_lag1 = std::numeric_limits<T>::quiet_NaN();   ///< lag-1 correlation of the batch residuals
  T window = T(0);                                      ///< t_n - t_1
  std::size_t samples = 0;
  bool steady() const noexcept { return steadiness == Steadiness::steady; }
};

/// Keeps every sample of the window (a few thousand at most for a run; O(n) memory) and judges on request.
template <Scalar T>
class SteadyStateTest {
public:
  explicit SteadyStateTest(SteadyStateParameters<T> p) : p_(p) { p_.validate(); }

  /// Appends one sample; times must increase. Non-finite values are refused (they would poison the fit).
  void add(T t, T x) {
    if (!std::isfinite(static_cast<double>(t)) || !std::isfinite(static_cast<double>(x)))
      throw InvalidParameter("steady-state sample", fmt::format("({}, {}) (sample {})", t, x, t_.size()),
                             "finite time and value");
    if (!t_.empty() && !(t > t_.back()))
      throw InvalidParameter("steady-state sample time", fmt::format("{} after {}", t, t_.back()),
                             "a time later than the previous sample's");
    t_.push_back(t);
    x_.push_back(x);
  }

  std::size_t samples() const noexcept { return t_.size(); }
  const SteadyStateParameters<T>& parameters() const noexcept { return p_; }
  void reset() noexcept {
    t_.clear();
    x_.clear();
  }

  SteadyStateVerdict<T> verdict() const {
    using Acc = detail::accumulator_t<T>;
    SteadyStateVerdict<T> v;
    const std::size_t n = t_.size(), B = p_.batches;
    v.samples = n;
    if (n == 0) return v;
    Acc sum = 0;
    for (auto x : x_) sum += Acc(x);
    const Acc mean = sum / Acc(n), scale = std::max(std::abs(mean), Acc(p_.scale_floor));
    v.mean = T(mean);
    v.scale = T(scale);
    v.window = t_.back() - t_.front();
    if (n < B || !(v.window > T(0)) || !(scale > Acc(0))) return v;
    std::vector<Acc> tb(B, 0), xb(B, 0);
    for (std::size_t j = 0; j < B; ++j) {  // batch j: samples [j n / B, (j + 1) n / B)
      const std::size_t lo = j * n / B, hi = (j + 1) * n / B;
      for (std::size_t k = lo; k < hi; ++k) {
        tb[j] += Acc(t_[k]);
        xb[j] += Acc(x_[k]);
      }
      tb[j] /= Acc(hi - lo);
      xb[j] /= Acc(hi - lo);
    }
    Acc tm = 0, xm = 0;
    for (std::size_t j = 0; j < B; ++j) {
      tm += tb[j];
      xm += xb[j];
    }
    tm /= Acc(B);
    xm /= Acc(B);
    Acc stt = 0, stx = 0;
    for (std::size_t j = 0; j < B; ++j) {
      stt += (tb[j] - tm) * (tb[j] - tm);
      stx += (tb[j] - tm) * (xb[j] - xm);
    }
    // Two passes about the means, not LineFit's running sums: a noiseless line must give se(b) = 0 to
    // round-off, which a difference of sums (accurate to sqrt(epsilon) of the spread) does not.
    const Acc b = stx / stt;
    Acc srr = 0, s01 = 0, r_prev = 0;
    for (std::size_t j = 0; j < B; ++j) {
      const Acc r = xb[j] - xm - b * (tb[j] - tm);
      srr += r * r;
      if (j > 0) s01 += r * r_prev;
      r_prev = r;
    }
    const Acc se = std::sqrt(srr / Acc(B - 2) / stt), W = Acc(v.window);
    const Acc tq = Acc(detail::student_t_quantile(0.5 * (1 + double(p_.confidence)), double(B - 2)));
    const Acc drift = b * W / scale, h = tq * se * W / scale;
    v.drift = T(drift);
    v.drift_error = T(se * W / scale);
    v.half_width = T(h);
    v.batch_lag1 = srr > Acc(0) ? T(s01 / srr) : T(0);
    const Acc tol = Acc(p_.tolerance);
    v.steadiness = std::abs(drift) + h <= tol  ? Steadiness::steady
                   : std::abs(drift) - h > tol ? Steadiness::drifting
                                               : Steadiness::undetermined;
    return v;
  }

private:
  SteadyStateParameters<T> p_;
  std::vector<T> t_, x_;
};

}  // namespace demps::diagnostics
