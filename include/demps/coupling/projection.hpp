#pragma once
// The projection of grains onto fluid particles (eqs. 3-5 of the paper): for every fluid particle i and
// every grain s that overlaps it, the overlap volume V_is = integral of phi_sl over the particle's volume,
// kept as a CSR list by fluid particle. The solid volume fraction of a fluid particle is
// phi_i = sum_s V_is / l0^D (eq. 3).
//
// Volume conservation (docs/theory/coupling.md): the fluid particles' balls do not tile space, so
// sum_i V_is differs from the grain volume V_s by a few per cent depending on where the grain sits. With
// `conserve_volume` each grain's overlaps are scaled by V_s / sum_i V_is, so that every grain projects
// exactly its own volume (and, in hydrostatics, feels exactly Archimedes' buoyancy). A fluid particle
// whose fraction would exceed 1 is scaled back to 1 (counted in `clipped`).
#include "demps/core/box.hpp"
#include "demps/core/errors.hpp"
#include "demps/core/parallel.hpp"
#include "demps/core/types.hpp"
#include "demps/coupling/grain_bins.hpp"
#include "demps/coupling/overlap.hpp"

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

namespace demps::coupling {

template <int D, Scalar T>
struct OverlapList {
  std::vector<Index> offsets;  ///< row i of fluid particle i: [offsets[i], offsets[i+1])
  std::vector<Index> grain;    ///< grain index of each entry
  std::vector<T> volume;       ///< overlap volume V_is of each entry [m^D]
  std::vector<T> fraction;     ///< phi_i = sum_s V_is / l0^D, per fluid particle (eq. 3)
  std::size_t clipped = 0;     ///< fluid particles whose fraction was scaled back to 1
  std::size_t entries() const noexcept { return grain.size(); }
  /// Per thread, the entries of its block of rows before they are copied into place (build_overlaps);
  /// kept so that their capacity is reused from step to step.
  struct Stage {
    std::vector<Index> grain;
    std::vector<T> volume;
  };
  std::vector<Stage> stage;
};

/// Builds the overlap list of the fluid particles at xf (only those with take[i] != 0) with the grains at
/// xg of radii rg. l0 is the fluid spacing (particle volume l0^D). OpenMP over fluid particles, rows in a
/// fixed order: the result does not depend on the thread count. Positions must be wrapped into the box to
/// within half a period on periodic axes (as the solvers keep them): see Box::nearest_image.
template <int D, Scalar T>
void build_overlaps(const Box<D, T>& box, std::span<const Vec<D, T>> xf, std::span<const std::uint8_t> take,
                    std::span<const Vec<D, T>> xg, std::span<const T> rg, T l0, bool conserve_volume,
                    GrainBins<D, T>& bins, OverlapList<D, T>& out) {
  using VecT = Vec<D, T>;
  if (take.size() != xf.size())
    throw InvalidParameter("overlap mask size", fmt::format("{}", take.size()), fmt::format("{} (fluid particles)", xf.size()));
  if (rg.size() != xg.size())
    throw InvalidParameter("grain radii size", fmt::format("{}", rg.size()), fmt::format("{} (grains)", xg.size()));
  check::positive("l0", l0);
  const std::size_t nf = xf.size();
  const T rf = fluid_particle_radius<D, T>(l0);
  const T vf = ball_volume<D, T>(rf);
  T rmax = 0;
  for (T r : rg) rmax = std::max(rmax, r);
  out.offsets.assign(nf + 1, 0);
  out.fraction.assign(nf, T(0));
  out.clipped = 0;
  if (xg.empty() || nf == 0) {
    out.grain.clear();
    out.volume.clear();
    return;
  }
  bins.build(box, xg, rmax + rf);
  const auto n = static_cast<std::ptrdiff_t>(nf);
  auto visit = [&](std::size_t i, auto&& emit) {
    bins.for_each_candidate(xf[i], [&](std::size_t s) {
      const T d = box.nearest_image(VecT(xg[s] - xf[i])).norm();
      if (d < rg[s] + rf) emit(s, lens_volume<D, T>(rg[s], rf, d));
    });
  };
  // One pass over the candidates: each thread stages the entries of its block of rows in row order, then
  // copies them into place once the offsets are known. The same entries, in the same order, on any thread
  // count (a count pass followed by a fill pass computed every lens volume twice).
  out.stage.resize(std::size_t(parallel::max_threads()));
#if defined(_OPENMP)
#pragma omp parallel
#endif
  {
    const auto [lo, hi] = parallel::block_of(n, parallel::thread_id(), parallel::team_size());
    auto& st = out.stage[std::size_t(parallel::thread_id())];
    st.grain.clear();
    st.volume.clear();
    for (std::ptrdiff_t ii = lo; ii < hi; ++ii) {
      const auto i = std::size_t(ii);
      const std::size_t first = st.grain.size();
      if (take[i])
        visit(i, [&](std::size_t s, T v) {
          if (!(v > T(0))) return;
          st.grain.push_back(Index(s));
          st.volume.push_back(v);
        });
      out.offsets[i + 1] = static_cast<Index>(st.grain.size() - first);
    }
#if defined(_OPENMP)
#pragma omp barrier
#pragma omp single
#endif
    {
      for (std::size_t i = 0; i < nf; ++i) out.offsets[i + 1] += out.offsets[i];
      out.grain.resize(std::size_t(out.offsets[nf]));
      out.volume.resize(std::size_t(out.offsets[nf]));
    }  // (implicit barrier)
    if (lo < hi) {
      const auto at = static_cast<std::ptrdiff_t>(out.offsets[std::size_t(lo)]);
      std::copy(st.grain.begin(), st.grain.end(), out.grain.begin() + at);
      std::copy(st.volume.begin(), st.volume.end(), out.volume.begin() + at);
    }
  }
  if (conserve_volume) {  // every grain projects exactly its own volume
    std::vector<T> sum(xg.size(), T(0));
    for (std::size_t k = 0; k < out.grain.size(); ++k) sum[std::size_t(out.grain[k])] += out.volume[k];
    for (std::size_t s = 0; s < sum.size(); ++s) sum[s] = sum[s] > T(0) ? ball_volume<D, T>(rg[s]) / sum[s] : T(0);
    const auto entries = static_cast<std::ptrdiff_t>(out.grain.size());
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
    for (std::ptrdiff_t k = 0; k < entries; ++k) out.volume[std::size_t(k)] *= sum[std::size_t(out.grain[std::size_t(k)])];
  }
  // each row its own fraction (the sum in row order, as before): the same on any thread count
  std::size_t clipped = 0;
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) reduction(+ : clipped)
#endif
  for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
    const auto i = std::size_t(ii);
    T v = 0;
    for (auto k = std::size_t(out.offsets[i]); k < std::size_t(out.offsets[i + 1]); ++k) v += out.volume[k];
    T phi = v / vf;
    if (phi > T(1)) {  // more solid than the particle holds (grains overlapping each other, or packed tight)
      const T scale = T(1) / phi;
      for (auto k = std::size_t(out.offsets[i]); k < std::size_t(out.offsets[i + 1]); ++k) out.volume[k] *= scale;
      phi = T(1);
      ++clipped;
    }
    out.fraction[i] = phi;
  }
  out.clipped = clipped;
}

}  // namespace demps::coupling
