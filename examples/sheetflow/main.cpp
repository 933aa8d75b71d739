// The paper's case: sheetflow in an inclined open channel, periodic in the flow direction, with side walls,
// a fixed rough floor, a bed of grains (d = 3.5 mm, s = 1.54, rotation locked, friction interpolated from
// tan 21 deg in the deposit to tan 14 deg in the sheet layer) and water to a free surface, solved with
// the DEM-MPS coupling (eqs. 1-23).
//   sheetflow --out out/sheetflow [--slope 5] [--end-time 8] [--paper-scale] [--vtk]
// Outputs: timeseries.csv (Fig. 2: cross-section mean grain velocity, mean fluid velocity), profiles.csv
// (grain profiles, Figs. 5-10), fluid_center.csv and fluid_wall.csv (Figs. 11-13), summary.json with
// bed_concentration, the steady-state verdict and the projected wall time of the paper-scale run.
// Plots: /usr/bin/python3 examples/sheetflow/plot.py out/sheetflow
#include "channel.hpp"
#include "common/coupled_case.hpp"
#include "common/validate_as_flags.hpp"

#include <demps/diagnostics.hpp>
#include <demps/io/cli.hpp>
#include <demps/io/csv_writer.hpp>
#include <demps/io/run_main.hpp>

#include <cmath>
#include <numbers>
#include <optional>

using namespace demps;
using sheetflow::V;

namespace {
struct Options {
  std::string out = "out/sheetflow", variant = "enhanced", ppe = "auto", ppe_density = "pair";
  std::string wall_velocity = mps::wall_velocity_name(mps::FluidParams<3, double>{}.wall_velocity);  // the library's default
  examples::CouplingFlags coupling;
  double slope = 5, d = 0.0035, s = 1.54, l0 = 0.0035;
  double length_d = 12, width_d = 8, bed_d = 10, water_d = 6;
  double end_time = 8, sample_start = -1, sample_every = 0.01, settle_time = 0.4;
  double stiffness = 500, restitution = 0.7, mu_deposit = 0.383864, mu_sheet = 0.249328, mu_pour = 0.1;
  double band_d = 3, vtk_every = 0.05;
  double dem_dt_ratio = 50;  // collision time / DEM step (GrainsParameters::dt_ratio)
  double alpha_ds = mps::FluidParams<3, double>{}.alpha_ds;  // DS constant; Courant number 1 - alpha_ds (eq. 17)
  double courant = 0;                                         // 0: eq. (17)'s 1 - alpha_ds
  double ppe_tolerance = mps::PpeSolveParams<double>{}.tolerance;  // the library's default
  double side_window_d = 1;  // height of eq. (24)'s counting window [d]
  double side_fraction = 0;  // visible share of a grain's disc for it to count in eq. (24); 0 = its centre shows
  int threads = 0;
  std::uint64_t seed = 2024;
  bool paper_scale = false, vtk = false, quiet = false, lattice_bed = false;
  examples::CheckpointFlags checkpoint;
};

/// What a sheetflow checkpoint holds besides the solver: the poured bed's surface and packing (the friction
/// band and the channel height are set from them before the solver exists).
template <class Solver>
struct SheetflowState {
  const Solver& solver;
  double bed_top, bed_packing;
  auto time() const { return solver.time(); }
  long steps() const { return solver.steps(); }
  void save_state(ArchiveWriter& out) const {
    out.tag("sheetflow");
    out.put(bed_top);
    out.put(bed_packing);
    solver.save_state(out);
  }
};

using Law = dem::LinearSpringDashpot<dem::HeightInterpolatedFriction>;
using Grains = dem::Grains<3, double, Law, dem::LockedRotation, dem::FluidForcing>;

template <class Fluid>
void run(const Options& o) {
  using Solver = Coupled<Fluid, Grains, coupling::VolumeFraction>;
  const double g = 9.81, rho_l = 1000, theta = o.slope * std::numbers::pi / 180;
  sheetflow::ChannelSize c;
  c.d = o.d;
  c.length = o.length_d * o.d;
  c.width = o.width_d * o.d;
  c.bed = o.bed_d * o.d;
  c.water = o.water_d * o.d;

  const V gravity(g * std::sin(theta), 0, -g * std::cos(theta));
  typename Fluid::Params fp;
  fp.l0 = o.l0;
  fp.re_over_l0 = mps::default_re_over_l0<Fluid>;
  fp.density = rho_l;
  fp.viscosity = 1e-3;
  fp.gravity = gravity;
  fp.dt_max = 0.2 * o.l0 / 0.5;
  fp.alpha_ds = o.alpha_ds;
  fp.courant = o.courant;
  fp.ppe_density = o.ppe_density == "pair" ? mps::PpeDensity::pair : mps::PpeDensity::row;
  fp.ppe.tolerance = o.ppe_tolerance;
  fp.wall_velocity = mps::wall_velocity_from_name(o.wall_velocity, "--wall-velocity");
  // what the composed fluid refuses (alpha_DS without DS), before the pour, under the flag's name
  examples::validate_as_flags<Fluid>(fp, {{"alpha_ds", "--alpha-ds"}});

  typename Grains::LawParameters lp;
  lp.stiffness = o.stiffness;
  lp.restitution = o.restitution;
  lp.friction.mu_deposit = o.mu_deposit;
  lp.friction.mu_sheet = o.mu_sheet;
  // a restart reads the bed's surface from the checkpoint and skips the pour (the grains come from the file)
  std::optional<io::CheckpointReader> restart;
  sheetflow::Bed bed;
  if (!o.checkpoint.restart.empty()) {
    restart.emplace(o.checkpoint.restart);
    restart->read([&](ArchiveReader& in) {
      in.expect("sheetflow");
      bed.top = in.get<double>();
      bed.packing = in.get<double>();
    });
  } else {
    std::printf("pouring the bed (DEM only, %.2f s simulated) ...\n", o.settle_time);
    bed = sheetflow::pour_bed(c, o.s * rho_l, rho_l, lp, o.seed, o.settle_time, o.lattice_bed,
                              o.mu_pour >= 0 ? o.mu_pour : o.mu_deposit);
  }
  // the paper's friction band: tan 21 deg at and below the deposit, tan 14 deg from the bed surface up
  lp.friction.height_deposit = bed.top - o.band_d * o.d;
  lp.friction.height_sheet = bed.top;
  const double surface = bed.top + c.water;

  scene::TankSpec<3, double> tank;  // side walls one water depth above the surface: waves stay inside
  tank.hi = V(c.length, c.width, surface + c.water);
  tank.l0 = o.l0;
  tank.re = o.l0 * mps::default_re_over_l0<Fluid>;
  tank.periodic = {true, false, false};
  tank.headroom = 0.25 * surface;
  typename Grains::Parameters gp;
  gp.gravity = gravity;
  gp.dt_ratio = o.dem_dt_ratio;
  gp.initial_overlap = dem::InitialOverlap::relax;  // a bed poured for a short time may still be compressed
  coupling::VolumeFractionParams<double> vp;
  examples::apply_coupling_flags(o.coupling, vp);
  Solver solver(tank.domain(), fp, gp, lp, vp);
  auto& fluid = solver.fluid();
  auto& grains = solver.grains();
  if (restart) {
    restart->read([&](ArchiveReader& in) { solver.load_state(in); });
    restart->finish();
    examples::report_restart(o.checkpoint.restart, solver);
  } else {
    scene::build_tank_walls(tank, [&](const V& x, mps::ParticleKind k) { fluid.add(x, k); });
    scene::build_fluid_block(V::Zero().eval(), V(c.length, c.width, surface), o.l0,
                             [&](const V& x) { fluid.add(x, mps::ParticleKind::Fluid); });
    for (std::size_t i = 0; i < bed.x.size(); ++i) grains.add(bed.x[i], o.d / 2, o.s * rho_l, V::Zero(), bed.fixed[i] != 0);
    grains.add_plane(dem::Plane<3, double>(V::Zero(), V::UnitZ()));
    grains.add_plane(dem::Plane<3, double>(V::Zero(), V::UnitY()));
    grains.add_plane(dem::Plane<3, double>(V(0, c.width, 0), -V::UnitY()));
  }
  const std::size_t n_fluid = fluid.count(mps::ParticleKind::Fluid), n_grains = grains.size();
  std::printf("sheetflow: %zu grains (bed top %.4f m, packing %.3f), %zu fluid + %zu wall/dummy particles, slope %.3g deg\n",
              n_grains, bed.top, bed.packing, n_fluid, fluid.particles().size() - n_fluid, o.slope);

  // diagnostics
  const double sample_start = o.sample_start >= 0 ? o.sample_start : 0.5 * o.end_time;
  const int nbins = int(std::ceil(surface / (0.5 * o.d)));
  const diagnostics::VerticalBins<double> bins(0.0, 0.5 * o.d, nbins);
  diagnostics::ChannelSection<double> section;
  section.length = c.length;
  section.width = c.width;
  diagnostics::SideViewParameters<double> side_view;
  side_view.window = o.side_window_d * o.d;
  side_view.min_visible_fraction = o.side_fraction;
  diagnostics::GrainProfileAccumulator<3, double> grain_prof(bins, section, side_view);
  diagnostics::FluidProfileAccumulator<3, double> fluid_centre(
      bins, rho_l, diagnostics::SpanwiseBand<double>{0.5 * c.width - 1.5 * o.l0, 0.5 * c.width + 1.5 * o.l0});
  diagnostics::FluidProfileAccumulator<3, double> fluid_wall(bins, rho_l,
                                                             diagnostics::SpanwiseBand<double>{0.0, 1.5 * o.l0});
  // steady: u_grain drifts by at most 10 % over the window the profiles average (90 % interval, 8 batches)
  const diagnostics::SteadyStateParameters<double> steady_params{.batches = 8, .tolerance = 0.1, .confidence = 0.9,
                                                                 .scale_floor = 0.01};
  diagnostics::SteadyStateTest<double> steady(steady_params);
  // the same test on the water's mean downstream velocity: the carrier flow, whose mean is much less noisy
  // than the few moving grains' (docs/results/sheetflow.md, "Session 11"); reported beside, not instead
  diagnostics::SteadyStateTest<double> steady_water(steady_params);
  double u_grain_now = std::numeric_limits<double>::quiet_NaN();
  // the time series is appended as the run goes (a run stopped by a failure keeps what it had)
  io::CsvAppender series(std::filesystem::path(o.out) / "timeseries.csv",
                         {"t", "u_grain_mean", "u_fluid_mean", "grain_kinetic_energy", "fluid_steps"},
                         restart ? io::CsvAppender::Mode::append : io::CsvAppender::Mode::truncate,
                         double(solver.time()));
  std::vector<std::int64_t> last_collisions(n_grains, 0), dcoll(n_grains, 0);
  if (restart) {  // collision counters are cumulative: count from the restart on
    const auto& gs = grains.storage();
    for (std::size_t i = 0; i < n_grains; ++i)
      last_collisions[std::size_t(gs.template get<dem::field::Id>()[i])] = gs.template get<dem::field::Collisions>()[i];
  }
  std::vector<V> gravity_force(n_grains);
  const double t0 = double(solver.time());
  double last_sample = t0, next_sample = restart ? examples::first_multiple_from(t0, o.sample_every) : 0.0;
  // the first and the last sample of the profiles' window: its mean fluid dt, the developed flow's
  double window_t0 = -1, window_t1 = -1, window_steps0 = 0, window_steps1 = 0;
  double output_seconds = 0;
  if (restart && t0 > sample_start)
    std::printf("note: the profiles average from the restart at t = %.4g s, not from --sample-start = %.4g s\n", t0,
                sample_start);
  examples::CoupledVtk vtk(o.vtk, o.out, o.vtk_every);
  if (restart) vtk.resume_before(t0);
  examples::Checkpointer checkpoints(o.checkpoint);
  const SheetflowState<Solver> state{solver, bed.top, bed.packing};
  io::ProgressOptions po;
  po.end_time = o.end_time;
  po.quiet = o.quiet;
  io::ProgressLine progress(po);
  const examples::RunClock clock(solver);  // after the restart: this invocation's steps and wall time
  if (!restart) solver.fluid().initialize();
  vtk.maybe_write(solver, output_seconds);
  auto sample = [&](const Solver& sv) {
    const auto& gs = sv.grains().storage();
    const auto& vg = gs.template get<dem::field::Velocity>();
    const auto& fxd = gs.template get<dem::field::Fixed>();
    const auto& id = gs.template get<dem::field::Id>();
    const auto& coll = gs.template get<dem::field::Collisions>();
    const double t = double(sv.time());
    u_grain_now = double(diagnostics::cross_section_mean_velocity<3, double>(vg, fxd));
    const auto& fk = sv.fluid().particles().template get<mps::field::Kind>();
    const auto& fu = sv.fluid().particles().template get<field::Velocity>();
    double uf = 0;
    std::size_t nf = 0;
    for (std::size_t i = 0; i < fu.size(); ++i)
      if (fk[i] == 0) {
        uf += fu[i][0];
        ++nf;
      }
    const double u_water_now = uf / double(std::max<std::size_t>(nf, 1));
    series.row({t, u_grain_now, u_water_now, double(sv.grains().kinetic_energy()), double(sv.steps())});
    for (std::size_t i = 0; i < vg.size(); ++i) {  // collisions since the last sample, by id (the DEM re-sorts)
      const auto k = std::size_t(id[i]);
      dcoll[i] = coll[i] - last_collisions[k];
      last_collisions[k] = coll[i];
      gravity_force[i] = sv.grains().gravity_force(Index(i));
    }
    if (t >= sample_start && t > last_sample) {
      if (window_t0 < 0) {
        window_t0 = t;
        window_steps0 = double(sv.steps());
      }
      window_t1 = t;
      window_steps1 = double(sv.steps());
      steady.add(t, u_grain_now);
      steady_water.add(t, u_water_now);
      grain_prof.add_sample(gs.template get<dem::field::Position>(), vg, gs.template get<dem::field::Radius>(), fxd,
                            gs.template get<dem::field::ContactForce>(), gs.template get<dem::field::ExternalForce>(),
                            gravity_force, dcoll, t - last_sample);
      const auto& fx = sv.fluid().particles().template get<field::Position>();
      fluid_centre.add_sample(fx, fu, fk);
      fluid_wall.add_sample(fx, fu, fk);
    }
    last_sample = t;
  };
  // The first coupled step pays one-time costs: the DEM's set-up (the initial overlaps relaxed), the first
  // touch of the fluid's cut rows, PPE matrix and projection buffers, the first AMG setup. At paper scale
  // that is 12 s, against 0.5 s for a later step (docs/results/sheetflow.md, "Session 22"), so the
  // projection's costs per step are taken from the steps after it.
  CoupledTimings first_step;
  double first_dem_steps = 0;
  solver.run_until(o.end_time, [&](const Solver& sv) {
    if (long(sv.steps()) == clock.steps_at_start() + 1) {
      first_step = sv.timings();
      first_dem_steps = double(long(sv.grains().steps()) - clock.dem_steps_at_start());
    }
    if (double(sv.time()) >= next_sample) {
      ScopedTimer t(output_seconds);
      sample(sv);
      next_sample += o.sample_every;
    }
    vtk.maybe_write(sv, output_seconds);
    checkpoints.after_step(state, output_seconds);
    progress.update(sv.steps(), double(sv.time()),
                    fmt::format("u_grain {:+.3f} m/s  PPE {} it  DEM x{}", u_grain_now,
                                sv.fluid().last_ppe().iterations, sv.last_substeps()));
  });
  checkpoints.finish(state, output_seconds);
  progress.finish();
  const auto run = clock.span(solver);

  const std::filesystem::path out(o.out);
  {
    ScopedTimer t(output_seconds);
    if (grain_prof.samples() > 0) {
      grain_prof.write_csv(out / "profiles.csv");
      fluid_centre.write_csv(out / "fluid_center.csv");
      fluid_wall.write_csv(out / "fluid_wall.csv");
    }
  }
  const auto verdict = steady.verdict();
  const auto water_verdict = steady_water.verdict();
  double bed_c = std::numeric_limits<double>::quiet_NaN();
  if (grain_prof.samples() > 0) {
    const auto rows = grain_prof.rows();
    bed_c = double(diagnostics::bed_concentration<double>(rows, diagnostics::BedConcentrationParameters<double>{}).concentration);
  }
  // the paper-scale projection: the same cost per particle-step and grain-step, the paper's counts, the
  // same DEM sub-steps per fluid step, and this channel's fluid dt: the profiles' window's mean when it
  // holds steps (developed flow), else the run's. A first-order estimate, and a low one: the paper's
  // wider and deeper channel runs faster and takes smaller steps (docs/results/sheetflow.md, "Session 14").
  // (a restarted run's timings cover only the steps since the restart)
  const double steps = double(run.steps);
  const double mean_dt = (double(solver.time()) - t0) / std::max(steps, 1.0);
  const double window_dt = window_steps1 > window_steps0 ? (window_t1 - window_t0) / (window_steps1 - window_steps0)
                                                         : std::numeric_limits<double>::quiet_NaN();
  const bool dt_from_window = std::isfinite(window_dt);
  const double projection_dt = dt_from_window ? window_dt : mean_dt;
  const double fluid_total = double(fluid.particles().size()), dem_steps = double(run.dem_steps);
  const auto& ct = solver.timings();
  // costs per step after the first (the whole run's if it made one step)
  CoupledTimings cost = ct;
  double cost_steps = steps, cost_dem_steps = dem_steps;
  if (steps > 1) {
    cost.coupling -= first_step.coupling;
    cost.fluid -= first_step.fluid;
    cost.dem -= first_step.dem;
    cost_steps -= 1;
    cost_dem_steps -= first_dem_steps;
  }
  const double fluid_cost = cost.fluid / std::max(cost_steps * fluid_total, 1.0);
  const double dem_cost = cost.dem / std::max(cost_dem_steps * double(n_grains), 1.0);
  const double coupling_cost = cost.coupling / std::max(cost_steps * fluid_total, 1.0);
  const double paper_fluid = 123462.0 * fluid_total / double(std::max<std::size_t>(n_fluid, 1)), paper_grains = 98318;
  const double paper_steps = 30.0 / projection_dt, paper_substeps = dem_steps / std::max(steps, 1.0);
  const double projected = paper_steps * (paper_fluid * (fluid_cost + coupling_cost) + paper_substeps * paper_grains * dem_cost);

  auto sum = examples::coupled_summary("sheetflow", solver, run, output_seconds);
  // <prefix>steady, _drifting, _drift, _drift_half_width: one verdict of diagnostics::SteadyStateTest
  const auto verdict_metrics = [&sum](const std::string& prefix, const auto& v) {
    sum.metric(prefix + "steady", v.steady() ? 1.0 : 0.0)
        .metric(prefix + "steady_drifting", v.steadiness == diagnostics::Steadiness::drifting ? 1.0 : 0.0)
        .metric(prefix + "steady_drift", double(v.drift))
        .metric(prefix + "steady_drift_half_width", double(v.half_width));
  };
  verdict_metrics("", verdict);
  verdict_metrics("water_", water_verdict);
  sum.metric("bed_concentration", bed_c)
      .metric("steady_batch_lag1", double(verdict.batch_lag1))
      .metric("u_grain_mean", double(verdict.mean))
      .metric("u_water_mean", double(water_verdict.mean))
      .metric("bed_top", bed.top)
      .metric("bed_packing_poured", bed.packing)
      .metric("profile_samples", double(grain_prof.samples()))
      .metric("particle_steps_per_s", (fluid_total + double(n_grains)) * steps / run.wall_seconds)
      .metric("dt_mean", mean_dt)
      .metric("dt_mean_window", window_dt)
      .metric("projected_paper_scale_30s_hours", projected / 3600)
      .metric("first_step_seconds", first_step.coupling + first_step.fluid + first_step.dem)
      .metric("fluid_coupling_seconds_per_step", (cost.fluid + cost.coupling) / std::max(cost_steps, 1.0));
  sum.parameter("slope_deg", o.slope).parameter("d", o.d).parameter("s", o.s).parameter("length", c.length)
      .parameter("width", c.width).parameter("water_depth", c.water).parameter("end_time", o.end_time)
      .parameter("sample_start", sample_start).parameter("stiffness", o.stiffness).parameter("alpha_ds", double(fluid.params().alpha_ds))
      .parameter("restitution", o.restitution)
      .parameter("mu_deposit", o.mu_deposit).parameter("mu_sheet", o.mu_sheet).parameter("side_window_d", o.side_window_d)
      .parameter("side_visible_fraction", o.side_fraction)
      .parameter("steady_tolerance", double(steady.parameters().tolerance))
      .parameter("steady_confidence", double(steady.parameters().confidence))
      .parameter("steady_scale_floor", double(steady.parameters().scale_floor))
      .parameter("pour_friction", o.mu_pour >= 0 ? o.mu_pour : o.mu_deposit).parameter("paper_scale", o.paper_scale)
      .parameter("projection_dt_from", std::string(dt_from_window ? "window" : "run"))
      .parameter("fluid_variant", o.variant).parameter("seed", std::int64_t(o.seed))
      .parameter("wall_velocity", mps::wall_velocity_name(fluid.params().wall_velocity));
  std::printf("sheetflow: u_grain %.4f m/s over the profiles' window, %s (drift %+.3f +- %.3f); water %.4f m/s, %s "
              "(%+.3f +- %.3f); bed concentration %.3f; projected paper-scale 30 s run on this machine: %.1f h at dt = "
              "%.3g ms (%s)\n",
              double(verdict.mean), diagnostics::to_string(verdict.steadiness), double(verdict.drift),
              double(verdict.half_width), double(water_verdict.mean), diagnostics::to_string(water_verdict.steadiness),
              double(water_verdict.drift), double(water_verdict.half_width), bed_c, projected / 3600,
              1e3 * projection_dt,
              dt_from_window ? "the profiles' window"
                             : "the whole run; no sample in the window. A low bound: the start-up's steps are longer "
                               "than a developed flow's, which in the paper's channel takes 2.4-2.8x as many "
                               "(docs/results/sheetflow.md, \"Session 14\")");
  io::finish_run(sum, o.out);
}

int main_impl(int argc, char** argv) {
  Options o;
  io::CommandLine cli("sheetflow", "sheetflow in an inclined periodic open channel (DEM-MPS)");
  cli.add("--out", o.out, "output directory");
  cli.add("--slope", o.slope, "channel slope [deg]").at_least(0.0).less_than(90.0);
  cli.add("--d", o.d, "grain diameter [m]").greater_than(0.0).at_most(0.1);
  cli.add("--s", o.s, "grain specific density").greater_than(0.0).at_most(20.0);
  cli.add("--l0", o.l0, "fluid particle spacing [m]").greater_than(0.0).at_most(0.1);
  cli.add("--length", o.length_d, "channel length in grain diameters").at_least(4.0).at_most(1000.0);
  cli.add("--width", o.width_d, "channel width in grain diameters").at_least(4.0).at_most(1000.0);
  cli.add("--bed", o.bed_d, "bed depth in grain diameters").at_least(3.0).at_most(1000.0);
  cli.add("--water", o.water_d, "water depth above the bed in grain diameters").at_least(1.0).at_most(1000.0);
  cli.add("--end-time", o.end_time, "simulated time [s]").greater_than(0.0).at_most(1e4);
  cli.add("--sample-start", o.sample_start, "start of the profile averaging [s] (negative: half the end time)").at_most(1e4);
  cli.add("--sample-every", o.sample_every, "simulated time between samples [s]").greater_than(0.0).at_most(10.0);
  cli.add("--settle-time", o.settle_time, "DEM-only settling of the poured bed [s]").greater_than(0.0).at_most(100.0);
  cli.add("--stiffness", o.stiffness, "grain contact stiffness [N/m]").greater_than(0.0).at_most(1e9);
  cli.add("--restitution", o.restitution, "grain restitution coefficient").greater_than(0.0).at_most(1.0);
  cli.add("--dem-dt-ratio", o.dem_dt_ratio, "collision time / DEM step (sub-steps per collision)").at_least(10.0).at_most(1e5);
  cli.add("--alpha-ds", o.alpha_ds, "DS constant alpha_DS (eq. 17; DS variants only); the fluid's Courant number is 1 - alpha_DS")
      .greater_than(0.0).less_than(1.0);
  cli.add("--courant", o.courant, "the fluid's Courant number alpha_dt, apart from eq. (17) (0: 1 - alpha_DS)").at_least(0.0).at_most(1.0);
  cli.add("--mu-deposit", o.mu_deposit, "friction in the deposit (tan 21 deg)").at_least(0.0).at_most(10.0);
  cli.add("--pour-friction", o.mu_pour, "grain friction during the pour; lower packs denser (negative: --mu-deposit)").at_most(10.0);
  cli.add("--mu-sheet", o.mu_sheet, "friction in the sheet layer (tan 14 deg)").at_least(0.0).at_most(10.0);
  cli.add("--friction-band", o.band_d, "depth of the friction interpolation band below the bed top [d]").greater_than(0.0).at_most(100.0);
  cli.add("--side-window", o.side_window_d, "height of the side-view counting window of eq. (24) [d] (0: one bin, d/2)")
      .at_least(0.0).at_most(100.0);
  cli.add("--side-visible-fraction", o.side_fraction,
          "eq. (24) counts a grain whose centre shows and at least this share of its disc (0: the centre alone)")
      .at_least(0.0).at_most(1.0);
  examples::add_coupling_flags(cli, o.coupling);
  cli.add("--variant", o.variant, "fluid scheme").one_of({"standard", "hl-hs-ecs", "hl-hs-ecs-ds", "enhanced"});
  cli.add("--wall-velocity", o.wall_velocity,
          "what the wall particles (side walls, floor) carry into the viscous term (mps::WallVelocity)")
      .one_of(mps::wall_velocity_names);
  cli.add("--ppe-density", o.ppe_density, "density in the PPE: dt/rho per row (eq. 10) or per pair (mps::PpeDensity)")
      .one_of({"row", "pair"});
  cli.add("--ppe", o.ppe, "PPE solver (amg: CG + smoothed-aggregation AMG kept across steps, enhanced only; "
          "auto: amg with --paper-scale and the enhanced variant, cg-jacobi otherwise)")
      .one_of({"auto", "cg-jacobi", "amg"});
  examples::add_ppe_tolerance_flag(cli, o.ppe_tolerance);
  cli.add("--paper-scale", o.paper_scale, "the paper's size: 20 cm wide, ~98k grains, ~123k fluid particles");
  cli.add("--seed", o.seed, "random seed of the pour");
  cli.add("--lattice-bed", o.lattice_bed, "start the bed from a jittered lattice (settles fast; for large throughput runs)");
  cli.add("--threads", o.threads, "OpenMP threads (0: OMP_NUM_THREADS or all cores)").range(0, 1024);
  cli.add("--vtk", o.vtk, "write VTK (<out>/fluid.pvd, <out>/grains.pvd)");
  cli.add("--vtk-every", o.vtk_every, "simulated time between VTK frames [s]").greater_than(0.0);
  cli.add("--quiet", o.quiet, "no progress line");
  examples::add_checkpoint_flags(cli, o.checkpoint);
  if (cli.parse(argc, argv) == io::ParseResult::help) return 0;
  examples::validate(o.checkpoint);
  if (o.paper_scale) {  // 20 cm wide; length, bed and water depth sized to the paper's particle counts
    o.width_d = 0.2 / o.d;
    o.length_d = 46;
    o.bed_d = 33;
    o.water_d = 14;
  }
  // The AMG pays at ~10^5 unknowns (CG+Jacobi: ~110 iterations per step there) and costs more than it saves
  // at the default channel's ~2000 (docs/results/sheetflow.md, "Paper scale").
  if (o.ppe == "auto") o.ppe = o.paper_scale && o.variant == "enhanced" ? "amg" : "cg-jacobi";
  examples::check_ppe_choice(o.ppe, o.variant);
  parallel::set_threads(o.threads);
  std::filesystem::create_directories(o.out);
  if (o.ppe == "amg") {
    run<examples::AmgEnhancedFluid<3>>(o);
  } else {
    examples::dispatch_coupled_fluid(o.variant, [&]<class Fluid>() { run<Fluid>(o); });
  }
  return 0;
}
}  // namespace

int main(int argc, char** argv) { return io::run_main(argc, argv, main_impl); }
