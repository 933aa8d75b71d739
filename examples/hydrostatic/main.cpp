// A tank of water at rest: the first check of any incompressible particle solver. The pressure under the
// water must settle at rho g H with little noise, and the particles must not drift.
//   hydrostatic --out out/hydrostatic [--dim 2|3] [--l0 0.012] [--variant enhanced] [--vtk]
// Metrics (summary.json): bottom_pressure_rel_error (time mean over the second half of the run, at the wall
// particle under the middle of the tank, against rho g H), pressure_noise_rel (its standard deviation /
// rho g H), face_pressure_over_rho_g_H and face_pressure_noise_rel (the same for the fluid's pressure
// extrapolated to the middle of the bottom face, mps/face_probe.hpp: a sensor in the face), max_drift_l0
// (largest fluid displacement / l0), fluid_rms_speed (root-mean-square fluid speed, time mean over the
// second half; water at rest should have none) and fluid_rms_speed_final.
// --periodic-sides makes the horizontal axes periodic (a layer of water on a floor, no side walls): what
// the side walls add to the noise. Also probes.csv: t, p_bottom/(rho g H), u_rms, p_face/(rho g H).
// The interior pressure line (mps/hydrostatic_line.hpp, second half, middle half of the width, rows off the
// bottom and below the top two): interior_gradient_over_rho_g, interior_bottom_face_pressure_over_rho_g_H
// (the line at z = 0 against the water's weight), surface_offset_l0 (where the line reaches p = 0, above
// the mean top-row height surface_particle_height_l0) and probe_below_interior_line_l0 (the line at the
// probe's height minus the probe, in rho g l0).
//
// Reference pressure: the Dirichlet condition p = 0 sits at the centres of the top fluid row, H - l0/2 for
// a column of H/l0 rows, and the probe (first wall row) sits l0/2 below the bottom face, so the exact
// discrete reference there is rho g H.
#include "common/mps_case.hpp"

#include <demps/io/csv_writer.hpp>
#include <demps/io/run_main.hpp>
#include <demps/mps/face_probe.hpp>
#include <demps/mps/hydrostatic_line.hpp>
#include <demps/mps/rest_imbalance.hpp>
#include <demps/scene/tank.hpp>

#include <cmath>
#include <numeric>
#include <optional>

using namespace demps;

namespace {
struct Case {
  examples::MpsFlags f;
  double width = 0.48, depth = 0.48, g = 9.81;
  bool periodic_sides = false;
  double rest_imbalance_at = 0;  ///< 0: off
};

template <class Fluid>
void run(const Case& c) {
  using T = typename Fluid::scalar;
  constexpr int D = Fluid::dim;
  using V = Vec<D, T>;
  const T l0 = T(c.f.l0);
  // With the fluid at rest the Courant limit does not bind; the default bound is the Courant step of the
  // free-fall speed over the depth, sqrt(2 g H).
  const auto p = examples::gravity_case_params<Fluid>(c.f, c.g, std::sqrt(2.0 * c.g * c.depth));
  V size = V::Constant(T(c.width));
  size[D - 1] = T(1.25 * c.depth);
  auto tank = examples::open_tank<Fluid>(size, p, T(c.depth));
  for (int a = 0; a + 1 < D; ++a) tank.periodic[std::size_t(a)] = c.periodic_sides;
  Fluid fluid(tank.domain(), p);
  scene::build_tank_walls(tank, [&](const V& x, mps::ParticleKind k) { fluid.add(x, k); });
  V top = tank.hi;
  top[D - 1] = T(c.depth);
  scene::build_fluid_block(tank.lo, top, l0, [&](const V& x) { fluid.add(x, mps::ParticleKind::Fluid); });
  const double H = double(scene::cells_in(T(c.depth), l0)) * double(l0);
  const double rho_g_h = double(p.density) * c.g * H;

  // The probe: the wall particle closest to the middle of the bottom.
  V centre = V::Constant(T(c.width / 2));
  centre[D - 1] = -l0 / 2;
  const std::int64_t probe_id = mps::nearest_wall_id(fluid, centre);
  // The face sensor: the fluid's pressure extrapolated to the middle of the bottom face z = 0, where the water's
  // weight is rho g H, from the fluid particles within the kernel radius re (mps/face_probe.hpp).
  V face_point = centre;
  face_point[D - 1] = 0;
  const mps::FacePressureProbe<D, T> face(face_point, p.re_over_l0 * l0);
  const auto& x0 = fluid.particles().template get<field::Position>();
  std::vector<V> start(x0.size());
  for (std::size_t i = 0; i < x0.size(); ++i) start[std::size_t(fluid.particles().template get<field::Id>()[i])] = x0[i];

  auto line = mps::HydrostaticLine<D, T>::tank_interior(tank.lo, tank.hi, l0);  // its last axis is ignored
  std::vector<double> t_series, p_series, u_series, face_series;
  double max_drift = 0, output_seconds = 0;
  std::optional<mps::RestImbalance<T>> imbalance;
  auto write_series = [&] {
    io::CsvTable::from_columns({"t", "p_bottom_over_rho_g_H", "u_rms", "p_face_over_rho_g_H"}, t_series, p_series,
                               u_series, face_series)
        .write(std::filesystem::path(c.f.out) / "probes.csv");
  };
  const auto run = examples::run_fluid(fluid, c.f, output_seconds, [&](const Fluid& fl) {
    if (double(fl.time()) >= c.f.end_time / 2) line.sample(fl);
    if (c.rest_imbalance_at > 0 && !imbalance && double(fl.time()) >= c.rest_imbalance_at) imbalance = mps::rest_imbalance(fl);
    const auto& id = fl.particles().template get<field::Id>();
    const auto& pr = fl.particles().template get<field::Pressure>();
    const auto& x = fl.particles().template get<field::Position>();
    const auto& kind = fl.particles().template get<mps::field::Kind>();
    const auto& u = fl.particles().template get<field::Velocity>();
    double u2 = 0;
    std::size_t nf = 0;
    for (std::size_t i = 0; i < id.size(); ++i) {
      if (id[i] == probe_id) {
        t_series.push_back(double(fl.time()));
        p_series.push_back(double(pr[i]) / rho_g_h);
      }
      if (kind[i] == std::uint8_t(mps::ParticleKind::Fluid)) {
        max_drift = std::max(max_drift, double((x[i] - start[std::size_t(id[i])]).norm()) / double(l0));
        u2 += double(u[i].squaredNorm());
        ++nf;
      }
    }
    u_series.push_back(std::sqrt(u2 / double(std::max<std::size_t>(nf, 1))));
    face_series.push_back(face.read(fl) / rho_g_h);
  }, write_series);
  // time mean and standard deviation over the second half of the run
  auto second_half = [&](const std::vector<double>& series) {
    double sum = 0, sum2 = 0;
    std::size_t n = 0;
    for (std::size_t k = 0; k < t_series.size(); ++k)
      if (t_series[k] >= c.f.end_time / 2) {
        sum += series[k];
        ++n;
      }
    const double m = sum / double(std::max<std::size_t>(n, 1));
    for (std::size_t k = 0; k < t_series.size(); ++k)
      if (t_series[k] >= c.f.end_time / 2) sum2 += (series[k] - m) * (series[k] - m);
    return std::pair{m, std::sqrt(sum2 / double(std::max<std::size_t>(n, 1)))};
  };
  const auto [mean, noise] = second_half(p_series);
  const auto [face_mean, face_noise] = second_half(face_series);
  const double u_rms = second_half(u_series).first;
  {
    ScopedTimer t(output_seconds);
    write_series();
  }
  if (imbalance) {
    ScopedTimer t(output_seconds);
    std::vector<double> height, count, rms, along, fluctuation;
    for (const auto& layer : imbalance->layers) {
      height.push_back(double(layer.height));
      count.push_back(double(layer.count));
      rms.push_back(double(layer.rms));
      along.push_back(double(layer.mean_along_g));
      fluctuation.push_back(double(layer.fluctuation));
    }
    io::CsvTable::from_columns({"height_l0", "count", "rms_over_g", "mean_along_g_over_g", "fluctuation_over_g"}, height,
                               count, rms, along, fluctuation)
        .write(std::filesystem::path(c.f.out) / "rest_imbalance.csv");
  }
  auto s = examples::mps_summary("hydrostatic", fluid, c.f, run, output_seconds);
  if (imbalance) s.metric("rest_imbalance_rms_over_g", double(imbalance->rms));
  s.metric("bottom_pressure_rel_error", std::abs(mean - 1.0))
      .metric("bottom_pressure_over_rho_g_H", mean)
      .metric("pressure_noise_rel", noise)
      .metric("max_drift_l0", max_drift)
      .metric("fluid_rms_speed", u_rms)
      .metric("fluid_rms_speed_final", u_series.empty() ? 0.0 : u_series.back())
      .metric("face_pressure_over_rho_g_H", face_mean)
      .metric("face_pressure_noise_rel", face_noise);
  // Where the probe's bias comes from (docs/results/mps.md): the interior line against rho g, the weight of
  // the water at the bottom face z = 0, the top row, and the probe.
  const double rho_g = double(p.density) * c.g;
  s.metric("interior_gradient_over_rho_g", line.gradient() / rho_g)
      .metric("interior_bottom_face_pressure_over_rho_g_H", line.pressure_at(0.0) / rho_g_h)
      .metric("surface_offset_l0", (line.zero_height() - line.surface_particle_height()) / double(l0))
      .metric("surface_particle_height_l0", line.surface_particle_height() / double(l0))
      .metric("probe_below_interior_line_l0", (line.pressure_at(-double(l0) / 2) - mean * rho_g_h) / (rho_g * double(l0)));
  s.parameter("width", c.width).parameter("depth", c.depth).parameter("periodic_sides", c.periodic_sides);
  s.parameter("rest_imbalance_at", c.rest_imbalance_at);
  std::printf("hydrostatic %s %dD: p_bottom/(rho g H) = %.4f, noise %.4f, face %.4f, max drift %.3f l0, u_rms %.2e m/s (%ld steps)\n",
              Fluid::variant().c_str(), D, mean, noise, face_mean, max_drift, u_rms, fluid.steps());
  io::finish_run(s, c.f.out);
}
}  // namespace

int main(int argc, char** argv) {
  return io::run_main(argc, argv, [](int ac, char** av) {
    Case c;
    c.f.out = "out/hydrostatic";
    c.f.l0 = 0.012;
    c.f.end_time = 2.0;
    io::CommandLine cli("hydrostatic", "a tank of water at rest: bottom pressure, noise and drift");
    examples::add_mps_flags(cli, c.f);
    cli.add("--width", c.width, "tank width [m]").greater_than(0.0).at_most(100.0);
    cli.add("--depth", c.depth, "water depth [m]").greater_than(0.0).at_most(100.0);
    cli.add("--periodic-sides", c.periodic_sides, "horizontal axes periodic: no side walls");
    cli.add("--rest-imbalance-at", c.rest_imbalance_at,
            "at this time a copy of the fluid takes one step from rest: rest_imbalance.csv, |u|/(g dt) per layer (0: off)")
        .at_least(0.0)
        .at_most(10000.0);
    if (cli.parse(ac, av) == io::ParseResult::help) return 0;
    if (c.width < 4 * c.f.l0 || c.depth < 4 * c.f.l0)
      throw InvalidParameter("--width/--depth", fmt::format("{}/{}", c.width, c.depth), fmt::format(">= 4 l0 = {}", 4 * c.f.l0));
    examples::validate(c.f);
    if (c.rest_imbalance_at > c.f.end_time)
      throw InvalidParameter("--rest-imbalance-at", fmt::format("{}", c.rest_imbalance_at),
                             fmt::format("<= --end-time = {} (or 0: off)", c.f.end_time));
    parallel::set_threads(c.f.threads);
    std::filesystem::create_directories(c.f.out);
    examples::dispatch_fluid(c.f, [&]<class Fluid>() { run<Fluid>(c); });
    return 0;
  });
}
