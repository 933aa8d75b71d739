// PPE solver benchmark: every solver policy on the standard MPS Laplacian of a jittered 3D lattice (free
// surface on top, Neumann walls elsewhere; benchmarks/ppe_matrix.hpp), at re = 2.1 l0 and 3.1 l0, on 1 and 2
// threads, tolerance 1e-8 from a zero initial guess. Prints one markdown row per case: setup and solve
// seconds, iterations, the counted SpMV-equivalents (PpeStats) and the measured ones, (setup + solve) / the
// median time of one product with A. Then the AMG reuse study: a sequence of matrices from a drifting lattice,
// with the hierarchy rebuilt every k steps.
//   bench_ppe [--n NX,NY,NZ] [--re 2.1,3.1] [--threads 1,2] [--kernel ko|wendland] [--steps K] [--drift D]
//             [--reuse-only | --no-reuse | --interleaved-only]
#include "bench_support.hpp"
#include "ppe_matrix.hpp"

#include <demps/core/parallel.hpp>
#include <demps/core/timer.hpp>
#include <demps/kernel/koshizuka_oka.hpp>
#include <demps/kernel/lattice_reference.hpp>
#include <demps/kernel/wendland.hpp>
#include <demps/mps/ppe_solvers/amg_conjugate_gradient.hpp>
#include <demps/mps/ppe_solvers/bicgstab.hpp>
#include <demps/mps/ppe_solvers/conjugate_gradient.hpp>
#include <demps/mps/ppe_solvers/fused_conjugate_gradient.hpp>

#include <fmt/core.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace demps;
using namespace demps::mps;

namespace {

using bench::median;
using bench::parse_list;

struct Options {
  std::array<int, 3> count{50, 50, 49};
  std::vector<double> re{2.1, 3.1};
  std::vector<double> threads{1, 2};
  bool wendland = false;
  int steps = 10;
  bool reuse_only = false, skip_reuse = false, interleaved_only = false;
  double jitter = 0.1, drift = 0.02;
};

void set_threads(int t) {
  parallel::set_threads(t);
  Eigen::setNbThreads(t);
}

template <class K>
PpeMatrix<double> build(const ppe_test::Lattice<3>& L, double re) {
  const K k(re);
  const auto ref = kernel::lattice_reference(k, 1.0);
  return ppe_test::negated_laplacian<double>(L, k, 6.0 / (ref.lambda * ref.n0));
}

PpeMatrix<double> build(const Options& o, const ppe_test::Lattice<3>& L, double re) {
  return o.wendland ? build<kernel::Wendland<3, double>>(L, re) : build<kernel::KoshizukaOka<3, double>>(L, re);
}

double spmv_seconds(const PpeMatrix<double>& A) {
  PpeVector<double> x = PpeVector<double>::Ones(A.rows()), y(A.rows());
  std::vector<double> t;
  for (int k = 0; k < 15; ++k) {
    Stopwatch w;
    kernels::spmv(A, x, y);
    t.push_back(w.seconds());
    x[k] += y[k] * 1e-30;  // keep the products alive
  }
  return median(t);
}

// Three repetitions; each times one product with A (median of 15) right before its compute + solve, and the
// ratios are formed per repetition: the machine is shared, and a ratio of two times taken seconds apart
// survives a change of load better than a ratio of medians taken minutes apart.
template <class Solver>
void run_policy(Solver s, const PpeMatrix<double>& A, const PpeVector<double>& b, double re, int threads,
                const char* note = "") {
  std::vector<double> setup, solve, spmv, total_ratio, solve_ratio;
  PpeStats<double> st;
  for (int rep = 0; rep < 3; ++rep) {
    const double sp = spmv_seconds(A);
    Stopwatch w;
    s.compute(A);
    const double su = w.seconds();
    PpeVector<double> x = PpeVector<double>::Zero(A.rows());
    st = s.solve(b, x, {1e-8, 5000});
    setup.push_back(su);
    solve.push_back(st.seconds);
    spmv.push_back(sp);
    total_ratio.push_back((su + st.seconds) / sp);
    solve_ratio.push_back(st.seconds / sp);
  }
  fmt::print("| {} {} | {} | {} | {:.2f} | {:.4f} | {:.4f} | {} | {:.2e} | {} | {:.1f} | {:.1f} | {:.1f} |\n", Solver::name,
             note, re, threads, 1e3 * median(spmv), median(setup), median(solve), st.iterations, st.residual,
             st.converged ? "yes" : "NO", st.spmv_equivalents, median(total_ratio), median(solve_ratio));
  std::fflush(stdout);
}

void policies(const Options& o) {
  const auto L = ppe_test::jittered_lattice<3>(o.count, o.jitter, 12345);
  for (double re : o.re) {
    const auto A = build(o, L, re);
    const auto b = ppe_test::noisy_source<double>(static_cast<Index>(A.rows()), 777);
    fmt::print("\n### re = {} l0: {} unknowns, {:.1f} nonzeros per row ({})\n\n", re, A.rows(),
               static_cast<double>(A.nonZeros()) / static_cast<double>(A.rows()), o.wendland ? "Wendland" : "KO");
    for (double tt : o.threads) {
      const int t = static_cast<int>(tt);
      set_threads(t);
      fmt::print("| solver | re/l0 | threads | SpMV ms | setup s | solve s | iterations | residual | converged | "
                 "counted SpMV-eq | measured (setup+solve)/SpMV | measured solve/SpMV |\n");
      fmt::print("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
      run_policy(ConjugateGradient<double, JacobiPreconditioner>{}, A, b, re, t);
      run_policy(FusedConjugateGradient<double>{}, A, b, re, t);
      run_policy(ConjugateGradient<double, IncompleteCholesky>{}, A, b, re, t);
      run_policy(BiCGSTAB<double>{}, A, b, re, t);
      AmgParams every_step;
      every_step.rebuild_every = 1;  // full setup in every compute(): the cost of a step without reuse
      run_policy(AmgConjugateGradient<double>{every_step}, A, b, re, t, "(float levels, rebuilt)");
      run_policy(AmgConjugateGradient<double, double>{every_step}, A, b, re, t, "(double levels, rebuilt)");
      AmgConjugateGradient<double> amg;
      amg.compute(A);
      const auto& H = amg.hierarchy();
      fmt::print("\nAMG hierarchy: {} levels, rows", H.levels().size());
      for (const auto& Lv : H.levels()) fmt::print(" {}", Lv.A.rows());
      fmt::print(", nnz/row");
      for (const auto& Lv : H.levels())
        fmt::print(" {:.0f}", static_cast<double>(Lv.A.nonZeros()) / static_cast<double>(Lv.A.rows()));
      fmt::print("; operator complexity {:.3f}; counted cycle {:.2f} SpMV-eq, counted setup {:.2f} SpMV-eq\n",
                 H.operator_complexity(), H.cycle_spmv_equivalents(), H.setup_spmv_equivalents());
      const auto& T = H.setup_times();
      fmt::print("AMG setup seconds: convert {:.3f}, aggregate {:.3f}, prolongator {:.3f}, galerkin {:.3f}, smoother "
                 "{:.3f}, coarse {:.3f}\n\n", T.convert, T.aggregate, T.prolongator, T.galerkin, T.smoother, T.coarse);
    }
  }
}

// A run of o.steps matrices from a drifting lattice (same unknowns, entries and pattern change a little each
// step), each solved from the previous step's solution with a new source; the hierarchy rebuilt every k steps.
void reuse(const Options& o) {
  for (double re : o.re) {
    for (double tt : o.threads) {
      const int t = static_cast<int>(tt);
      set_threads(t);
      fmt::print("\n### AMG reuse, re = {} l0, threads {}, {} steps, drift {} l0 per step and axis\n\n", re, t,
                 o.steps, o.drift);
      fmt::print("| rebuild every | refresh | rebuilds | mean setup s | mean solve s | mean iterations | max iterations | "
                 "mean counted SpMV-eq | mean measured (setup+solve)/SpMV |\n|---|---|---|---|---|---|---|---|---|\n");
      for (int k : {1, 3, 5, 10}) {
        for (AmgRefresh mode : {AmgRefresh::galerkin, AmgRefresh::fine_only}) {
          if (k == 1 && mode == AmgRefresh::fine_only) continue;
          AmgParams ap;
          ap.rebuild_every = k;
          ap.refresh = mode;
          AmgConjugateGradient<double> s(ap);
          auto L = ppe_test::jittered_lattice<3>(o.count, o.jitter, 12345);
          PpeVector<double> x;
          double setup = 0, solve = 0, eq = 0, spmv = 0;
          int iters = 0, maxit = 0, rebuilds = 0;
          bool all = true;
          for (int step = 0; step < o.steps; ++step) {
            ppe_test::drift<3>(L, o.drift, 1000 + static_cast<std::uint64_t>(step));
            const auto A = build(o, L, re);
            // The source drifts too: the old one plus 10 % new noise, so the warm start helps as in a run.
            auto b = ppe_test::noisy_source<double>(static_cast<Index>(A.rows()), 777);
            b += 0.1 * ppe_test::noisy_source<double>(static_cast<Index>(A.rows()), 5000 + static_cast<std::uint64_t>(step));
            spmv += spmv_seconds(A);
            Stopwatch w;
            s.compute(A);
            setup += w.seconds();
            rebuilds += s.rebuilt() ? 1 : 0;
            const auto st = s.solve(b, x, {1e-8, 5000});
            solve += st.seconds;
            eq += st.spmv_equivalents;
            iters += st.iterations;
            maxit = std::max(maxit, st.iterations);
            all = all && st.converged;
          }
          const double n = o.steps;
          fmt::print("| {} | {} | {} | {:.4f} | {:.4f} | {:.1f} | {} | {:.1f} | {:.1f} |{}\n", k,
                     k == 1 ? "-" : (mode == AmgRefresh::galerkin ? "galerkin" : "fine_only"), rebuilds, setup / n, solve / n,
                     iters / n, maxit, eq / n, (setup + solve) / spmv, all ? "" : " (some NOT converged)");
          std::fflush(stdout);
        }
      }
    }
  }
}

// The three AMG costs that make up a step, each timed right after its own 10-product SpMV reference, medians of
// 7: a full setup, a fine_only refresh, a solve from x = 0. The least load-sensitive measurement here.
void amg_interleaved(const Options& o) {
  const auto L = ppe_test::jittered_lattice<3>(o.count, o.jitter, 12345);
  fmt::print("\n### AMG costs in SpMV times, each measured right after its SpMV reference (medians of 7)\n\n");
  fmt::print("| re/l0 | threads | SpMV ms | full setup | fine_only refresh | solve from 0 | iterations |\n"
             "|---|---|---|---|---|---|---|\n");
  for (double re : o.re) {
    const auto A = build(o, L, re);
    const auto b = ppe_test::noisy_source<double>(static_cast<Index>(A.rows()), 777);
    for (double tt : o.threads) {
      const int t = static_cast<int>(tt);
      set_threads(t);
      AmgParams every, keep;
      every.rebuild_every = 1;
      keep.rebuild_every = 1000;
      AmgConjugateGradient<double> fresh(every), kept(keep);
      kept.compute(A);
      PpeVector<double> ones = PpeVector<double>::Ones(A.rows()), y(A.rows());
      auto reference = [&] {
        Stopwatch w;
        for (int q = 0; q < 10; ++q) kernels::spmv(A, ones, y);
        return w.seconds() / 10;
      };
      std::vector<double> sp, setup, refresh, solve;
      int iterations = 0;
      for (int rep = 0; rep < 7; ++rep) {
        double s = reference();
        Stopwatch w;
        fresh.compute(A);
        setup.push_back(w.seconds() / s);
        sp.push_back(s);
        s = reference();
        w.restart();
        kept.compute(A);
        refresh.push_back(w.seconds() / s);
        s = reference();
        PpeVector<double> x = PpeVector<double>::Zero(A.rows());
        const auto st = kept.solve(b, x, {1e-8, 5000});
        solve.push_back(st.seconds / s);
        iterations = st.iterations;
      }
      fmt::print("| {} | {} | {:.2f} | {:.1f} | {:.1f} | {:.1f} | {} |\n", re, t, 1e3 * median(sp), median(setup),
                 median(refresh), median(solve), iterations);
      std::fflush(stdout);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) {
        fmt::print(stderr, "{} needs a value\n", a);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--n") {
      const auto v = parse_list(next());
      if (v.size() != 3) {
        fmt::print(stderr, "--n needs NX,NY,NZ\n");
        return 2;
      }
      for (int k = 0; k < 3; ++k) o.count[static_cast<std::size_t>(k)] = static_cast<int>(v[static_cast<std::size_t>(k)]);
    } else if (a == "--re") {
      o.re = parse_list(next());
    } else if (a == "--threads") {
      o.threads = parse_list(next());
    } else if (a == "--kernel") {
      const std::string k = next();
      if (k != "ko" && k != "wendland") {
        fmt::print(stderr, "--kernel must be ko or wendland\n");
        return 2;
      }
      o.wendland = k == "wendland";
    } else if (a == "--steps") {
      o.steps = std::atoi(next());
    } else if (a == "--drift") {
      o.drift = std::atof(next());
    } else if (a == "--reuse-only") {
      o.reuse_only = true;
    } else if (a == "--no-reuse") {
      o.skip_reuse = true;
    } else if (a == "--interleaved-only") {
      o.interleaved_only = true;
    } else {
      fmt::print(stderr, "unknown flag {}\n", a);
      return 2;
    }
  }
  fmt::print("# PPE benchmark: lattice {}x{}x{} (top layer Dirichlet), jitter {} l0, tolerance 1e-8, x0 = 0\n",
             o.count[0], o.count[1], o.count[2], o.jitter);
  if (o.interleaved_only) {
    amg_interleaved(o);
    return 0;
  }
  if (!o.reuse_only) policies(o);
  if (!o.reuse_only) amg_interleaved(o);
  if (!o.skip_reuse) reuse(o);
}
