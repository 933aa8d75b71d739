#pragma once
// What the MPS examples share: the common flags, the variant x dimension dispatch, VTK output of a fluid,
// checkpoints and the closing summary. Each example keeps only its scene and its metrics.
#include "common/checkpointing.hpp"
#include "common/keep_on_failure.hpp"
#include "common/ppe_choice.hpp"
#include "common/pressure_projection_metrics.hpp"
#include "common/run_span.hpp"
#include "common/validate_as_flags.hpp"

#include <demps/core/parallel.hpp>
#include <demps/core/timer.hpp>
#include <demps/io/cli.hpp>
#include <demps/io/progress.hpp>
#include <demps/io/run_report.hpp>
#include <demps/io/summary.hpp>
#include <demps/io/vtu_series.hpp>
#include <demps/mps/probe.hpp>
#include <demps/mps/variants.hpp>
#include <demps/scene/tank.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace demps::examples {

struct MpsFlags {
  std::string out;
  int dim = 2;
  double l0 = 0.01;
  double end_time = 1.0;
  std::string variant = "enhanced";
  std::string ppe = "cg-jacobi";  // or amg (enhanced only)
  double ppe_tolerance = double(mps::PpeSolveParams<double>{}.tolerance);  // the library's default
  int threads = 0;
  bool vtk = false;
  double vtk_every = 0.05;
  double dt_max = 0;  // 0: the example's default
  double surface_beta = 0, surface_gamma = 0;  // 0: from the lattice
  double source_relaxation = 1;  // omega of the standard source (standard, standard-cm only)
  std::string wall_velocity = mps::wall_velocity_name(mps::FluidParams<2, double>{}.wall_velocity);  // the library's default
  bool quiet = false;
  CheckpointFlags checkpoint;
};

inline void add_mps_flags(io::CommandLine& cli, MpsFlags& f) {
  cli.add("--out", f.out, "output directory");
  cli.add("--dim", f.dim, "spatial dimension").range(2, 3);
  cli.add("--l0", f.l0, "particle spacing [m]").greater_than(0.0).at_most(1.0);
  cli.add("--end-time", f.end_time, "simulated time [s]").greater_than(0.0).at_most(1e4);
  cli.add("--variant", f.variant, "fluid scheme").one_of({"standard", "standard-cm", "hl-hs-ecs", "hl-hs-ecs-ds", "enhanced"});
  cli.add("--ppe", f.ppe, "PPE solver (amg: CG + smoothed-aggregation AMG kept across steps; enhanced only)")
      .one_of({"cg-jacobi", "amg"});
  add_ppe_tolerance_flag(cli, f.ppe_tolerance);
  cli.add("--threads", f.threads, "OpenMP threads (0: OMP_NUM_THREADS or all cores)").range(0, 1024);
  cli.add("--vtk", f.vtk, "write VTK particles (<out>/particles.pvd)");
  cli.add("--vtk-every", f.vtk_every, "simulated time between VTK frames [s]").greater_than(0.0);
  cli.add("--dt-max", f.dt_max, "upper bound on the time step [s] (0: the case's default)").at_least(0.0).at_most(1.0);
  cli.add("--surface-beta", f.surface_beta, "free surface if n < beta n0 (0: from the lattice)").at_least(0.0).less_than(1.0);
  cli.add("--surface-gamma", f.surface_gamma, "free surface if neighbour asymmetry > gamma (0: from the lattice)").at_least(0.0).at_most(100.0);
  cli.add("--source-relaxation", f.source_relaxation,
          "omega of the standard source -omega (n* - n0)/(n0 dt); standard, standard-cm only (the most used open MPS code: 0.2)")
      .greater_than(0.0).at_most(1.0);
  cli.add("--wall-velocity", f.wall_velocity,
          "what wall and dummy particles carry into the viscous term: zero, or extrapolated -u~ (mps::WallVelocity)")
      .one_of(mps::wall_velocity_names);
  cli.add("--quiet", f.quiet, "no progress line");
  add_checkpoint_flags(cli, f.checkpoint);
}

/// The combinations add_mps_flags cannot refuse flag by flag; call after parsing, before any output. What
/// a fluid composition cannot take (a source relaxation for a source without one) the fluid itself refuses,
/// in gravity_case_params.
inline void validate(const MpsFlags& f) { check_ppe_choice(f.ppe, f.variant); }

/// Calls fn.template operator()<Fluid>() for the fluid type named by flags (variant x dimension x PPE
/// solver, double).
template <class Fn>
void dispatch_fluid(const MpsFlags& f, Fn&& fn) {
  auto by_dim = [&]<int D>() {
    if (f.ppe == "amg") fn.template operator()<AmgEnhancedFluid<D>>();
    else if (f.variant == "standard") fn.template operator()<mps::StandardFluid<D, double>>();
    else if (f.variant == "standard-cm") fn.template operator()<mps::StandardCmFluid<D, double>>();
    else if (f.variant == "hl-hs-ecs") fn.template operator()<mps::HlHsEcsFluid<D, double>>();
    else if (f.variant == "hl-hs-ecs-ds") fn.template operator()<mps::HlHsEcsDsFluid<D, double>>();
    else fn.template operator()<mps::EnhancedFluid<D, double>>();
  };
  if (f.dim == 2) by_dim.template operator()<2>();
  else by_dim.template operator()<3>();
}

/// Fluid parameters of a gravity-driven case: vertical gravity -g on the last axis, the variant's default
/// kernel radius, and dt_max from the flags or, by default, the Courant step of the case's speed scale.
template <class Fluid>
typename Fluid::Params gravity_case_params(const MpsFlags& f, double g, double speed_scale) {
  using T = typename Fluid::scalar;
  typename Fluid::Params p;
  p.l0 = T(f.l0);
  p.re_over_l0 = T(mps::default_re_over_l0<Fluid>);
  p.gravity.setZero();
  p.gravity[Fluid::dim - 1] = T(-g);
  p.dt_max = f.dt_max > 0 ? T(f.dt_max) : T(0.2 * f.l0 / speed_scale);
  p.surface.beta = T(f.surface_beta);
  p.surface.gamma = T(f.surface_gamma);
  p.source_relaxation = T(f.source_relaxation);
  p.wall_velocity = mps::wall_velocity_from_name(f.wall_velocity, "--wall-velocity");
  p.ppe.tolerance = T(f.ppe_tolerance);
  validate_as_flags<Fluid>(p, {{"source_relaxation", "--source-relaxation"}});  // the fluid's own refusal, by flag
  return p;
}

/// An open tank [0, size] with wall and dummy layers for the fluid's kernel radius and a headroom above.
template <class Fluid>
scene::TankSpec<Fluid::dim, typename Fluid::scalar> open_tank(const Vec<Fluid::dim, typename Fluid::scalar>& size,
                                                              const typename Fluid::Params& p,
                                                              typename Fluid::scalar headroom) {
  scene::TankSpec<Fluid::dim, typename Fluid::scalar> tank;
  tank.lo.setZero();
  tank.hi = size;
  tank.l0 = p.l0;
  tank.re = p.l0 * p.re_over_l0;
  tank.headroom = headroom;
  return tank;
}

/// Writes every field of the fluid's storage as one VTK frame.
template <class Fluid>
void write_fluid_vtk(io::VtuSeries& series, const Fluid& fluid) {
  series.write(io::make_vtu_frame(fluid.particles()), double(fluid.time()));
}

/// Drives a fluid to end_time with progress, optional VTK every vtk_every, checkpoints, and a callback after
/// each step. With --restart the fluid's state (scene included) comes from the checkpoint and the VTK series
/// continues after the frames written before the restart time. Returns the wall time and the steps since the
/// start or the restart.
template <class Fluid, class After>
RunSpan run_fluid(Fluid& fluid, const MpsFlags& f, double& output_seconds, After&& after) {
  Checkpointer checkpoints(f.checkpoint);
  const bool restarted = restart_if_asked(f.checkpoint, fluid);
  std::optional<io::VtuSeries> series;
  if (f.vtk) series.emplace(std::filesystem::path(f.out), "particles");
  if (series && restarted) series->resume_before(double(fluid.time()));
  io::ProgressOptions po;
  po.end_time = f.end_time;
  po.quiet = f.quiet;
  io::ProgressLine progress(po);
  const RunClock clock(fluid);
  double next_frame = restarted ? first_multiple_from(double(fluid.time()), f.vtk_every) : 0.0;
  auto frame = [&] {
    if (series && fluid.time() >= next_frame - 1e-12) {
      ScopedTimer t(output_seconds);
      write_fluid_vtk(*series, fluid);
      next_frame += f.vtk_every;
    }
  };
  if (!restarted) fluid.initialize();
  frame();
  fluid.run_until(typename Fluid::scalar(f.end_time), [&](const Fluid& fl) {
    after(fl);
    frame();
    checkpoints.after_step(fl, output_seconds);
    progress.update(fl.steps(), double(fl.time()),
                    fmt::format("dt {:.2e}  PPE {} it", double(fl.last_dt()), fl.last_ppe().iterations));
  });
  checkpoints.finish(fluid, output_seconds);
  progress.finish();
  return clock.span(fluid);
}

/// run_fluid, and keep() (write the time series gathered so far) when a NumericalFailure stops the run
/// (common/keep_on_failure.hpp): a run that goes bad keeps its series up to the last good step.
template <class Fluid, class After, class Keep>
RunSpan run_fluid(Fluid& fluid, const MpsFlags& f, double& output_seconds, After&& after, Keep&& keep) {
  return keep_on_failure([&] { return run_fluid(fluid, f, output_seconds, std::forward<After>(after)); },
                         [&] {
                           ScopedTimer t(output_seconds);
                           keep();
                         });
}

/// The summary every MPS example writes: identity, timing breakdown, PPE statistics.
template <class Fluid>
io::RunSummary mps_summary(const std::string& case_name, const Fluid& fluid, const MpsFlags& f, const RunSpan& run,
                           double output_seconds) {
  io::RunSummary s;
  s.case_name = case_name;
  s.variant = Fluid::variant();
  // a relaxed standard source is a different scheme for the work-precision plots (grouped by variant)
  if (fluid.params().source_relaxation != 1) s.variant += fmt::format("(omega={})", double(fluid.params().source_relaxation));
  s.dim = Fluid::dim;
  s.particles = static_cast<std::int64_t>(fluid.particles().size());
  s.steps = run.steps;
  s.threads = parallel::max_threads();
  s.wall_seconds = run.wall_seconds;
  const auto& t = fluid.timings();
  s.time_breakdown = {{"neighbor", t.neighbor},         {"prediction", t.prediction}, {"ppe_assembly", t.ppe_assembly},
                      {"ppe", t.ppe_solve},             {"correction", t.correction}, {"health", t.health},
                      {"dem", 0.0},                     {"output", output_seconds}};
  const auto& ppe = fluid.ppe_stats();
  s.metric("ppe_iterations_mean", ppe.iterations_mean())
      .metric("ppe_iterations_max", ppe.iterations_max)
      .metric("ppe_residual_max", ppe.residual_max)
      .metric("ppe_spmv_mean", ppe.spmv_mean())
      .metric("ppe_failures", double(ppe.failures))
      .metric("fluid_list_builds", double(fluid.list_builds()));
  add_ppe_setup_metric(s, fluid);
  add_pressure_projection_metrics(s, fluid.pressure_projection_stats());
  s.parameter("l0", f.l0).parameter("re_over_l0", double(fluid.params().re_over_l0)).parameter("end_time", f.end_time)
      .parameter("dt_max", double(fluid.params().dt_max)).parameter("courant", double(fluid.courant()))
      .parameter("ppe_solver", std::string(Fluid::ppe_solver_name))
      .parameter("ppe_tolerance", double(fluid.params().ppe.tolerance))
      .parameter("source_relaxation", double(fluid.params().source_relaxation))
      .parameter("wall_velocity", mps::wall_velocity_name(fluid.params().wall_velocity));
  return s;
}

}  // namespace demps::examples
