// A suspension of grains settling in still water: does the coupling hinder settling as concentration grows,
// as Richardson & Zaki (1954) measured? The sheet layer of the sheetflow runs at concentrations of 0.1-0.5,
// where a real suspension settles at (1 - c)^2.4 of one grain's speed.
//   hindered_settling --out out/hs [--concentration 0.1] [--hindrance none|di-felice] [--s 1.54] [--d 0.0035]
//                     [--l0 0.0035] [--vtk]
// Scene: a column periodic in x and y (no side walls: no wall effect, as in R-Z's extrapolation), a floor,
// water --depth diameters deep. The water first relaxes alone for --settle-time (as in examples/settling).
// Then grains fill the column from 2 d above the floor to 4 d below the surface at volume concentration c,
// on a jittered cubic lattice (no overlaps), all at rest.
// Measured: the mean vertical velocity of the grains in a fixed band (--band-lo to --band-hi diameters above
// the floor), over the window --window-start to --end-time after the release. The band must lie below the
// suspension's upper interface and above the deposit building on the floor for the whole window: a band
// emptied shows in band_grains_min, a deposit rising into it in settling_drift.
// Metrics (summary.json): settling_velocity (mean downward grain speed in the band over the window),
// reference_single (Ferguson & Church), rowe_exponent, richardson_zaki_velocity (reference_single
// (1 - c)^n), settling_over_single (settling_velocity / reference_single), settling_over_richardson_zaki,
// band_grains_mean, band_grains_min, settling_drift (the change of the band's mean speed between the two
// halves of the window, relative to the mean: steady when small; a deposit that rises into the band makes
// it large and negative). scripts/sweep_hindered_settling.sh runs a sweep over c and plots w against
// Richardson & Zaki, both over Ferguson & Church's w0 (docs/results/sheetflow.md). Also series.csv: t, w_band, grains_in_band, z_top (the
// mean height of the top 5 % of the grains).
#include "common/coupled_case.hpp"
#include "common/keep_on_failure.hpp"

#include <demps/coupling/hindered_settling.hpp>
#include <demps/io/cli.hpp>
#include <demps/io/csv_writer.hpp>
#include <demps/io/run_main.hpp>
#include <demps/scene/suspension.hpp>
#include <demps/scene/tank.hpp>

#include <algorithm>
#include <cmath>

using namespace demps;

namespace {
struct Options {
  std::string out = "out/hindered_settling", variant = "enhanced";
  examples::CouplingFlags coupling;
  double concentration = 0.1, s = 1.54, d = 0.0035, l0 = 0.0035, width_d = 10, depth_d = 80;
  double settle_time = 1.0, window_start = 0.15, end_time = 0.4, band_lo_d = 15, band_hi_d = 45;
  double nu = 1e-6, stiffness = 1e3, vtk_every = 0.02;
  int threads = 0;
  int seed = 1;
  bool vtk = false, quiet = false;
};

template <class Fluid>
void run(const Options& o) {
  using T = double;
  using V = Vec<3, T>;
  using Grains = dem::Grains<3, T, dem::LinearSpringDashpot<dem::ConstantFriction>, dem::LockedRotation, dem::FluidForcing>;
  using Solver = Coupled<Fluid, Grains, coupling::VolumeFraction>;
  const T g = 9.81, rho_l = 1000, width = o.width_d * o.d, depth = o.depth_d * o.d;

  const T w_ref = coupling::FergusonChurch<T>{}(o.d, o.s, o.nu, g);
  const auto fp = examples::still_water_params<Fluid>(o.l0, o.nu, g, w_ref);
  scene::TankSpec<3, T> tank;
  tank.hi = V(width, width, T(1.25) * depth);
  tank.l0 = o.l0;
  tank.re = o.l0 * fp.re_over_l0;
  tank.periodic = {true, true, false};
  const Box<3, T> box = tank.domain();
  typename Grains::Parameters gp;
  gp.gravity = fp.gravity;
  const auto lp = examples::settling_contact<Grains>(o.stiffness);
  coupling::VolumeFractionParams<T> vp;
  examples::apply_coupling_flags(o.coupling, vp);
  Solver solver(box, fp, gp, lp, vp);
  auto& fluid = solver.fluid();
  auto& grains = solver.grains();
  scene::build_tank_walls(tank, [&](const V& x, mps::ParticleKind k) { fluid.add(x, k); });
  scene::build_fluid_block(V::Zero().eval(), V(width, width, depth), o.l0,
                           [&](const V& x) { fluid.add(x, mps::ParticleKind::Fluid); });
  grains.add_plane(dem::Plane<3, T>(V::Zero(), V::UnitZ()));

  examples::CoupledVtk vtk(o.vtk, o.out, o.vtk_every);
  io::ProgressOptions po;
  po.end_time = o.settle_time + o.end_time;
  po.quiet = o.quiet;
  io::ProgressLine progress(po);
  const double band_lo = o.band_lo_d * o.d, band_hi = o.band_hi_d * o.d;
  std::vector<double> ts, ws, counts, tops;
  double output_seconds = 0;
  const examples::RunClock clock(solver);
  fluid.initialize();
  solver.run_until(T(o.settle_time), [&](const Solver& s) {
    vtk.maybe_write(s, output_seconds);
    progress.update(s.steps(), double(s.time()), fmt::format("water settling  PPE {} it", s.fluid().last_ppe().iterations));
  });
  for (const V& x : scene::suspension_lattice<T>(o.concentration, o.d, width, 2 * o.d, depth - 4 * o.d, std::uint32_t(o.seed)))
    grains.add(x, o.d / 2, o.s * rho_l);
  std::vector<double> z_sorted;
  auto write_series = [&] {
    ScopedTimer t(output_seconds);
    io::CsvTable::from_columns({"t", "w_band", "grains_in_band", "z_top"}, ts, ws, counts, tops)
        .write(std::filesystem::path(o.out) / "series.csv");
  };
  auto after_step = [&](const Solver& s) {
    const auto& gs = s.grains().storage();
    const auto& x = gs.template get<dem::field::Position>();
    const auto& v = gs.template get<dem::field::Velocity>();
    double w = 0;
    std::size_t n = 0;
    z_sorted.clear();
    for (std::size_t i = 0; i < x.size(); ++i) {
      z_sorted.push_back(x[i][2]);
      if (x[i][2] >= band_lo && x[i][2] < band_hi) w += v[i][2], ++n;
    }
    const std::size_t top = std::max<std::size_t>(1, z_sorted.size() / 20);
    std::partial_sort(z_sorted.begin(), z_sorted.begin() + std::ptrdiff_t(top), z_sorted.end(), std::greater<>());
    ts.push_back(double(s.time()) - o.settle_time);
    ws.push_back(n ? w / double(n) : std::numeric_limits<double>::quiet_NaN());
    counts.push_back(double(n));
    double zt = 0;
    for (std::size_t k = 0; k < top; ++k) zt += z_sorted[k];
    tops.push_back(zt / double(top));
    vtk.maybe_write(s, output_seconds);
    progress.update(s.steps(), double(s.time()),
                    fmt::format("w_band {:+.4f} m/s  {} in band  PPE {} it  DEM {}", ws.back(), n,
                                s.fluid().last_ppe().iterations, s.last_substeps()));
  };
  examples::keep_on_failure([&] { solver.run_until(T(o.settle_time + o.end_time), after_step); }, write_series);
  progress.finish();
  const auto run = clock.span(solver);

  // window mean, and its drift: the change between the window's halves relative to the mean (a deposit
  // rising into the band, or an unsteady suspension, shows as a large drift)
  double n_sum = 0, n_min = std::numeric_limits<double>::infinity();
  std::vector<double> w_window;
  for (std::size_t k = 0; k < ts.size(); ++k)
    if (ts[k] >= o.window_start && counts[k] > 0) {
      w_window.push_back(-ws[k]);
      n_sum += counts[k];
      n_min = std::min(n_min, counts[k]);
    }
  const std::size_t samples = w_window.size(), half = samples / 2;
  const auto mean_of = [&](std::size_t a, std::size_t b) {
    double m = 0;
    for (std::size_t k = a; k < b; ++k) m += w_window[k];
    return b > a ? m / double(b - a) : std::numeric_limits<double>::quiet_NaN();
  };
  const double w_mean = mean_of(0, samples);
  const double drift = samples >= 2 ? (mean_of(half, samples) - mean_of(0, half)) / w_mean : std::numeric_limits<double>::quiet_NaN();
  const double n_rowe = coupling::rowe_exponent(std::abs(w_ref) * o.d / o.nu);
  const double w_rz = coupling::richardson_zaki(std::abs(w_ref), o.concentration, n_rowe);
  write_series();
  auto sum = examples::coupled_summary("hindered_settling", solver, run, output_seconds);
  sum.metric("settling_velocity", w_mean)
      .metric("reference_single", std::abs(w_ref))
      .metric("rowe_exponent", n_rowe)
      .metric("richardson_zaki_velocity", w_rz)
      .metric("settling_over_single", w_mean / std::abs(w_ref))
      .metric("settling_over_richardson_zaki", w_mean / w_rz)
      .metric("band_grains_mean", samples ? n_sum / double(samples) : 0.0)
      .metric("band_grains_min", samples ? n_min : 0.0)
      .metric("window_samples", double(samples))
      .metric("settling_drift", drift);
  sum.parameter("concentration", o.concentration).parameter("s", o.s).parameter("d", o.d)
      .parameter("l0_over_d", o.l0 / o.d).parameter("width", width).parameter("depth", depth)
      .parameter("band_lo", band_lo).parameter("band_hi", band_hi).parameter("window_start", o.window_start)
      .parameter("end_time", o.end_time).parameter("settle_time", o.settle_time).parameter("fluid_variant", o.variant)
      .parameter("seed", double(o.seed));
  std::printf("hindered settling c = %.3g (%zu grains): w = %.4f m/s, single-grain reference %.4f, Richardson-Zaki "
              "(n = %.2f) %.4f, w / w_RZ = %.3f, drift %+.1f %%, band grains min %.0f\n",
              o.concentration, grains.size(), w_mean, std::abs(w_ref), n_rowe, w_rz, w_mean / w_rz, 100 * drift,
              samples ? n_min : 0.0);
  io::finish_run(sum, o.out);
}

int main_impl(int argc, char** argv) {
  Options o;
  io::CommandLine cli("hindered_settling", "a suspension settling in still water against Richardson & Zaki");
  cli.add("--out", o.out, "output directory");
  cli.add("--concentration", o.concentration, "grain volume concentration c of the suspension").greater_than(0.0).at_most(0.5);
  cli.add("--s", o.s, "grain specific density rho_s / rho_l").greater_than(1.0).at_most(20.0);
  cli.add("--d", o.d, "grain diameter [m]").greater_than(0.0).at_most(0.1);
  cli.add("--l0", o.l0, "fluid particle spacing [m]").greater_than(0.0).at_most(0.1);
  cli.add("--width", o.width_d, "column width (periodic in x and y) in grain diameters").at_least(4.0).at_most(200.0);
  cli.add("--depth", o.depth_d, "water depth in grain diameters").at_least(20.0).at_most(1000.0);
  cli.add("--band-lo", o.band_lo_d, "lower edge of the measuring band, diameters above the floor").at_least(0.0);
  cli.add("--band-hi", o.band_hi_d, "upper edge of the measuring band, diameters above the floor").greater_than(0.0);
  cli.add("--window-start", o.window_start, "start of the measuring window after the release [s]").at_least(0.0);
  cli.add("--end-time", o.end_time, "simulated time after the release [s]").greater_than(0.0).at_most(100.0);
  cli.add("--settle-time", o.settle_time, "the water alone relaxes from its lattice this long first [s]").at_least(0.0).at_most(100.0);
  cli.add("--nu", o.nu, "kinematic viscosity of the water [m2/s]").greater_than(0.0).at_most(1.0);
  cli.add("--stiffness", o.stiffness, "grain contact stiffness [N/m]").greater_than(0.0).at_most(1e9);
  cli.add("--seed", o.seed, "seed of the lattice jitter").range(0, 1 << 30);
  examples::add_coupling_flags(cli, o.coupling);
  cli.add("--variant", o.variant, "fluid scheme").one_of({"standard", "hl-hs-ecs", "hl-hs-ecs-ds", "enhanced"});
  cli.add("--threads", o.threads, "OpenMP threads (0: OMP_NUM_THREADS or all cores)").range(0, 1024);
  cli.add("--vtk", o.vtk, "write VTK (<out>/fluid.pvd, <out>/grains.pvd)");
  cli.add("--vtk-every", o.vtk_every, "simulated time between VTK frames [s]").greater_than(0.0);
  cli.add("--quiet", o.quiet, "no progress line");
  if (cli.parse(argc, argv) == io::ParseResult::help) return 0;
  if (!(o.band_hi_d > o.band_lo_d && o.band_hi_d <= o.depth_d - 4))
    throw InvalidParameter("--band-hi", fmt::format("{}", o.band_hi_d),
                           fmt::format("in (--band-lo = {}, --depth - 4 = {}]", o.band_lo_d, o.depth_d - 4));
  if (!(o.window_start < o.end_time))
    throw InvalidParameter("--window-start", fmt::format("{}", o.window_start), fmt::format("< --end-time = {}", o.end_time));
  if (o.width_d * o.d < 4 * o.l0)
    throw InvalidParameter("--width", fmt::format("{}", o.width_d), fmt::format(">= 4 l0 / d = {}", 4 * o.l0 / o.d));
  parallel::set_threads(o.threads);
  std::filesystem::create_directories(o.out);
  examples::dispatch_coupled_fluid(o.variant, [&]<class Fluid>() { run<Fluid>(o); });
  return 0;
}
}  // namespace

int main(int argc, char** argv) { return io::run_main(argc, argv, main_impl); }
