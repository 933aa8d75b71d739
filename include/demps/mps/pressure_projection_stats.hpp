#pragma once
// What the pressure projection did to the liquid, step by step, summed over a run (Fluid::pressure_projection_stats):
//   source_rms  the rms over fluid particles off the free surface of the PPE's source s_i (source.hpp; with HS
//               the velocity divergence the PPE is asked to remove) [1/s],
//   kick_rms    the rms over fluid particles of the pressure correction -dt/rho grad p minus its mean over the
//               fluid (the mean is the hydrostatic support, g dt at rest) [m/s],
//   ds_rms      the rms of the stabilisation's velocity correction (zero without one) [m/s].
// kick_power() = sum over steps of kick_rms^2 / simulated time [m^2/s^3]: the velocity variance the
// corrections would inject per second if the kicks of successive steps were uncorrelated. A consistent
// projection has kick_rms = O(dt), so the power goes to zero with dt; a kick that stays O(1) as dt shrinks
// makes it grow like 1/dt (docs/theory/mps.md, "The HS projection is not idempotent").
// Not saved in checkpoints: the sums cover the steps since construction or the last load_state.
#include <algorithm>
#include <cmath>

namespace demps::mps {

struct PressureProjectionStats {
  long steps = 0;
  double time = 0;  ///< simulated time covered [s]
  double source_rms_sum = 0, kick_rms_sum = 0, kick_square_sum = 0, ds_rms_sum = 0, ds_square_sum = 0;

  void add(double dt, double source_rms, double kick_rms, double ds_rms) noexcept {
    ++steps;
    time += dt;
    source_rms_sum += source_rms;
    kick_rms_sum += kick_rms;
    kick_square_sum += kick_rms * kick_rms;
    ds_rms_sum += ds_rms;
    ds_square_sum += ds_rms * ds_rms;
  }
  double source_rms_mean() const noexcept { return steps ? source_rms_sum / double(steps) : 0.0; }
  double kick_rms_mean() const noexcept { return steps ? kick_rms_sum / double(steps) : 0.0; }
  double ds_rms_mean() const noexcept { return steps ? ds_rms_sum / double(steps) : 0.0; }
  double kick_power() const noexcept { return time > 0 ? kick_square_sum / time : 0.0; }
  double ds_power() const noexcept { return time > 0 ? ds_square_sum / time : 0.0; }
};

/// The rms of n values from the sum of their squares (0 for none).
inline double rms(double square_sum, long n) noexcept { return n > 0 ? std::sqrt(square_sum / double(n)) : 0.0; }

/// The rms of a set of vectors about their mean: sqrt(<|k|^2> - |<k>|^2), from the sums over n of them.
template <class V>
double rms_about_mean(const V& sum, double square_sum, long n) noexcept {
  if (n <= 0) return 0.0;
  const double m2 = (sum / double(n)).squaredNorm();
  return std::sqrt(std::max(0.0, square_sum / double(n) - m2));
}

}  // namespace demps::mps
