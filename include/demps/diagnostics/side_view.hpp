#pragma once
// Side-view counting of the paper's eq. (24), after Larcher et al. (2007): the flume concentration was
// measured on video through the side wall, so only grains not hidden by others were counted. Here the
// view is from the side wall (the plane of smallest y) in the +y direction:
//  - the x-z plane is rasterised with square pixels (default edge d_min / 8) and each grain's projected
//    disc is drawn into a z-buffer whose depth is y of the sphere's near surface at the pixel centre
//    (smaller y is nearer the wall and wins; equal depths go to the smaller grain index);
//  - a grain is visible when the pixel holding its centre's projection belongs to it;
//  - the streamwise axis wraps when the section is periodic (a grain near x_hi hides one near x_lo).
// Cost O(N * pixels per grain + pixels), no pair loop. Then C_s = V_p (k0 / (A chi))^1.5 per bin (eq. 24).
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"
#include "demps/diagnostics/detail/inputs.hpp"
#include "demps/diagnostics/slab_volume.hpp"
#include "demps/diagnostics/vertical_bins.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <limits>
#include <span>
#include <vector>

namespace demps::diagnostics {

/// Parameters of the side view (eq. 24).
template <Scalar T>
struct SideViewParameters {
  /// Pixel edge of the x-z raster [m]; 0 = the smallest grain diameter / 8. At most the smallest radius, so
  /// the pixel holding a grain's centre always lies inside the grain's projected disc.
  T pixel = 0;
  /// The correction factor chi of eq. (24), in (0, 1]; the paper uses 0.93 (Larcher et al.: 0.91-0.93).
  T chi = T(0.93);
  /// Height of the counting window of eq. (24) centred on each bin [m]; 0 (or less than the bin height) =
  /// the bin itself. Bins thinner than a grain follow the layering of the bed: the count of visible
  /// centres per area swings with the layers and eq. (24)'s power 3/2 amplifies the swing (C_s of 0.5-2.3
  /// in the default sheetflow bed with bins of d/2). A window of about one grain diameter averages a layer
  /// (grain_profile.hpp takes the partial bins at its ends by their overlap).
  T window = 0;
  /// A grain counts as visible when the raster cell of its centre is its own and at least this fraction of
  /// its projected disc (cells) is its own, in [0, 1]. 0 = the centre criterion alone: a grain of the
  /// second layer whose centre shows through a gap of the first counts. The paper counts "only the
  /// particles not hidden by other surrounding particles"; 0.5 reads "hidden" as "more than half covered".
  T min_visible_fraction = 0;

  void validate() const {
    check::non_negative("side_view.pixel", pixel);
    check::in_left_open("side_view.chi", chi, T(0), T(1));
    check::non_negative("side_view.window", window);
    check::in_closed("side_view.min_visible_fraction", min_visible_fraction, T(0), T(1));
  }
};

/// Eq. (24): C_s = V_p (k0 / (A chi))^1.5, with k0 the visible grains counted in the window of area A and
/// V_p the grain volume. The power 3/2 turns the areal density of the grains in the first layer behind the
/// wall into a volumetric one (one grain per n^(-1/3) cube); chi corrects for grains partly hidden.
/// In 2D there is no depth: every grain is seen and the analogue is the exact centre count,
/// C = A_p k0 / A (chi unused).
template <int D, Scalar T>
  requires SpatialDimension<D>
T side_view_concentration(T grain_measure, T visible_count, T area, T chi) noexcept {
  if constexpr (D == 3)
    return grain_measure * std::pow(visible_count / (area * chi), T(1.5));
  else
    return grain_measure * visible_count / area;
}

/// The z-buffer of the side view. Keeps its buffers between samples; one per accumulator.
template <Scalar T>
class SideViewRaster {
public:
  using VecT = Vec<3, T>;
  /// Largest raster accepted (cells); a bigger one means a pixel far too small or a grain far away.
  static constexpr std::size_t max_cells = std::size_t(1) << 27;

  /// visible[i] = 1 when grain i is seen from the side wall (the -y side), else 0: the cell of its centre is
  /// its own and so is at least min_fraction of the cells of its disc. pixel = 0 picks the smallest
  /// diameter / 8. Grains with a non-finite position, and (non-periodic section) grains whose centre lies
  /// outside [x_lo, x_lo + length), are neither drawn nor visible.
  void find_visible(const ChannelSection<T>& section, std::span<const VecT> x, std::span<const T> radii, T pixel,
                    std::span<std::uint8_t> visible, T min_fraction = T(0)) {
    check::in_closed("side_view.min_visible_fraction", min_fraction, T(0), T(1));
    section.template validate<2>();  // x_lo and length; the raster does not need the width
    check::non_negative("side_view.pixel", pixel);
    detail::check_length("radii", radii.size(), "positions", x.size());
    detail::check_length("visible", visible.size(), "positions", x.size());
    detail::check_radii(radii);
    if (x.size() > std::size_t(std::numeric_limits<Index>::max()))
      throw InvalidParameter("positions", fmt::format("{} grains", x.size()), "at most 2^31 - 1 grains");
    std::fill(visible.begin(), visible.end(), std::uint8_t(0));
    if (x.empty()) return;

    const T r_min = *std::min_element(radii.begin(), radii.end());
    if (pixel == T(0)) pixel = r_min / T(4);
    if (pixel > r_min)
      throw InvalidParameter("side_view.pixel", fmt::format("{}", pixel),
                             fmt::format("(0, smallest grain radius = {}]", r_min));

    // Raster: nx columns of width px <= pixel that tile the streamwise length exactly (the wrap is seamless),
    // rows of height `pixel` from the lowest grain bottom up to the highest grain top.
    T z_lo = std::numeric_limits<T>::infinity(), z_hi = -z_lo;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (finite(x[i])) {
        z_lo = std::min(z_lo, x[i][2] - radii[i]);
        z_hi = std::max(z_hi, x[i][2] + radii[i]);
      }
    if (!(z_hi >= z_lo)) return;  // no finite grain
    const double cols = std::ceil(double(section.length) / double(pixel));
    const double rows = std::floor(double(z_hi - z_lo) / double(pixel)) + 1;
    if (!(cols * rows <= double(max_cells)))
      throw InvalidParameter("side_view.pixel", fmt::format("{}", pixel),
                             fmt::format("a pixel giving at most {} raster cells (the grains span {} in x and [{}, {}] "
                                         "in z: {} x {} cells)",
                                         max_cells, section.length, z_lo, z_hi, cols, rows));
    nx_ = std::size_t(cols);
    nz_ = std::size_t(rows);
    px_ = section.length / T(nx_);
    pz_ = pixel;
    depth_.assign(nx_ * nz_, std::numeric_limits<T>::infinity());
    owner_.assign(nx_ * nz_, Index(-1));
    drawn_.assign(x.size(), 0);

    for (std::size_t i = 0; i < x.size(); ++i) {
      T s;
      if (!streamwise(section, x[i], s)) continue;
      draw(Index(i), s, x[i][2] - z_lo, x[i][1], radii[i], section.periodic_x);
    }
    owned_.assign(x.size(), 0);
    if (min_fraction > T(0))
      for (const Index o : owner_)
        if (o >= 0) ++owned_[std::size_t(o)];
    for (std::size_t i = 0; i < x.size(); ++i) {
      T s;
      if (!streamwise(section, x[i], s)) continue;
      const std::size_t cx = std::min(nx_ - 1, std::size_t(s / px_));
      const std::size_t cz = std::min(nz_ - 1, std::size_t(std::max(T(0), (x[i][2] - z_lo) / pz_)));
      const bool centre = owner_[cz * nx_ + cx] == Index(i);
      const bool enough = !(min_fraction > T(0)) || T(owned_[i]) >= min_fraction * T(drawn_[i]);
      visible[i] = centre && enough ? 1 : 0;
    }
  }

  /// Cells of grain i's disc drawn in the last call, and how many of them it owns (the latter only counted
  /// when min_fraction > 0).
  std::size_t drawn_cells(std::size_t i) const { return drawn_.at(i); }
  std::size_t owned_cells(std::size_t i) const { return owned_.at(i); }

  /// Raster of the last call: columns (along x), rows (along z), pixel width and height, owner per cell
  /// (row-major from the lowest row; -1 = background). For tests and pictures.
  std::size_t columns() const noexcept { return nx_; }
  std::size_t rows() const noexcept { return nz_; }
  T pixel_width() const noexcept { return px_; }
  T pixel_height() const noexcept { return pz_; }
  std::span<const Index> owners() const noexcept { return owner_; }

private:
  static bool finite(const VecT& p) noexcept { return std::isfinite(double(p[0] + p[1] + p[2])); }

  /// Streamwise raster coordinate s = x - x_lo, wrapped into [0, length) when periodic. False when the
  /// position is not finite or (non-periodic) outside the section.
  static bool streamwise(const ChannelSection<T>& sec, const VecT& p, T& s) noexcept {
    if (!finite(p)) return false;
    s = p[0] - sec.x_lo;
    if (sec.periodic_x) {
      s -= sec.length * std::floor(s / sec.length);
      if (!(s < sec.length)) s = T(0);  // s just below 0 rounds up to length
      return true;
    }
    return s >= T(0) && s < sec.length;
  }

  /// Draws the disc of grain i (centre s, zr in raster coordinates, depth y, radius r) into the z-buffer:
  /// every cell whose centre lies strictly inside the disc, with the near-surface depth y - sqrt(r^2 - rho^2).
  void draw(Index i, T s, T zr, T y, T r, bool periodic) {
    const long long ia = (long long)std::ceil((s - r) / px_ - T(0.5));
    const long long ib = (long long)std::floor((s + r) / px_ - T(0.5));
    const long long ja = std::max(0LL, (long long)std::ceil((zr - r) / pz_ - T(0.5)));
    const long long jb = std::min((long long)nz_ - 1, (long long)std::floor((zr + r) / pz_ - T(0.5)));
    const long long n = (long long)nx_;
    for (long long ix = ia; ix <= ib; ++ix) {
      long long c = ix;
      if (periodic)
        c = ((c % n) + n) % n;
      else if (c < 0 || c >= n)
        continue;
      const T dx = (T(ix) + T(0.5)) * px_ - s;
      for (long long iz = ja; iz <= jb; ++iz) {
        const T dz = (T(iz) + T(0.5)) * pz_ - zr;
        const T q = r * r - dx * dx - dz * dz;
        if (!(q > T(0))) continue;
        const T depth = y - std::sqrt(q);
        const std::size_t cell = std::size_t(iz) * nx_ + std::size_t(c);
        ++drawn_[std::size_t(i)];
        if (depth < depth_[cell] || (depth == depth_[cell] && i < owner_[cell])) {
          depth_[cell] = depth;
          owner_[cell] = i;
        }
      }
    }
  }

  std::size_t nx_ = 0, nz_ = 0;
  T px_ = 0, pz_ = 0;
  std::vector<T> depth_;
  std::vector<Index> owner_;
  std::vector<std::size_t> drawn_, owned_;
};

/// One snapshot's visibility flags (a fresh raster each call; accumulators keep theirs).
template <Scalar T>
std::vector<std::uint8_t> visible_from_side_wall(const ChannelSection<T>& section, std::span<const Vec<3, T>> positions,
                                                 std::span<const T> radii, T pixel = T(0), T min_fraction = T(0)) {
  std::vector<std::uint8_t> v(positions.size());
  SideViewRaster<T>().find_visible(section, positions, radii, pixel, std::span(v), min_fraction);
  return v;
}

/// One snapshot's side-view concentration profile (eq. 24): per bin, k0 = visible grains whose centre is in
/// the bin, A = dz * section.length, V_p = the mean volume of those grains. 3D only.
template <Scalar T>
std::vector<T> side_view_concentration_profile(const VerticalBins<T>& bins, const ChannelSection<T>& section,
                                               std::span<const Vec<3, T>> positions, std::span<const T> radii,
                                               const SideViewParameters<T>& params = {}) {
  params.validate();
  const auto vis = visible_from_side_wall(section, positions, radii, params.pixel, params.min_visible_fraction);
  std::vector<T> count(std::size_t(bins.count()), 0), volume(std::size_t(bins.count()), 0);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const int k = bins.bin_of(positions[i][2]);
    if (!vis[i] || k < 0) continue;
    count[std::size_t(k)] += 1;
    volume[std::size_t(k)] += ball_measure<3>(radii[i]);
  }
  std::vector<T> c(count.size(), 0);
  for (std::size_t k = 0; k < c.size(); ++k)
    if (count[k] > 0)
      c[k] = side_view_concentration<3>(volume[k] / count[k], count[k], bins.dz() * section.length, params.chi);
  return c;
}

}  // namespace demps::diagnostics
