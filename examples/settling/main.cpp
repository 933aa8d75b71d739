// One grain released in still water in a 3D tank: the first check of a fluid-grain coupling. A grain
// heavier than water must reach a terminal velocity (Ferguson & Church 2004 give ~0.23 m/s for d = 3.5 mm,
// s = 1.54); a neutrally buoyant one (s = 1) must stay where it is.
//   settling --out out/settling [--s 1.54] [--d 0.0035] [--l0 0.0035] [--end-time 0.6] [--settle-time 1] [--vtk]
// The water first relaxes alone for --settle-time seconds: an MPS fluid started on a cubic lattice
// rearranges for about a second (its lower layers slide into a denser packing and the column sinks by
// about l0; ECS, eq. 11, restores no static density error), and a grain released into it would be carried
// down with it (docs/results/sheetflow.md, "Neutral buoyancy"). The grain is released at t = settle-time;
// --end-time is the time after the release, and trajectory.csv's t counts from the release.
// Metrics (summary.json): terminal_velocity (mean downward speed over 40-80 % of the fall height, or, when
// the grain does not fall, the largest speed), reference_velocity, terminal_velocity_rel_error,
// terminal_drift_rel (the change of the speed between the two halves of that window: small when settled),
// max_displacement_d (largest displacement / d after the release, the neutral-buoyancy check),
// max_displacement_from_fluid_d (the same relative to the mean displacement of the fluid particles that
// started within 1.5 d of the release point: what the water around the grain did; NaN after a restart
// past the release),
// fluid_rms_speed_at_release (how still the water was). Also trajectory.csv.
#include "common/coupled_case.hpp"
#include "common/keep_on_failure.hpp"

#include <demps/diagnostics/tracer_cloud.hpp>
#include <demps/io/cli.hpp>
#include <demps/io/csv_writer.hpp>
#include <demps/io/run_main.hpp>
#include <demps/scene/tank.hpp>

#include <cmath>
#include <limits>
#include <optional>

using namespace demps;

namespace {
struct Options {
  std::string out = "out/settling", variant = "enhanced", rotation = "free";
  examples::CouplingFlags coupling;
  double s = 1.54, d = 0.0035, l0 = 0.0035, end_time = 0.6, settle_time = 1.0, width_d = 10, depth_d = 40, release_d = 6;
  double nu = 1e-6, stiffness = 1e3, vtk_every = 0.02;
  int threads = 0;
  bool vtk = false, quiet = false;
  examples::CheckpointFlags checkpoint;
};

template <class Fluid, class Rotation>
void run(const Options& o) {
  using T = double;
  using V = Vec<3, T>;
  using Grains = dem::Grains<3, T, dem::LinearSpringDashpot<dem::ConstantFriction>, Rotation, dem::FluidForcing>;
  using Solver = Coupled<Fluid, Grains, coupling::VolumeFraction>;
  const T g = 9.81, rho_l = 1000, width = o.width_d * o.d, depth = o.depth_d * o.d;

  const T w_ref = coupling::FergusonChurch<T>{}(o.d, o.s, o.nu, g);
  const auto fp = examples::still_water_params<Fluid>(o.l0, o.nu, g, w_ref);
  scene::TankSpec<3, T> tank;
  tank.hi = V(width, width, depth);
  tank.l0 = o.l0;
  tank.re = o.l0 * fp.re_over_l0;
  tank.headroom = T(0.25) * depth;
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

  const V release(width / 2, width / 2, depth - o.release_d * o.d);
  for (int a = 0; a < 3; ++a) {  // the tank's inner faces
    V n = V::Zero();
    n[a] = 1;
    grains.add_plane(dem::Plane<3, T>(V::Zero(), n));
    if (a < 2) grains.add_plane(dem::Plane<3, T>(tank.hi, -n));
  }

  // with --restart the state (scene included, the grain once released) comes from the checkpoint; the
  // trajectory starts there
  examples::Checkpointer checkpoints(o.checkpoint);
  const bool restarted = examples::restart_if_asked(o.checkpoint, solver);
  double fluid_rms_at_release = std::numeric_limits<double>::quiet_NaN();
  // the fluid particles that started within 1.5 d of the release point (unknown after a restart past it)
  std::optional<diagnostics::TracerCloud<3, T>> cloud;
  const auto release_if_due = [&](const Solver& s) {
    if (grains.size() > 0 || s.time() < T(o.settle_time) * (T(1) - T(1e-12))) return;
    grains.add(release, o.d / 2, o.s * rho_l);
    cloud.emplace(s.fluid().particles(), s.fluid().box(), release, T(1.5) * o.d);
    const auto& fs = s.fluid().particles();
    const auto& u = fs.template get<field::Velocity>();
    const auto& kind = fs.template get<mps::field::Kind>();
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < u.size(); ++i)
      if (kind[i] == std::uint8_t(mps::ParticleKind::Fluid)) sum += u[i].squaredNorm(), ++n;
    fluid_rms_at_release = std::sqrt(sum / double(std::max<std::size_t>(n, 1)));
  };
  examples::CoupledVtk vtk(o.vtk, o.out, o.vtk_every);
  if (restarted) vtk.resume_before(double(solver.time()));
  io::ProgressOptions po;
  po.end_time = o.settle_time + o.end_time;
  po.quiet = o.quiet;
  io::ProgressLine progress(po);
  std::vector<double> ts, zs, ws;
  double output_seconds = 0, max_disp = 0, max_disp_from_fluid = 0;
  const examples::RunClock clock(solver);
  if (!restarted) solver.fluid().initialize();
  release_if_due(solver);
  vtk.maybe_write(solver, output_seconds);
  auto write_trajectory = [&] {
    ScopedTimer t(output_seconds);
    io::CsvTable::from_columns({"t", "z", "w"}, ts, zs, ws).write(std::filesystem::path(o.out) / "trajectory.csv");
  };
  auto after_step = [&](const Solver& s) {
    checkpoints.after_step(s, output_seconds);
    release_if_due(s);
    if (grains.size() == 0) {
      vtk.maybe_write(s, output_seconds);
      progress.update(s.steps(), double(s.time()),
                      fmt::format("water settling  PPE {} it", s.fluid().last_ppe().iterations));
      return;
    }
    const auto& gs = s.grains().storage();
    const V x = gs.template get<dem::field::Position>()[0], v = gs.template get<dem::field::Velocity>()[0];
    ts.push_back(double(s.time()) - o.settle_time);
    zs.push_back(x[2]);
    ws.push_back(v[2]);
    const V moved = s.grains().box().minimum_image(V(x - release));
    max_disp = std::max(max_disp, double(moved.norm()));
    if (cloud)
      max_disp_from_fluid = std::max(max_disp_from_fluid, double((moved - cloud->displacement(s.fluid().particles())).norm()));
    vtk.maybe_write(s, output_seconds);
    progress.update(s.steps(), double(s.time()),
                    fmt::format("z {:.4f} m  w {:+.4f} m/s  PPE {} it  DEM {}", x[2], v[2],
                                s.fluid().last_ppe().iterations, s.last_substeps()));
  };
  examples::keep_on_failure([&] { solver.run_until(T(o.settle_time + o.end_time), after_step); }, write_trajectory);
  checkpoints.finish(solver, output_seconds);
  progress.finish();
  const auto run = clock.span(solver);

  // the settled speed: mean over 40-80 % of the fall from the release height to one diameter above the floor
  const auto settled = coupling::settled_speed<double>(zs, ws, release[2], o.d);
  const double terminal = settled.speed, drift = settled.drift;
  write_trajectory();
  auto sum = examples::coupled_summary("settling", solver, run, output_seconds);
  sum.metric("terminal_velocity", terminal)
      .metric("reference_velocity", std::abs(w_ref))
      .metric("terminal_velocity_rel_error", w_ref != 0 ? terminal / std::abs(w_ref) - 1 : terminal)
      .metric("terminal_drift_rel", drift)
      .metric("window_samples", double(settled.samples))
      .metric("max_displacement_d", max_disp / o.d)
      .metric("max_displacement_from_fluid_d",
              cloud ? max_disp_from_fluid / o.d : std::numeric_limits<double>::quiet_NaN())
      .metric("fluid_rms_speed_at_release", fluid_rms_at_release);
  sum.parameter("s", o.s).parameter("d", o.d).parameter("l0_over_d", o.l0 / o.d).parameter("nu", o.nu)
      .parameter("width", width).parameter("depth", depth).parameter("rotation", o.rotation)
      .parameter("fluid_variant", o.variant).parameter("end_time", o.end_time)
      .parameter("settle_time", o.settle_time);
  std::printf("settling s = %.3g, d = %.3g m, l0/d = %.3g: terminal velocity %.4f m/s (reference %.4f, %+.1f %%), "
              "drift %+.1f %%, max displacement %.3g d\n",
              o.s, o.d, o.l0 / o.d, terminal, std::abs(w_ref), 100 * (w_ref != 0 ? terminal / std::abs(w_ref) - 1 : 0),
              100 * drift, max_disp / o.d);
  io::finish_run(sum, o.out);
}

int main_impl(int argc, char** argv) {
  Options o;
  io::CommandLine cli("settling", "one grain settling in still water: terminal velocity against Ferguson & Church");
  cli.add("--out", o.out, "output directory");
  examples::add_coupling_flags(cli, o.coupling);
  cli.add("--s", o.s, "grain specific density rho_s / rho_l").greater_than(0.0).at_most(20.0);
  cli.add("--d", o.d, "grain diameter [m]").greater_than(0.0).at_most(0.1);
  cli.add("--l0", o.l0, "fluid particle spacing [m]").greater_than(0.0).at_most(0.1);
  cli.add("--end-time", o.end_time, "simulated time after the release [s]").greater_than(0.0).at_most(100.0);
  cli.add("--settle-time", o.settle_time, "the water alone relaxes from its lattice this long before the release [s]")
      .at_least(0.0).at_most(100.0);
  cli.add("--width", o.width_d, "tank width in grain diameters").at_least(4.0).at_most(200.0);
  cli.add("--depth", o.depth_d, "water depth in grain diameters").at_least(8.0).at_most(1000.0);
  cli.add("--release", o.release_d, "release depth below the surface in grain diameters").at_least(1.0).at_most(100.0);
  cli.add("--nu", o.nu, "kinematic viscosity of the water [m2/s]").greater_than(0.0).at_most(1.0);
  cli.add("--stiffness", o.stiffness, "grain contact stiffness [N/m]").greater_than(0.0).at_most(1e9);
  cli.add("--variant", o.variant, "fluid scheme").one_of({"standard", "hl-hs-ecs", "hl-hs-ecs-ds", "enhanced"});
  cli.add("--rotation", o.rotation, "grain rotation").one_of({"free", "locked"});
  cli.add("--threads", o.threads, "OpenMP threads (0: OMP_NUM_THREADS or all cores)").range(0, 1024);
  cli.add("--vtk", o.vtk, "write VTK (<out>/fluid.pvd, <out>/grains.pvd)");
  cli.add("--vtk-every", o.vtk_every, "simulated time between VTK frames [s]").greater_than(0.0);
  cli.add("--quiet", o.quiet, "no progress line");
  examples::add_checkpoint_flags(cli, o.checkpoint);
  if (cli.parse(argc, argv) == io::ParseResult::help) return 0;
  examples::validate(o.checkpoint);
  if (o.release_d >= o.depth_d - 2)
    throw InvalidParameter("--release", fmt::format("{}", o.release_d), fmt::format("< --depth - 2 = {}", o.depth_d - 2));
  if (o.width_d * o.d < 4 * o.l0)
    throw InvalidParameter("--width", fmt::format("{}", o.width_d), fmt::format(">= 4 l0 / d = {}", 4 * o.l0 / o.d));
  parallel::set_threads(o.threads);
  std::filesystem::create_directories(o.out);
  examples::dispatch_coupled_fluid(o.variant, [&]<class Fluid>() {
    if (o.rotation == "free") run<Fluid, dem::FreeRotation>(o);
    else run<Fluid, dem::LockedRotation>(o);
  });
  return 0;
}
}  // namespace

int main(int argc, char** argv) { return io::run_main(argc, argv, main_impl); }
