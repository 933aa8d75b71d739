// What the coupled solver costs when a scene composes nothing to couple: the same 2D hydrostatic tank
// stepped by the fluid alone and by Coupled<Fluid, Grains, NoCoupling> with no grains. Alternating blocks
// of steps on two identical tanks; medians of the per-step wall time. The difference must be within noise
// (issue 6: a scene pays only for what it composes).
//   bench_coupled_overhead [--steps N] [--blocks N] [--threads N]
#include "bench_support.hpp"

#include <demps/coupling.hpp>
#include <demps/dem.hpp>
#include <demps/io/cli.hpp>
#include <demps/io/run_main.hpp>
#include <demps/mps/variants.hpp>
#include <demps/scene/tank.hpp>
#include <demps/solver.hpp>

#include <algorithm>
#include <cstdio>
#include <vector>

using namespace demps;
using V = Vec<2, double>;
using Fluid = mps::HlHsEcsDsFluid<2, double>;
using Grains = dem::Grains<2, double, dem::LinearSpringDashpot<dem::ConstantFriction>, dem::LockedRotation>;
using Solver = Coupled<Fluid, Grains, coupling::NoCoupling>;

namespace {
scene::TankSpec<2, double> tank() {
  scene::TankSpec<2, double> s;
  s.hi = V(0.4, 0.3);
  s.l0 = 0.005;
  s.re = 3.1 * s.l0;
  s.headroom = 0.1;
  return s;
}
Fluid::Params params() {
  Fluid::Params p;
  p.l0 = 0.005;
  p.re_over_l0 = 3.1;
  p.gravity = V(0, -9.81);
  p.dt_max = 5e-4;  // fixed by the bound: both runs take identical steps
  return p;
}
template <class AddFn>
void fill(AddFn&& add) {
  const auto s = tank();
  scene::build_tank_walls(s, [&](const V& x, mps::ParticleKind k) { add(x, k); });
  scene::build_fluid_block(V::Zero().eval(), V(0.4, 0.2), 0.005, [&](const V& x) { add(x, mps::ParticleKind::Fluid); });
}
using bench::median;
}  // namespace

int main(int argc, char** argv) {
  return io::run_main(argc, argv, [](int ac, char** av) {
    int steps = 20, blocks = 15, threads = 1;
    io::CommandLine cli("bench_coupled_overhead", "fluid alone vs Coupled<Fluid, Grains, NoCoupling> without grains");
    cli.add("--steps", steps, "steps per block").range(1, 100000);
    cli.add("--blocks", blocks, "alternating blocks per solver").range(1, 10000);
    cli.add("--threads", threads, "OpenMP threads").range(1, 1024);
    if (cli.parse(ac, av) == io::ParseResult::help) return 0;
    parallel::set_threads(threads);
    Fluid alone(tank().domain(), params());
    fill([&](const V& x, mps::ParticleKind k) { alone.add(x, k); });
    Solver coupled(tank().domain(), params(), Grains::Parameters{}, Grains::LawParameters{});
    fill([&](const V& x, mps::ParticleKind k) { coupled.fluid().add(x, k); });
    std::vector<double> ta, tc;
    for (int b = 0; b < blocks; ++b) {
      Stopwatch s1;
      for (int k = 0; k < steps; ++k) alone.step();
      ta.push_back(s1.seconds() / steps);
      Stopwatch s2;
      for (int k = 0; k < steps; ++k) coupled.step();
      tc.push_back(s2.seconds() / steps);
    }
    const bool same = alone.particles().get<field::Position>() == coupled.fluid().particles().get<field::Position>();
    const double ma = median(ta), mc = median(tc);
    std::printf("%zu particles, %d x %d steps, %d thread(s): fluid alone %.4g ms/step, coupled (no grains, "
                "NoCoupling) %.4g ms/step, difference %+.2f %%; identical states: %s\n",
                alone.particles().size(), blocks, steps, threads, 1e3 * ma, 1e3 * mc, 100 * (mc / ma - 1),
                same ? "yes" : "NO");
    std::printf("sizeof: Fluid %zu, Grains %zu, Coupled %zu bytes\n", sizeof(Fluid), sizeof(Grains), sizeof(Solver));
    return same ? 0 : 1;
  });
}
