// A laminar film starting from rest on an incline: the fluid solver against a closed form (mps/film_flow.hpp).
// A layer of depth H on a floor of wall particles, periodic along the slope (x) and, in 3D, across it (y),
// free surface on top, gravity tilted by the slope: g (sin theta, [0,] -cos theta). Everything the sheetflow's
// liquid uses except the grains (and, unless --side-walls, the side walls): viscosity, a no-slip floor, the free surface, periodic
// axes, tilted gravity; and the time step the Courant number sets, so a step study isolates the fluid.
//   film_flow --out out/film_flow [--dim 2|3] [--l0 0.0035] [--depth 0.035] [--nu 5e-5] [--slope 0.143]
//             [--courant 0.2] [--variant enhanced] [--wall-velocity zero|extrapolated]
// The defaults give a steady surface velocity of 0.30 m/s (the sheetflow's upper water), Re = <u> H / nu = 140,
// a viscous time H^2 / nu = 24.5 s and an end time of two of them (the depth mean within 0.7 % of steady).
// Floor: the no-slip plane is the wall's face z = 0, half a spacing below the first fluid row; the depth is
// the fluid's volume per unit area, H = rows x l0 (docs/results/mps.md, "Film flow").
// Metrics (summary.json), over the last quarter of the run, against the closed form at the same times:
// mean_velocity_over_exact (the fluid's mean u over the exact depth mean), mean_velocity_rel_error,
// profile_rel_error (RMS over the rows of the row-mean u minus the exact, over the steady surface velocity
// U/2, or with side walls the duct's top speed), surface_velocity_over_exact (the top row),
// transient_mean_error_max (the largest |<u> - <u>_exact| over the steady mean over the whole run), dt_mean (the mean step in the window) and steady_fraction (the exact depth
// mean at the end over its steady value). --side-walls (3D) adds no-slip walls at y = 0 and y = width: the
// reference is then the steady open duct (mps::GravityDuct; compare after several decay times, reported as
// steady_fraction = 1 - exp(-end / decay time)), and transient_mean_error_max measures against it too.
// Files: mean_velocity.csv (t, u_mean, u_mean_exact, dt) and profiles.csv (z, u_mean, u_exact, u_steady, samples; time means over the window).
#include "common/mps_case.hpp"

#include <demps/io/csv_writer.hpp>
#include <demps/io/run_main.hpp>
#include <demps/mps/film_flow.hpp>
#include <demps/scene/lattice_fill.hpp>

#include <cmath>
#include <numbers>

using namespace demps;

namespace {
struct Case {
  examples::MpsFlags f;
  double depth = 0.035, length = 0.07, width = 0.028;  // width: 3D only
  double nu = 5e-5, slope_deg = 0.143, courant = 0, g = 9.81;
  double sample_every = 0.01;
  bool side_walls = false;  // 3D: walls at y = 0 and y = width; the steady duct (mps::GravityDuct) is the reference
};

template <class Fluid>
void run(const Case& c) {
  using T = typename Fluid::scalar;
  constexpr int D = Fluid::dim;
  using V = Vec<D, T>;
  const T l0 = T(c.f.l0);
  const double theta = c.slope_deg * std::numbers::pi / 180;
  const long rows = scene::cells_in(T(c.depth), l0);
  const double H = double(rows) * double(l0);
  const mps::GravityFilm<double> film(H, c.g * std::sin(theta), c.nu);
  const double U = film.velocity_scale();
  const double W = double(scene::cells_in(T(c.width), l0)) * double(l0);
  const mps::GravityDuct<double> duct(H, W, c.g * std::sin(theta), c.nu);
  // the reference at a particle: the film's start-up, or with side walls the steady duct
  auto exact = [&](double y, double z, double t) { return c.side_walls ? duct.velocity(y, z) : film.velocity(z, t); };
  // the reference's steady top speed and mean: the scales of the errors and of the default step bound
  const double u_top = c.side_walls ? duct.velocity(W / 2, H) : U / 2;
  const double u_mean_steady = c.side_walls ? duct.mean_velocity() : U / 3;

  // dt_max: the Courant step at Courant 0.5 of the steady top speed, so that in the developed film the
  // Courant number (or the viscous limit) sets the step, not the bound
  examples::MpsFlags f = c.f;
  if (f.dt_max == 0) f.dt_max = 0.5 * double(l0) / u_top;
  auto p = examples::gravity_case_params<Fluid>(f, c.g, u_top);
  p.gravity.setZero();
  p.gravity[0] = T(c.g * std::sin(theta));
  p.gravity[D - 1] = T(-c.g * std::cos(theta));
  p.viscosity = T(c.nu) * p.density;
  p.courant = T(c.courant);
  examples::validate_as_flags<Fluid>(p, {{"courant", "--courant"}});

  V size = V::Constant(T(W));
  size[0] = T(double(scene::cells_in(T(c.length), l0)) * double(l0));
  size[D - 1] = T(H);
  auto tank = examples::open_tank<Fluid>(size, p, T(H));  // the headroom is room for the surface's ripples
  for (int a = 0; a + 1 < D; ++a) tank.periodic[std::size_t(a)] = !(a == 1 && c.side_walls);
  Fluid fluid(tank.domain(), p);
  scene::build_tank_walls(tank, [&](const V& x, mps::ParticleKind k) { fluid.add(x, k); });
  scene::build_fluid_block(tank.lo, size, l0, [&](const V& x) { fluid.add(x, mps::ParticleKind::Fluid); });

  const double window_start = 0.75 * c.f.end_time;
  std::vector<double> t_series, mean_series, exact_series, dt_series;
  std::vector<double> row_sum(std::size_t(rows), 0.0), row_exact(std::size_t(rows), 0.0);
  std::vector<std::int64_t> row_samples(std::size_t(rows), 0);
  double next_sample = 0, window_mean = 0, window_exact = 0, window_dt = 0, transient_max = 0, output_seconds = 0;
  std::size_t window_samples = 0;
  auto write_series = [&] {
    io::CsvTable::from_columns({"t", "u_mean", "u_mean_exact", "dt"}, t_series, mean_series, exact_series, dt_series)
        .write(std::filesystem::path(c.f.out) / "mean_velocity.csv");
  };
  const auto run = examples::run_fluid(fluid, f, output_seconds, [&](const Fluid& fl) {
    const double t = double(fl.time());
    if (t < next_sample - 1e-12) return;
    next_sample += c.sample_every;
    const auto& x = fl.particles().template get<field::Position>();
    const auto& u = fl.particles().template get<field::Velocity>();
    const auto& kind = fl.particles().template get<mps::field::Kind>();
    const bool in_window = t >= window_start;
    double sum = 0, sum_exact = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (kind[i] != std::uint8_t(mps::ParticleKind::Fluid)) continue;
      const double z = double(x[i][D - 1]), ui = double(u[i][0]), ue = exact(D == 3 ? double(x[i][1]) : 0.0, z, t);
      sum += ui;
      sum_exact += ue;
      ++n;
      if (in_window && z >= 0) {
        const auto r = std::size_t(std::min<long>(long(z / double(l0)), rows - 1));  // ripples above H: top row
        row_sum[r] += ui;
        row_exact[r] += ue;
        ++row_samples[r];
      }
    }
    const double mean = sum / double(std::max<std::size_t>(n, 1)), mean_exact = sum_exact / double(std::max<std::size_t>(n, 1));
    t_series.push_back(t);
    mean_series.push_back(mean);
    exact_series.push_back(mean_exact);
    dt_series.push_back(double(fl.last_dt()));
    transient_max = std::max(transient_max, std::abs(mean - mean_exact) / u_mean_steady);
    if (in_window) {
      window_mean += mean;
      window_exact += mean_exact;
      window_dt += double(fl.last_dt());
      ++window_samples;
    }
  }, write_series);
  if (window_samples == 0)
    throw std::runtime_error("film_flow: no sample in the last quarter of the run (raise --end-time or lower --sample-every)");

  std::vector<double> z_rows, u_rows, exact_rows, steady_rows, samples_rows;
  double profile_sq = 0;
  for (long r = 0; r < rows; ++r) {
    const auto k = std::size_t(r);
    const double zc = (double(r) + 0.5) * double(l0), ns = double(std::max<std::int64_t>(row_samples[k], 1));
    z_rows.push_back(zc);
    u_rows.push_back(row_sum[k] / ns);
    exact_rows.push_back(row_exact[k] / ns);
    steady_rows.push_back(U * (zc / H - zc * zc / (2 * H * H)));
    samples_rows.push_back(double(row_samples[k]));
    profile_sq += (u_rows.back() - exact_rows.back()) * (u_rows.back() - exact_rows.back());
  }
  {
    ScopedTimer t(output_seconds);
    write_series();
    io::CsvTable::from_columns({"z", "u_mean", "u_exact", "u_steady", "samples"}, z_rows, u_rows, exact_rows, steady_rows,
                               samples_rows)
        .write(std::filesystem::path(c.f.out) / "profiles.csv");
  }
  const double ratio = window_mean / window_exact;
  auto s = examples::mps_summary("film_flow", fluid, f, run, output_seconds);
  s.metric("mean_velocity_over_exact", ratio)
      .metric("mean_velocity_rel_error", std::abs(ratio - 1))
      .metric("profile_rel_error", std::sqrt(profile_sq / double(rows)) / u_top)
      .metric("surface_velocity_over_exact", u_rows.back() / exact_rows.back())
      .metric("transient_mean_error_max", transient_max)
      .metric("dt_mean", window_dt / double(window_samples))
      .metric("steady_fraction", c.side_walls ? 1 - std::exp(-c.f.end_time / duct.decay_time())  // the slowest mode's share
                                              : film.mean_velocity(c.f.end_time) / (U / 3))
      .metric("mean_velocity", window_mean / double(window_samples))
      .metric("mean_velocity_exact", window_exact / double(window_samples));
  s.parameter("depth", H).parameter("length", double(size[0])).parameter("width", D == 3 ? double(size[1]) : 0.0)
      .parameter("nu", c.nu).parameter("slope_deg", c.slope_deg).parameter("reynolds", u_mean_steady * H / c.nu)
      .parameter("viscous_time", film.viscous_time()).parameter("side_walls", c.side_walls)
      .parameter("reference", std::string(c.side_walls ? "steady duct" : "film start-up"));
  std::printf("film_flow %s %dD: <u> %.4f m/s, exact %.4f (ratio %.4f), profile error %.4f of the top speed, dt %.3e s (%ld steps)\n",
              Fluid::variant().c_str(), D, window_mean / double(window_samples), window_exact / double(window_samples),
              ratio, std::sqrt(profile_sq / double(rows)) / u_top, window_dt / double(window_samples), fluid.steps());
  io::finish_run(s, c.f.out);
}
}  // namespace

int main(int argc, char** argv) {
  return io::run_main(argc, argv, [](int ac, char** av) {
    Case c;
    c.f.out = "out/film_flow";
    c.f.l0 = 0.0035;
    c.f.end_time = 49;
    io::CommandLine cli("film_flow", "a laminar film starting from rest on an incline, against the closed form");
    examples::add_mps_flags(cli, c.f);
    cli.add("--depth", c.depth, "film depth H [m] (rounded to whole rows of l0)").greater_than(0.0).at_most(10.0);
    cli.add("--length", c.length, "periodic length along the slope [m]").greater_than(0.0).at_most(100.0);
    cli.add("--width", c.width, "width across the slope [m] (3D; periodic unless --side-walls)").greater_than(0.0).at_most(100.0);
    cli.add("--nu", c.nu, "kinematic viscosity [m^2/s]").greater_than(0.0).at_most(10.0);
    cli.add("--slope", c.slope_deg, "slope of the floor [deg]").greater_than(0.0).less_than(90.0);
    cli.add("--courant", c.courant, "the fluid's Courant number alpha_dt (0: the variant's default)").at_least(0.0).at_most(1.0);
    cli.add("--side-walls", c.side_walls, "3D: no-slip walls at y = 0 and y = width (reference: the steady duct)");
    cli.add("--sample-every", c.sample_every, "simulated time between samples of the velocity [s]").greater_than(0.0);
    if (cli.parse(ac, av) == io::ParseResult::help) return 0;
    const double re = 3.1 * c.f.l0;  // the widest kernel of any variant: a periodic axis must hold two supports
    if (c.length < 2 * re + c.f.l0)
      throw InvalidParameter("--length", fmt::format("{}", c.length), fmt::format(">= 2 re + l0 = {}", 2 * re + c.f.l0));
    if (c.f.dim == 3 && c.width < 2 * re + c.f.l0)
      throw InvalidParameter("--width", fmt::format("{}", c.width), fmt::format(">= 2 re + l0 = {}", 2 * re + c.f.l0));
    if (c.depth < 4 * c.f.l0)
      throw InvalidParameter("--depth", fmt::format("{}", c.depth), fmt::format(">= 4 l0 = {}", 4 * c.f.l0));
    if (c.side_walls && c.f.dim != 3) throw InvalidParameter("--side-walls", "set", "--dim 3 (the walls bound y)");
    examples::validate(c.f);
    parallel::set_threads(c.f.threads);
    std::filesystem::create_directories(c.f.out);
    examples::dispatch_fluid(c.f, [&]<class Fluid>() { run<Fluid>(c); });
    return 0;
  });
}
