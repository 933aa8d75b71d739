#pragma once
// Time-averaged vertical profiles of the grains, the quantities of the paper's Figs. 5-10: mean and rms
// velocity (Figs. 5, 7), true and side-view concentration (Fig. 6, eq. 24), collision frequency (Fig. 8),
// the x force split and the resultant x and z force per grain (Figs. 9, 10).
//
// A grain belongs to the bin holding its centre height. Averages <.> are over all grain-samples that fell
// in a bin (a sample = one call of add_sample), so fluctuations are about the bin's time mean:
// u_rms = sqrt(<u^2> - <u>^2). Fixed grains (the rough bed) are excluded from the velocity, force and
// collision statistics (they do not move; their forces are reactions) but are included in both
// concentrations (they occupy volume and hide grains behind them). See docs/theory/diagnostics.md.
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"
#include "demps/diagnostics/detail/inputs.hpp"
#include "demps/diagnostics/side_view.hpp"
#include "demps/diagnostics/slab_volume.hpp"
#include "demps/diagnostics/vertical_bins.hpp"
#include "demps/io/csv_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace demps::diagnostics {

/// One bin of the grain profile. Quantities with no free grain-sample in the bin are NaN.
template <Scalar T>
struct GrainProfileRow {
  T z;                   ///< bin centre [m]
  T u_mean, w_mean;      ///< mean streamwise (axis 0) and vertical (axis D-1) velocity [m/s] (Fig. 5)
  T u_rms, w_rms;        ///< rms fluctuation about the bin's mean [m/s] (Fig. 7)
  T concentration;       ///< true volume fraction: time mean of grain volume in the slab / slab volume
  T concentration_side;  ///< eq. (24) from the grains visible through the side wall (Fig. 6)
  T collision_rate;      ///< collisions per free grain per second (Fig. 8)
  T f_contact_x, f_fluid_x, f_gravity_x;  ///< mean x force per free grain [N], by origin (Fig. 9)
  T f_total_x, f_total_z;                 ///< mean resultant (contact + fluid + gravity) x and z force [N] (Fig. 10)
  std::int64_t samples;  ///< free grain-samples in the bin (the population of the means above)
  T grains_mean;         ///< mean number of grain centres (free and fixed) in the bin per sample
  T visible_mean;        ///< mean number of side-visible grain centres in the bin per sample (k0 of eq. 24)
};

template <int D, Scalar T>
  requires SpatialDimension<D>
class GrainProfileAccumulator {
public:
  using VecT = Vec<D, T>;
  using Row = GrainProfileRow<T>;

  /// bins in z; section = the streamwise length and spanwise width the slabs span (slab volume
  /// dz * length * width, area dz * length in 2D) and the side view's streamwise extent; side_view = eq. 24.
  GrainProfileAccumulator(VerticalBins<T> bins, ChannelSection<T> section, SideViewParameters<T> side_view = {})
      : bins_(bins), section_(section), side_(side_view), acc_(std::size_t(bins.count())) {
    section_.template validate<D>();
    side_.validate();
  }

  /// Adds one snapshot. Every span has one entry per grain (in any order, the same order in all spans):
  /// centre positions, velocities, radii, fixed flags (non-zero = fixed), the contact force (eq. 19), the
  /// fluid force (eqs. 6-7) and the gravity force on each grain, and the number of collisions each grain
  /// started since the previous sample (not the running total). sample_interval_seconds is the simulated
  /// time since the previous sample: the collision rate is collisions / (grains x seconds).
  void add_sample(std::span<const VecT> positions, std::span<const VecT> velocities, std::span<const T> radii,
                  std::span<const std::uint8_t> fixed, std::span<const VecT> contact_force,
                  std::span<const VecT> fluid_force, std::span<const VecT> gravity_force,
                  std::span<const std::int64_t> collisions_since_last_sample, T sample_interval_seconds) {
    const std::size_t n = positions.size();
    detail::check_length("velocities", velocities.size(), "positions", n);
    detail::check_length("radii", radii.size(), "positions", n);
    detail::check_length("fixed", fixed.size(), "positions", n);
    detail::check_length("contact_force", contact_force.size(), "positions", n);
    detail::check_length("fluid_force", fluid_force.size(), "positions", n);
    detail::check_length("gravity_force", gravity_force.size(), "positions", n);
    detail::check_length("collisions_since_last_sample", collisions_since_last_sample.size(), "positions", n);
    check::positive("sample_interval_seconds", sample_interval_seconds);
    detail::check_radii(radii);
    for (std::size_t i = 0; i < n; ++i)
      if (collisions_since_last_sample[i] < 0)
        throw InvalidParameter(fmt::format("collisions_since_last_sample[{}]", i),
                               fmt::format("{}", collisions_since_last_sample[i]),
                               ">= 0 (collisions since the previous sample, not a difference of running totals "
                               "taken across a re-ordering)");

    // Side view (eq. 24): which grains the camera behind the side wall sees. In 2D every grain is seen.
    visible_.assign(n, 1);
    if constexpr (D == 3) {
      if (pixel_ == T(0) && n > 0) pixel_ = side_.pixel > T(0) ? side_.pixel : *std::min_element(radii.begin(), radii.end()) / T(4);
      raster_.find_visible(section_, positions, radii, pixel_, std::span(visible_), side_.min_visible_fraction);
    }

    slab_.assign(acc_.size(), Acc(0));
    add_slab_measures<D, T>(bins_, positions, radii, std::span(slab_));
    for (std::size_t k = 0; k < acc_.size(); ++k) acc_[k].volume += slab_[k];

    const Acc dt = Acc(sample_interval_seconds);
    for (std::size_t i = 0; i < n; ++i) {
      const int k = bins_.bin_of(positions[i][D - 1]);
      if (k < 0) continue;
      Bin& b = acc_[std::size_t(k)];
      b.grains += 1;
      if (visible_[i]) {
        b.visible += 1;
        b.visible_volume += Acc(ball_measure<D>(radii[i]));
      }
      if (fixed[i]) continue;
      const Acc u = Acc(velocities[i][0]), w = Acc(velocities[i][D - 1]);
      b.n += 1;
      b.u += u;
      b.w += w;
      b.uu += u * u;
      b.ww += w * w;
      b.collisions += Acc(collisions_since_last_sample[i]);
      b.seconds += dt;
      const Acc fc = Acc(contact_force[i][0]), ff = Acc(fluid_force[i][0]), fg = Acc(gravity_force[i][0]);
      b.fc += fc;
      b.ff += ff;
      b.fg += fg;
      b.fz += Acc(contact_force[i][D - 1]) + Acc(fluid_force[i][D - 1]) + Acc(gravity_force[i][D - 1]);
    }
    ++samples_;
  }

  /// Snapshots added so far.
  std::int64_t samples() const noexcept { return samples_; }
  const VerticalBins<T>& bins() const noexcept { return bins_; }
  const ChannelSection<T>& section() const noexcept { return section_; }
  /// The side-view pixel in use (0 before the first 3D sample when left automatic).
  T side_view_pixel() const noexcept { return pixel_; }
  /// Forget all samples (e.g. after the spin-up).
  void reset() {
    std::fill(acc_.begin(), acc_.end(), Bin{});
    samples_ = 0;
  }

  /// The profile, one row per bin from the lowest.
  std::vector<Row> rows() const {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    const Acc S = Acc(samples_);
    const Acc slab = Acc(bins_.dz()) * Acc(section_.template cross_section<D>());
    std::vector<Row> out;
    out.reserve(acc_.size());
    for (std::size_t k = 0; k < acc_.size(); ++k) {
      const Bin& b = acc_[k];
      Row r{};
      r.z = bins_.centre(int(k));
      r.samples = std::int64_t(b.n);
      const bool any = b.n > 0;
      const auto mean = [&](Acc s) { return any ? T(s / b.n) : nan; };
      const auto rms = [&](Acc s, Acc ss) {
        if (!any) return nan;
        const Acc m = s / b.n;
        return T(std::sqrt(std::max(Acc(0), ss / b.n - m * m)));
      };
      r.u_mean = mean(b.u);
      r.w_mean = mean(b.w);
      r.u_rms = rms(b.u, b.uu);
      r.w_rms = rms(b.w, b.ww);
      r.collision_rate = any ? T(b.collisions / b.seconds) : nan;
      r.f_contact_x = mean(b.fc);
      r.f_fluid_x = mean(b.ff);
      r.f_gravity_x = mean(b.fg);
      r.f_total_x = mean(b.fc + b.ff + b.fg);
      r.f_total_z = mean(b.fz);
      if (samples_ > 0) {
        r.concentration = T(b.volume / (S * slab));
        r.grains_mean = T(b.grains / S);
        r.visible_mean = T(b.visible / S);
        r.concentration_side = side_concentration(k);
      } else {
        r.concentration = r.concentration_side = r.grains_mean = r.visible_mean = nan;
      }
      out.push_back(r);
    }
    return out;
  }

  /// Eq. (24) for bin k over the window of side_.window centred on it (the bin alone when the window is not
  /// taller): k0 and V_p from the bins it covers, each weighted by the fraction of the bin inside the
  /// window, and A = the covered height times the section length. Clipped at the ends of the bin range.
  T side_concentration(std::size_t k) const {
    const Acc S = Acc(samples_);
    const Acc dz = Acc(bins_.dz());
    const Acc half = std::max(Acc(side_.window), dz) / 2;
    const Acc zc = Acc(bins_.centre(int(k)));
    Acc visible = acc_[k].visible, volume = acc_[k].visible_volume, height = dz;
    if (Acc(side_.window) > dz)  // the neighbouring bins the window reaches, by their overlap
      for (std::size_t j = 0; j < acc_.size(); ++j) {
        if (j == k) continue;
        const Acc lo = Acc(bins_.centre(int(j))) - dz / 2;
        const Acc overlap = std::min(lo + dz, zc + half) - std::max(lo, zc - half);
        if (!(overlap > 0)) continue;
        const Acc w = std::min(Acc(1), overlap / dz);
        visible += w * acc_[j].visible;
        volume += w * acc_[j].visible_volume;
        height += w * dz;
      }
    if (!(visible > 0)) return T(0);
    return side_view_concentration<D>(T(volume / visible), T(visible / S), T(height * Acc(section_.length)), side_.chi);
  }

  /// The CSV columns, in order; the first fourteen are the profile format the plotting scripts read.
  static std::vector<std::string> csv_header() {
    return {"z",           "u_mean",      "w_mean",    "u_rms",     "w_rms",      "concentration",
            "concentration_side", "collision_rate", "f_contact_x", "f_fluid_x", "f_gravity_x", "f_total_x",
            "f_total_z",   "samples",     "grains_mean", "visible_mean"};
  }

  /// Writes rows() to path (profiles.csv) atomically through io::CsvTable.
  void write_csv(const std::filesystem::path& path) const {
    io::CsvTable table(csv_header());
    for (const Row& r : rows())
      table.add_row({double(r.z), double(r.u_mean), double(r.w_mean), double(r.u_rms), double(r.w_rms),
                     double(r.concentration), double(r.concentration_side), double(r.collision_rate),
                     double(r.f_contact_x), double(r.f_fluid_x), double(r.f_gravity_x), double(r.f_total_x),
                     double(r.f_total_z), double(r.samples), double(r.grains_mean), double(r.visible_mean)});
    table.write(path);
  }

private:
  using Acc = detail::accumulator_t<T>;
  struct Bin {
    Acc n = 0, u = 0, w = 0, uu = 0, ww = 0;        // free grain-samples and velocity sums
    Acc collisions = 0, seconds = 0;                 // collisions and grain-seconds of free grains
    Acc fc = 0, ff = 0, fg = 0, fz = 0;              // x force by origin, resultant z force
    Acc volume = 0;                                  // grain volume in the slab, summed over samples
    Acc grains = 0, visible = 0, visible_volume = 0;  // centres (all grains), side-visible centres, their volume
  };

  VerticalBins<T> bins_;
  ChannelSection<T> section_;
  SideViewParameters<T> side_;
  T pixel_ = 0;
  std::vector<Bin> acc_;
  std::int64_t samples_ = 0;
  // scratch, kept between samples
  std::vector<std::uint8_t> visible_;
  std::vector<Acc> slab_;
  [[no_unique_address]] std::conditional_t<D == 3, SideViewRaster<T>, std::monostate> raster_;
};

}  // namespace demps::diagnostics
