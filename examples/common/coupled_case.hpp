#pragma once
// What the DEM-MPS examples (settling, sheetflow) share: the fluid variant dispatch for the coupled solver,
// the grain type with a fluid force, VTK output of fluid and grains, checkpoints and the closing summary.
#include "common/checkpointing.hpp"
#include "common/ppe_choice.hpp"
#include "common/pressure_projection_metrics.hpp"
#include "common/run_span.hpp"

#include <demps/coupling.hpp>
#include <demps/dem.hpp>
#include <demps/io/cli.hpp>
#include <demps/io/progress.hpp>
#include <demps/io/run_report.hpp>
#include <demps/io/summary.hpp>
#include <demps/io/vtu_series.hpp>
#include <demps/mps/variants.hpp>
#include <demps/solver.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>

namespace demps::examples {

/// The fluid types a coupled example can run with (3D, double): flag value -> type.
template <class Fn>
void dispatch_coupled_fluid(const std::string& variant, Fn&& fn) {
  if (variant == "standard") fn.template operator()<mps::StandardFluid<3, double>>();
  else if (variant == "hl-hs-ecs") fn.template operator()<mps::HlHsEcsFluid<3, double>>();
  else if (variant == "hl-hs-ecs-ds") fn.template operator()<mps::HlHsEcsDsFluid<3, double>>();
  else fn.template operator()<mps::EnhancedFluid<3, double>>();
}

/// Still water for the settling cases (settling, hindered_settling): the variant's kernel radius, gravity
/// -g along z, and a step bound at Courant number 0.2 for the reference settling speed w_ref (at least 0.05 m/s).
template <class Fluid>
typename Fluid::Params still_water_params(double l0, double nu, double g, double w_ref) {
  typename Fluid::Params fp;
  fp.l0 = l0;
  fp.re_over_l0 = mps::default_re_over_l0<Fluid>;
  fp.density = 1000;
  fp.viscosity = 1000 * nu;
  fp.gravity = Vec<3, double>(0, 0, -g);
  fp.dt_max = 0.2 * l0 / std::max(std::abs(w_ref), 0.05);
  return fp;
}

/// The grain contact of the settling cases: linear spring-dashpot of the given stiffness, restitution 0.5,
/// friction 0.4.
template <class Grains>
typename Grains::LawParameters settling_contact(double stiffness) {
  typename Grains::LawParameters lp;
  lp.stiffness = stiffness;
  lp.restitution = 0.5;
  lp.friction.mu = 0.4;
  return lp;
}

/// The coupling's model flags of the coupled examples: --hindrance (coupling::Hindrance) and
/// --pressure-share (coupling::PressureShare), their settings, and back to the flag values for the summary.
struct CouplingFlags {
  std::string hindrance = "none", pressure_share = "pore-water";
};
inline void add_coupling_flags(io::CommandLine& cli, CouplingFlags& f) {
  cli.add("--hindrance", f.hindrance, "drag among other grains (coupling::Hindrance; docs/theory/coupling.md)")
      .one_of({"none", "di-felice"});
  cli.add("--pressure-share", f.pressure_share,
          "the fluid particle's share of pressure, viscous force and liquid weight (coupling::PressureShare)")
      .one_of({"mixture", "pore", "pore-water"});
}
template <class T>
void apply_coupling_flags(const CouplingFlags& f, coupling::VolumeFractionParams<T>& vp) {
  vp.hindrance = f.hindrance == "di-felice" ? coupling::Hindrance::di_felice : coupling::Hindrance::none;
  vp.pressure_share = f.pressure_share == "pore"         ? coupling::PressureShare::pore
                      : f.pressure_share == "pore-water" ? coupling::PressureShare::pore_water
                                                         : coupling::PressureShare::mixture;
}
inline std::string hindrance_flag(coupling::Hindrance h) { return h == coupling::Hindrance::di_felice ? "di-felice" : "none"; }
inline std::string pressure_share_flag(coupling::PressureShare p) {
  switch (p) {
    case coupling::PressureShare::pore: return "pore";
    case coupling::PressureShare::pore_water: return "pore-water";
    case coupling::PressureShare::mixture: break;
  }
  return "mixture";
}

/// VTK series of fluid particles and grains (<out>/fluid.pvd, <out>/grains.pvd), written every `every`
/// simulated seconds when enabled.
class CoupledVtk {
public:
  CoupledVtk(bool enabled, const std::filesystem::path& out, double every) : every_(every) {
    if (enabled) {
      fluid_.emplace(out, "fluid");
      grains_.emplace(out, "grains");
    }
  }
  /// After a restart at time t: continue both series after their frames before t.
  void resume_before(double t) {
    if (!fluid_) return;
    fluid_->resume_before(t);
    grains_->resume_before(t);
    next_ = first_multiple_from(t, every_);
  }
  template <class Solver>
  void maybe_write(const Solver& s, double& output_seconds) {
    if (!fluid_ || double(s.time()) < next_ - 1e-12) return;
    ScopedTimer t(output_seconds);
    fluid_->write(io::make_vtu_frame(s.fluid().particles()), double(s.time()));
    if (s.grains().size() > 0) grains_->write(io::make_vtu_frame(s.grains().storage()), double(s.time()));
    next_ += every_;
  }

private:
  std::optional<io::VtuSeries> fluid_, grains_;
  double every_, next_ = 0;
};

/// The summary every coupled example writes: identity, timing breakdown (neighbour and PPE from the fluid,
/// DEM, projection, output), PPE statistics, DEM step ratio; with the volume-fraction coupling, its
/// hindrance (a hindered drag is a scheme of its own in the plots: " + di-felice" on the variant).
template <class Solver>
io::RunSummary coupled_summary(const std::string& case_name, const Solver& s, const RunSpan& run, double output_seconds) {
  io::RunSummary r;
  r.case_name = case_name;
  r.variant = Solver::variant();
  r.dim = Solver::dim;
  r.particles = std::int64_t(s.fluid().particles().size() + s.grains().size());
  r.steps = run.steps;
  r.threads = parallel::max_threads();
  r.wall_seconds = run.wall_seconds;
  const auto& f = s.fluid().timings();
  const auto& g = s.grains().timings();
  r.time_breakdown = {{"neighbor", f.neighbor},         {"prediction", f.prediction},
                      {"ppe_assembly", f.ppe_assembly}, {"ppe", f.ppe_solve},
                      {"correction", f.correction + f.health},
                      {"projection", s.timings().coupling},
                      {"dem", g.neighbor + g.contact + g.integrate},
                      {"output", output_seconds}};
  const auto& ppe = s.fluid().ppe_stats();
  r.metric("ppe_iterations_mean", ppe.iterations_mean())
      .metric("ppe_iterations_max", ppe.iterations_max)
      .metric("ppe_failures", double(ppe.failures))
      .metric("fluid_particles", double(s.fluid().particles().size()))
      .metric("grains", double(s.grains().size()))
      .metric("dem_steps", double(run.dem_steps))
      .metric("fluid_list_builds", double(s.fluid().list_builds()));
  add_ppe_setup_metric(r, s.fluid());
  add_pressure_projection_metrics(r, s.fluid().pressure_projection_stats());
  r.parameter("l0", double(s.fluid().params().l0))
      .parameter("re_over_l0", double(s.fluid().params().re_over_l0))
      .parameter("ppe_solver", std::string(Solver::Fluid::ppe_solver_name))
      .parameter("ppe_tolerance", double(s.fluid().params().ppe.tolerance))
      .parameter("ppe_density", std::string(s.fluid().params().ppe_density == mps::PpeDensity::pair ? "pair" : "row"))
      .parameter("courant", double(s.fluid().courant()));
  if (s.fluid().params().ppe_density != mps::PpeDensity::pair) r.variant += " + row-density";
  if (s.grains().size() > 0) r.parameter("dem_dt", double(s.grains().dt())).parameter("dem_tc_over_dt", double(s.grains().dt_ratio()));
  if constexpr (requires { s.scheme().parameters().hindrance; }) {
    const coupling::Hindrance h = s.scheme().parameters().hindrance;
    r.parameter("hindrance", hindrance_flag(h));
    if (h != coupling::Hindrance::none) r.variant += " + " + hindrance_flag(h);
    const coupling::PressureShare share = s.scheme().parameters().pressure_share;
    r.parameter("pressure_share", pressure_share_flag(share));
    if (share != coupling::VolumeFractionParams<double>{}.pressure_share)
      r.variant += " + " + pressure_share_flag(share) + "-share";
  }
  return r;
}

}  // namespace demps::examples
