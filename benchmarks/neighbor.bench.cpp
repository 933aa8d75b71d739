// Neighbour search benchmark: cell-list builds (full, half, and full with the rows of the lowest 20 % of the
// particles skipped, as the MPS fluid skips its dummies) and a number-density loop on 125k particles of a
// jittered cubic lattice (periodic x, y), at re = 2.1 l0 and 3.1 l0, on 1 and 2 threads, and the same radius queries
// through nanoflann's k-d tree when its header is installed. Prints medians of several repetitions.
//
//   bench_neighbor [repetitions=7] [lattice side=50] [baseline|ab]
// "baseline" turns off the run-time AVX2 dispatch of the cell list (CellList::use_wide_simd(false)); "ab" runs
// only the interleaved one-thread comparison (baseline kernel, AVX2 kernel, nanoflann) in thread CPU time.
#include <demps/core/parallel.hpp>
#include <demps/core/timer.hpp>
#include <demps/neighbor/cell_list.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <string>
#include <random>
#include <vector>

#if __has_include(<nanoflann.hpp>)
#include <nanoflann.hpp>
#define DEMPS_BENCH_HAVE_NANOFLANN 1
#endif

namespace {
using namespace demps;
using namespace demps::neighbor;
using V = Vec<3, double>;

/// Wall-clock median and minimum, and the median process CPU time, of reps calls of f. On a shared
/// machine the minimum and the CPU time are the better estimates of what the code itself costs.
struct Timing {
  double median = 0, min = 0, cpu = 0;
};

inline double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

inline double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

template <class F>
Timing measure(int reps, F&& f) {
  std::vector<double> wall, cpu;
  for (int r = 0; r < reps; ++r) {
    const double c0 = process_cpu_seconds();
    Stopwatch w;
    f();
    wall.push_back(w.seconds());
    cpu.push_back(process_cpu_seconds() - c0);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[wall.size() / 2], wall.front(), cpu[cpu.size() / 2]};
}

std::string ms(const Timing& t) {
  return fmt::format("{:7.2f} ms (min {:6.2f}, cpu {:6.2f})", 1e3 * t.median, 1e3 * t.min, 1e3 * t.cpu);
}

/// n_i = sum_j w(r_ij) with the Wendland weight w = (1 - q)^4 (1 + 4 q), q = r / re, r recomputed from the
/// positions (minimum image on the periodic axes) through the full list.
void number_density(const Box<3, double>& box, const std::vector<V>& x, const NeighborList& l, double re,
                    std::vector<double>& n) {
  const double inv_re = 1.0 / re;
  const double Lx = box.length(0), Ly = box.length(1);
  const double hx = Lx / 2, hy = Ly / 2;
  const auto N = static_cast<std::ptrdiff_t>(x.size());
  const Index* off = l.offsets.data();
  const Index* idx = l.indices.data();
  const V* p = x.data();
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < N; ++i) {
    const double xi = p[i][0], yi = p[i][1], zi = p[i][2];
    double sum = 0;
    for (Index k = off[i]; k < off[i + 1]; ++k) {
      const V& q = p[idx[k]];
      double dx = q[0] - xi, dy = q[1] - yi;
      const double dz = q[2] - zi;
      dx = dx > hx ? dx - Lx : (dx < -hx ? dx + Lx : dx);
      dy = dy > hy ? dy - Ly : (dy < -hy ? dy + Ly : dy);
      const double s = std::sqrt(dx * dx + dy * dy + dz * dz) * inv_re;
      const double a = 1.0 - s, a2 = a * a;
      sum += a2 * a2 * (1.0 + 4.0 * s);  // Wendland weight, w(re) = 0
    }
    n[std::size_t(i)] = sum;
  }
}

#if defined(DEMPS_BENCH_HAVE_NANOFLANN)
struct Cloud {
  const std::vector<V>* x;
  std::size_t kdtree_get_point_count() const { return x->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return (*x)[i][int(d)]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;
  }
};
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3, Index>;
#endif

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  const int side = argc > 2 ? std::max(4, std::atoi(argv[2])) : 50;
  const std::string mode = argc > 3 ? argv[3] : "";
  const bool wide = mode != "baseline";
  const double l0 = 1.0;
  const Box<3, double> box(V::Zero(), V::Constant(side * l0), {true, true, false});
  const Box<3, double> closed(V::Zero(), V::Constant(side * l0));
  std::vector<V> x;
  std::mt19937 gen(2024);
  std::uniform_real_distribution<double> jitter(-0.1 * l0, 0.1 * l0);
  for (int k = 0; k < side; ++k)
    for (int j = 0; j < side; ++j)
      for (int i = 0; i < side; ++i)
        x.push_back(V((i + 0.5) * l0 + jitter(gen), (j + 0.5) * l0 + jitter(gen), (k + 0.5) * l0 + jitter(gen)));
  const int max_threads = parallel::max_threads();
#if defined(DEMPS_BENCH_HAVE_NANOFLANN)
  if (mode == "ab") {
    // One thread, closed box, cell order: baseline kernel, AVX2 dispatch and nanoflann interleaved, thread CPU
    // time, minimum over the repetitions: the least load-sensitive comparison on a shared machine.
    parallel::set_threads(1);
    for (double re : {2.1, 3.1}) {
      CellList<3, double> cl(closed, re * l0);
      {
        const auto perm = cl.sort_order(std::span<const V>(x));
        std::vector<V> y(x.size());
        for (std::size_t s = 0; s < x.size(); ++s) y[s] = x[std::size_t(perm[s])];
        x.swap(y);
      }
      const std::span<const V> xs(x);
      NeighborList l;
      Cloud cloud{&x};
      double best_base = 1e9, best_wide = 1e9, best_nf = 1e9;
      std::size_t found = 0;
      for (int r = 0; r < reps; ++r) {
        for (bool w : {false, true}) {
          cl.use_wide_simd(w);
          cl.build(xs, FullList{}, l);
          const double t0 = thread_cpu_seconds();
          cl.build(xs, FullList{}, l);
          (w ? best_wide : best_base) = std::min(w ? best_wide : best_base, thread_cpu_seconds() - t0);
        }
        const double t0 = thread_cpu_seconds();
        Tree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
        tree.buildIndex();
        std::vector<std::pair<Index, double>> matches;
        nanoflann::SearchParams params;
        params.sorted = false;
        std::size_t total = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
          const double q[3] = {x[i][0], x[i][1], x[i][2]};
          total += tree.radiusSearch(q, re * l0 * re * l0, matches, params) - 1;
        }
        best_nf = std::min(best_nf, thread_cpu_seconds() - t0);
        found = total;
      }
      fmt::print("re = {} l0, closed box, 1 thread, thread CPU min of {}: cell list baseline {:.2f} ms, AVX2 "
                 "dispatch {:.2f} ms, nanoflann tree+queries {:.2f} ms ({} vs {} pairs): {:.1f}x / {:.1f}x\n",
                 re, reps, 1e3 * best_base, 1e3 * best_wide, 1e3 * best_nf, l.pairs(), found, best_nf / best_base,
                 best_nf / best_wide);
    }
    return 0;
  }
#endif
  fmt::print("neighbour search: {} particles, jittered cubic lattice (l0 = 1, jitter +-0.1 l0), periodic x y, "
             "{} repetitions (medians), OpenMP {} (max {} threads), cell-list kernel: {}\n",
             x.size(), reps, parallel::openmp_enabled() ? "on" : "off", max_threads,
             wide ? "AVX2 when the CPU has it" : "baseline (AVX2 dispatch off)");

  for (double re : {2.1, 3.1}) {
    // Cell order first, as a solver keeps it.
    CellList<3, double> cells(box, re * l0);
    cells.use_wide_simd(wide);
    {
      const auto perm = cells.sort_order(std::span<const V>(x));
      std::vector<V> y(x.size());
      for (std::size_t s = 0; s < x.size(); ++s) y[s] = x[std::size_t(perm[s])];
      x.swap(y);
    }
    const auto& nc = cells.cells_per_axis();
    fmt::print("\nre = {} l0 (cells {}x{}x{})\n", re, nc[0], nc[1], nc[2]);
    NeighborList full, half;
    std::vector<double> n(x.size());
    for (int threads : {1, 2}) {
      if (threads > max_threads && !parallel::openmp_enabled()) continue;
      parallel::set_threads(threads);
      const std::span<const V> xs(x);
      cells.build(xs, FullList{}, full);  // warm-up: buffers reach their steady size
      cells.build(xs, HalfList{}, half);
      const Timing t_full = measure(reps, [&] { cells.build(xs, FullList{}, full); });
      const Timing t_half = measure(reps, [&] { cells.build(xs, HalfList{}, half); });
      const Timing t_sort = measure(reps, [&] { (void)cells.sort_order(xs); });
      number_density(box, x, full, re * l0, n);
      const Timing t_nd = measure(reps, [&] { number_density(box, x, full, re * l0, n); });
      double n0 = 0;
      for (double v : n) n0 += v;
      n0 /= double(n.size());
      const double P = double(full.pairs());
      fmt::print("  {} thread(s): full build     {}: {:6.1f} M pairs/s (median), {:6.1f} (min); {:.3g} pairs, "
                 "{:.1f} per particle\n",
                 threads, ms(t_full), 1e-6 * P / t_full.median, 1e-6 * P / t_full.min, P, P / double(x.size()));
      fmt::print("               half build     {}: {:6.1f} M pairs/s\n", ms(t_half),
                 1e-6 * double(half.pairs()) / t_half.median);
      fmt::print("               sort_order     {}\n", ms(t_sort));
      {  // rows left empty for the lowest 20 % of the lattice, as an MPS fluid skips its dummies
        std::vector<std::uint8_t> skip(x.size());
        for (std::size_t i = 0; i < x.size(); ++i) skip[i] = x[i][2] < 0.2 * side * l0 ? 1 : 0;
        NeighborList part;
        cells.build(xs, FullList{}, part, std::span<const std::uint8_t>(skip));
        const Timing t_skip = measure(reps, [&] { cells.build(xs, FullList{}, part, std::span<const std::uint8_t>(skip)); });
        fmt::print("               skip 20 % rows {}: {:.3g} pairs, {:.2f} of the full build's time\n", ms(t_skip),
                   double(part.pairs()), t_skip.median / t_full.median);
      }
      {  // a solver's build between sorts: cell order once, then every particle moved up to 0.15 l0
        std::vector<V> drifted = x;
        std::uniform_real_distribution<double> step(-0.15 * l0, 0.15 * l0);
        for (auto& p : drifted) {
          p = box.wrap(V(p + V(step(gen), step(gen), step(gen))));
          p[2] = std::clamp(p[2], 0.0, std::nextafter(side * l0, 0.0));  // z is closed
        }
        NeighborList dl;
        cells.build(std::span<const V>(drifted), FullList{}, dl);
        const Timing t_d = measure(reps, [&] { cells.build(std::span<const V>(drifted), FullList{}, dl); });
        fmt::print("               drifted input  {}: full build after a 0.15 l0 drift, unsorted ({:.3g} pairs)\n",
                   ms(t_d), double(dl.pairs()));
      }
      if (threads == 1) {  // the general path: the same points in a random order
        std::vector<V> shuffled = x;
        std::shuffle(shuffled.begin(), shuffled.end(), gen);
        NeighborList u;
        cells.build(std::span<const V>(shuffled), FullList{}, u);
        const Timing t_u = measure(reps, [&] { cells.build(std::span<const V>(shuffled), FullList{}, u); });
        fmt::print("               unsorted input {}: full build of shuffled points ({:.3g} pairs)\n", ms(t_u),
                   double(u.pairs()));
      }
      fmt::print("               number density {}: {:6.1f} M pairs/s per thread (median), {:6.1f} (min), "
                 "{:6.1f} (cpu); mean n = {:.4f}\n",
                 ms(t_nd), 1e-6 * P / t_nd.median / threads, 1e-6 * P / t_nd.min / threads,
                 1e-6 * P / t_nd.cpu, n0);
    }

#if defined(DEMPS_BENCH_HAVE_NANOFLANN)
    // nanoflann has no periodic images: compare on the closed box (same points, non-periodic lists).
    CellList<3, double> closed_cells(closed, re * l0);
    closed_cells.use_wide_simd(wide);
    NeighborList cl;
    Cloud cloud{&x};
    for (int threads : {1, 2}) {
      parallel::set_threads(threads);
      const std::span<const V> xs(x);
      closed_cells.build(xs, FullList{}, cl);
      const Timing t_ours = measure(reps, [&] { closed_cells.build(xs, FullList{}, cl); });
      std::size_t found = 0;
      const double r2 = re * l0 * re * l0;
      Tree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
      auto queries = [&] {
        std::size_t total = 0;
#pragma omp parallel reduction(+ : total)
        {
          std::vector<std::pair<Index, double>> matches;
          nanoflann::SearchParams params;
          params.sorted = false;
#pragma omp for schedule(static)
          for (std::ptrdiff_t i = 0; i < std::ptrdiff_t(x.size()); ++i) {
            const double q[3] = {x[std::size_t(i)][0], x[std::size_t(i)][1], x[std::size_t(i)][2]};
            total += tree.radiusSearch(q, r2, matches, params) - 1;  // minus the query point itself
          }
        }
        found = total;
      };
      const Timing t_tree = measure(reps, [&] { tree.buildIndex(); });
      const Timing t_query = measure(reps, queries);
      fmt::print("  nanoflann 1.{}.{} ({} thread(s), closed box, same points): tree {}, queries {}; {:.4g} pairs "
                 "(cell list {:.4g})\n",
                 (NANOFLANN_VERSION >> 4) & 0xf, NANOFLANN_VERSION & 0xf, threads, ms(t_tree), ms(t_query),
                 double(found), double(cl.pairs()));
      fmt::print("      cell list {}: {:.1f}x faster than tree + queries ({:.1f}x than the queries alone; "
                 "min-time ratio {:.1f}x)\n",
                 ms(t_ours), (t_tree.median + t_query.median) / t_ours.median, t_query.median / t_ours.median,
                 (t_tree.min + t_query.min) / t_ours.min);
    }
#else
    fmt::print("  nanoflann.hpp not found (Debian libnanoflann-dev): comparison skipped\n");
#endif
  }
  parallel::set_threads(max_threads);
  return 0;
}
