#pragma once
// Time-averaged vertical profiles of the fluid particles, the quantities of the paper's Figs. 11-13: mean
// velocity, turbulent kinetic energy (eq. 25) and Reynolds stress (eq. 26), optionally in a spanwise band
// [y_lo, y_hi) so that the centre plane and the region next to the side wall can be compared.
//
// Fluctuations are about the bin's time mean, from sums and sums of products in one pass:
// <u'v'> = <uv> - <u><v> over all particle-samples in the bin. Eq. (26) is printed as R = -rho u'v'
// (u streamwise, v spanwise); the shear stress of an open-channel flow is -rho <u'w'> (w vertical). Both
// are written (reynolds_uv, reynolds_uw); docs/theory/diagnostics.md discusses the ambiguity.
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"
#include "demps/diagnostics/detail/inputs.hpp"
#include "demps/diagnostics/vertical_bins.hpp"
#include "demps/io/csv_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fmt/format.h>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace demps::diagnostics {

/// The spanwise band [y_lo, y_hi) a fluid profile is restricted to; the default takes every y. 3D only.
template <Scalar T>
struct SpanwiseBand {
  T y_lo = -std::numeric_limits<T>::infinity();
  T y_hi = std::numeric_limits<T>::infinity();

  bool unbounded() const noexcept { return std::isinf(y_lo) && y_lo < 0 && std::isinf(y_hi) && y_hi > 0; }
  bool contains(T y) const noexcept { return y >= y_lo && y < y_hi; }
  void validate() const {
    if (std::isnan(y_lo) || y_lo == std::numeric_limits<T>::infinity())
      throw InvalidParameter("band.y_lo", fmt::format("{}", y_lo), "a number or -inf");
    if (!(y_hi > y_lo))
      throw InvalidParameter("band.y_hi", fmt::format("{}", y_hi), fmt::format("> band.y_lo = {}", y_lo));
  }
};

/// One bin of the fluid profile. Quantities of a bin without any particle-sample are NaN.
template <Scalar T>
struct FluidProfileRow {
  T z;                        ///< bin centre [m]
  T u_mean, v_mean, w_mean;   ///< mean streamwise, spanwise, vertical velocity [m/s] (Fig. 11); v = 0 in 2D
  T tke;                      ///< k = (<u'^2> + <v'^2> + <w'^2>) / 2 [m^2/s^2], eq. (25) (Fig. 12)
  T reynolds_uv;              ///< -rho <u'v'> [Pa], eq. (26) as printed; 0 in 2D (no spanwise motion)
  T reynolds_uw;              ///< -rho <u'w'> [Pa], the channel-flow shear stress (Fig. 13, see the note)
  std::int64_t samples;       ///< particle-samples in the bin
  T u_rms, v_rms, w_rms;      ///< sqrt(<u'^2>) etc. [m/s]
};

template <int D, Scalar T>
  requires SpatialDimension<D>
class FluidProfileAccumulator {
public:
  using VecT = Vec<D, T>;
  using Row = FluidProfileRow<T>;

  /// bins in z, the fluid density rho of eq. (26) [kg/m^3], and the spanwise band (3D; must stay unbounded
  /// in 2D, which has no spanwise axis).
  FluidProfileAccumulator(VerticalBins<T> bins, T density, SpanwiseBand<T> band = {})
      : bins_(bins), rho_(density), band_(band), acc_(std::size_t(bins.count())) {
    check::positive("density", density);
    band_.validate();
    if constexpr (D == 2)
      if (!band_.unbounded())
        throw InvalidParameter("band", fmt::format("[{}, {})", band_.y_lo, band_.y_hi),
                               "(-inf, inf) in 2D (there is no spanwise axis)");
  }

  /// Adds one snapshot: positions and velocities of the particles; exclude (optional, one entry per
  /// particle) skips particles whose entry is non-zero. The MPS kind column can be passed as is
  /// (Fluid = 0; wall and dummy particles are non-zero and skipped).
  void add_sample(std::span<const VecT> positions, std::span<const VecT> velocities,
                  std::span<const std::uint8_t> exclude = {}) {
    const std::size_t n = positions.size();
    detail::check_length("velocities", velocities.size(), "positions", n);
    if (!exclude.empty()) detail::check_length("exclude", exclude.size(), "positions", n);
    for (std::size_t i = 0; i < n; ++i) {
      if (!exclude.empty() && exclude[i]) continue;
      if constexpr (D == 3)
        if (!band_.contains(positions[i][1])) continue;
      const int k = bins_.bin_of(positions[i][D - 1]);
      if (k < 0) continue;
      Bin& b = acc_[std::size_t(k)];
      const Acc u = Acc(velocities[i][0]), w = Acc(velocities[i][D - 1]);
      const Acc v = D == 3 ? Acc(velocities[i][1]) : Acc(0);
      b.n += 1;
      b.u += u;
      b.v += v;
      b.w += w;
      b.uu += u * u;
      b.vv += v * v;
      b.ww += w * w;
      b.uv += u * v;
      b.uw += u * w;
    }
    ++samples_;
  }

  std::int64_t samples() const noexcept { return samples_; }
  const VerticalBins<T>& bins() const noexcept { return bins_; }
  const SpanwiseBand<T>& band() const noexcept { return band_; }
  T density() const noexcept { return rho_; }
  void reset() {
    std::fill(acc_.begin(), acc_.end(), Bin{});
    samples_ = 0;
  }

  std::vector<Row> rows() const {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    std::vector<Row> out;
    out.reserve(acc_.size());
    for (std::size_t k = 0; k < acc_.size(); ++k) {
      const Bin& b = acc_[k];
      Row r{};
      r.z = bins_.centre(int(k));
      r.samples = std::int64_t(b.n);
      if (b.n == 0) {
        r.u_mean = r.v_mean = r.w_mean = r.tke = r.reynolds_uv = r.reynolds_uw = nan;
        r.u_rms = r.v_rms = r.w_rms = nan;
      } else {
        const Acc mu = b.u / b.n, mv = b.v / b.n, mw = b.w / b.n;
        // Variances clipped at 0: <u^2> - <u>^2 can round to a tiny negative for a steady bin.
        const Acc cuu = std::max(Acc(0), b.uu / b.n - mu * mu), cvv = std::max(Acc(0), b.vv / b.n - mv * mv),
                  cww = std::max(Acc(0), b.ww / b.n - mw * mw);
        r.u_mean = T(mu);
        r.v_mean = T(mv);
        r.w_mean = T(mw);
        r.tke = T(Acc(0.5) * (cuu + cvv + cww));                 // eq. (25)
        r.reynolds_uv = T(-Acc(rho_) * (b.uv / b.n - mu * mv));  // eq. (26) as printed
        r.reynolds_uw = T(-Acc(rho_) * (b.uw / b.n - mu * mw));  // the vertical momentum flux
        r.u_rms = T(std::sqrt(cuu));
        r.v_rms = T(std::sqrt(cvv));
        r.w_rms = T(std::sqrt(cww));
      }
      out.push_back(r);
    }
    return out;
  }

  /// The CSV columns, in order; the first eight are the profile format the plotting scripts read.
  static std::vector<std::string> csv_header() {
    return {"z", "u_mean", "v_mean", "w_mean", "tke", "reynolds_uv", "reynolds_uw", "samples", "u_rms", "v_rms", "w_rms"};
  }

  /// Writes rows() to path atomically through io::CsvTable.
  void write_csv(const std::filesystem::path& path) const {
    io::CsvTable table(csv_header());
    for (const Row& r : rows())
      table.add_row({double(r.z), double(r.u_mean), double(r.v_mean), double(r.w_mean), double(r.tke),
                     double(r.reynolds_uv), double(r.reynolds_uw), double(r.samples), double(r.u_rms),
                     double(r.v_rms), double(r.w_rms)});
    table.write(path);
  }

private:
  using Acc = detail::accumulator_t<T>;
  struct Bin {
    Acc n = 0, u = 0, v = 0, w = 0, uu = 0, vv = 0, ww = 0, uv = 0, uw = 0;
  };

  VerticalBins<T> bins_;
  T rho_;
  SpanwiseBand<T> band_;
  std::vector<Bin> acc_;
  std::int64_t samples_ = 0;
};

}  // namespace demps::diagnostics
