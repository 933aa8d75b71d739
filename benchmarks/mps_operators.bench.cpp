// Throughput of the MPS operators one at a time, on a jittered 3D lattice of fluid particles (re = 3.1 l0,
// Wendland, double): pairs within re per second (median of 7 repetitions), and the PPE assembly. What each
// fluid step costs per neighbour pass; the whole step is in bench_coupled_overhead and the examples.
//   bench_mps_operators [--n 32] [--threads T]
// Not a test: prints a table.
#include <demps/core/parallel.hpp>
#include <demps/kernel.hpp>
#include <demps/mps.hpp>
#include <demps/neighbor/cell_list.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace demps;

namespace {
using T = double;
constexpr int D = 3;
using V = Vec<D, T>;

template <class F>
double median_seconds(F&& f) {
  std::vector<double> s;
  for (int rep = 0; rep < 7; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(s.begin(), s.end());
  return s[s.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  int n = 32, threads = 0;
  for (int a = 1; a + 1 < argc; a += 2) {
    if (!std::strcmp(argv[a], "--n")) n = std::atoi(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--threads")) threads = std::atoi(argv[a + 1]);
  }
  parallel::set_threads(threads);
  const T l0 = 0.01;
  const kernel::Wendland<D, T> k(3.1 * l0);
  const auto ref = kernel::lattice_reference(k, l0);
  const Box<D, T> box(V::Constant(-4 * l0), V::Constant(T(n + 4) * l0));
  std::vector<V> x, u;
  std::vector<std::uint8_t> kind;
  std::mt19937 rng(1);
  std::uniform_real_distribution<T> jit(-0.1, 0.1), vel(-1, 1);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int l = 0; l < n; ++l) {
        x.push_back(l0 * V(T(i) + jit(rng), T(j) + jit(rng), T(l) + jit(rng)));
        u.push_back(V(vel(rng), vel(rng), vel(rng)));
        kind.push_back(std::uint8_t(mps::ParticleKind::Fluid));
      }
  const std::size_t N = x.size();
  neighbor::CellList<D, T> cells(box, k.radius() * T(1.1));
  neighbor::NeighborList list;
  cells.build(std::span<const V>(x), neighbor::FullList{}, list);
  const mps::PairView<D, T> v{box, std::span<const V>(x), list, std::span<const std::uint8_t>(kind)};
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < N; ++i) v.for_each_neighbor(i, k.radius(), [&](std::size_t, const V&, T) { ++pairs; });

  std::vector<T> nd(N), rate(N), p(N), rho(N, T(1000)), src(N);
  std::vector<V> out(N);
  std::vector<std::uint8_t> surface(N, 0);
  for (std::size_t i = 0; i < N; ++i) p[i] = T(1000) * T(9.81) * (T(n) * l0 - x[i][2]);
  const mps::HigherOrderLaplacian<D, T> hl(ref);
  const mps::StandardLaplacian<D, T> sl(ref);
  const mps::StandardGradient<D, T> gs(ref);
  const mps::CorrectedGradient<D, T> gc(ref);
  const mps::StabilizedCorrectedGradient<D, T> gcm(ref);
  const mps::DynamicStabilization<D, T> ds(mps::StabilizationParams<T>{T(0.8), l0});
  mps::PpeSystem<T> sys;

  std::printf("%zu particles, %.1f pairs within re per particle, %d thread(s)\n", N, double(pairs) / double(N),
              parallel::max_threads());
  std::printf("%-34s %12s %14s\n", "operator", "ms/pass", "M pairs/s");
  auto row = [&](const char* name, auto&& f) {
    const double s = median_seconds(f);
    std::printf("%-34s %12.3f %14.1f\n", name, 1e3 * s, double(pairs) / s / 1e6);
  };
  row("number density", [&] { mps::number_density(k, v, std::span<T>(nd)); });
  row("number density rate", [&] { mps::number_density_rate(k, v, std::span<const V>(u), std::span<T>(rate)); });
  row("number density + rate (fused)", [&] {
    mps::number_density_and_rate(k, v, std::span<const V>(u), std::span<T>(nd), std::span<T>(rate));
  });
  auto viscous = [&](const auto& lap) {
    const auto Ns = std::ptrdiff_t(N);
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
    for (std::ptrdiff_t ii = 0; ii < Ns; ++ii) {
      const auto i = std::size_t(ii);
      V s = V::Zero();
      v.for_each_neighbor(i, k.radius(), [&](std::size_t j, const V&, T r) { s += lap.coefficient(k, r) * (u[j] - u[i]); });
      out[i] = s;
    }
  };
  row("Laplacian of u, standard", [&] { viscous(sl); });
  row("Laplacian of u, HL (eq. 12)", [&] { viscous(hl); });
  const std::span<const T> ps(p);
  const std::span<const std::uint8_t> ss(surface);
  row("gradient, standard (p_min)", [&] { gs.gradient(k, v, ps, ss, std::span<V>(out)); });
  row("gradient, GC (eqs. 14-15)", [&] { gc.gradient(k, v, ps, ss, std::span<V>(out)); });
  row("gradient, GCmin (the default)", [&] { gcm.gradient(k, v, ps, ss, std::span<V>(out)); });
  row("DS (eqs. 16-18)", [&] { ds.correction(v, std::span<const V>(u), std::span<const T>(rho), T(1e-3), std::span<V>(out)); });
  row("PPE assembly (HL)", [&] {
    mps::assemble_ppe(k, hl, v, ss, std::span<const T>(src), std::span<const T>(rho), ps, T(1e-3), T(0), sys);
  });
  // The same passes on the list cut to re by a number-density pass (InRangeRows, what Fluid::step does
  // at r*): the skin's pairs, a quarter of each row here, are no longer visited.
  mps::InRangeRows<T> in_range;
  in_range.near_radius = T(1.05) * ds.visit_radius();  // as Fluid sets it: DS reads each row's near part
  row("number density + rate, keeping rows", [&] {
    mps::number_density_and_rate(k, v, std::span<const V>(u), std::span<T>(nd), std::span<T>(rate), &in_range);
  });
  auto vr = v;
  vr.in_range = &in_range;
  row("number density, rows cut to re", [&] { mps::number_density(k, vr, std::span<T>(nd)); });
  row("gradient, GCmin, rows cut to re", [&] { gcm.gradient(k, vr, ps, ss, std::span<V>(out)); });
  row("DS, near rows", [&] { ds.correction(vr, std::span<const V>(u), std::span<const T>(rho), T(1e-3), std::span<V>(out)); });
  row("PPE assembly (HL), rows cut to re", [&] {
    mps::assemble_ppe(k, hl, vr, ss, std::span<const T>(src), std::span<const T>(rho), ps, T(1e-3), T(0), sys);
  });
  return 0;
}
