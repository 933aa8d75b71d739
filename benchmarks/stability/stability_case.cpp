// stability_case: one row of the stability table (docs/results/stability.md, issue 6), run as its own
// process by scripts/stability_table.sh so that a crash is contained.
//   stability_case --case dem-stiffness|overlap|density|dam-break|drop|fluid-pair --name NAME --out DIR [flags]
// Writes DIR/energy.csv (t, ke_fluid, ke_grains, ke, energy) and DIR/result.json with the outcome:
//   stable          the run reached its end time, every state was finite (checked here after every step, not
//                   only by the library), the total energy never rose above its start by more than the
//                   tolerance (1 % of E_ref for DEM, 5 % for the fluid), and the kinetic energy stayed below E_ref
//   ENERGY GAIN     finished and finite, but the energy bound failed
//   stopped         demps::NumericalFailure (message, step, time, particle recorded)
//   refused         demps::InvalidParameter before the run
//   SILENT GARBAGE  a non-finite state seen here that the library did not report
//   error           any other exception
// The exit status is 0 whenever result.json was written; a non-zero status is a failure of the driver itself.
#include "coupled_cases.hpp"
#include "dem_cases.hpp"
#include "fluid_cases.hpp"
#include "monitor.hpp"
#include "options.hpp"

#include <demps/core/parallel.hpp>
#include <demps/core/timer.hpp>
#include <demps/io/cli.hpp>
#include <demps/io/run_main.hpp>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <limits>
#include <thread>

using namespace stability;

namespace {

/// Checks of the harness itself (scripts/stability_table.sh must report them as SILENT GARBAGE, CRASH, HANG).
void self_test(const Options& o, Result& r, EnergyRecord& rec) {
  if (o.self_test == "segv") std::raise(SIGSEGV);
  if (o.self_test == "hang")
    for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
  // nan: a small DEM scene; one grain's velocity is overwritten with NaN between two steps, where only the
  // driver's own check can see it
  DemGrains g(demps::Box<3, double>(V3::Zero(), V3(0.1, 0.1, 0.1)), {}, dem_law(1e4));
  g.add_plane(demps::dem::Plane<3, double>(V3::Zero(), V3::UnitZ()));
  g.add(V3(0.05, 0.05, 0.01), 0.00175, 1540.0);
  g.setup();
  r.metric("e_ref", dem_energy(g));
  for (int k = 0; k < 20; ++k) {
    g.step();
    if (k == 10) g.storage().get<demps::dem::field::Velocity>()[0][2] = std::numeric_limits<double>::quiet_NaN();
    require_finite_grains(g, g.time());
    rec.add(g.time(), 0, double(g.kinetic_energy()), dem_energy(g));
  }
}

void run_case(const Options& o, Result& r, EnergyRecord& rec) {
  if (!o.self_test.empty()) self_test(o, r, rec);
  else if (o.kind == "dem-stiffness") case_dem_stiffness(o, r, rec);
  else if (o.kind == "overlap") case_overlap(o, r, rec);
  else if (o.kind == "density") case_density(o, r, rec);
  else if (o.kind == "dam-break") case_dam_break(o, r, rec);
  else if (o.kind == "drop") case_drop(o, r, rec);
  else case_fluid_pair(o, r, rec);
}

/// Energy-bound metrics over the record (also for a run that stopped: up to the failure).
void energy_metrics(Result& r, const EnergyRecord& rec) {
  if (rec.empty()) return;
  const double e_ref = r.metrics.count("e_ref") ? r.metrics["e_ref"] : 0.0;
  const double ke_max = rec.ke_max(), e0 = rec.energy_first();
  r.metric("ke_max", ke_max).metric("ke_end", rec.ke_last()).metric("energy_0", e0);
  r.metric("energy_gain_max", rec.energy_max() - e0).metric("energy_gain_max_time", rec.energy_max_time());
  r.metric("energy_end_change", rec.samples().back().energy - e0);
  r.metric("ke_end_over_max", ke_max > 0 ? rec.ke_last() / ke_max : 0.0);
  if (e_ref > 0) {
    r.metric("ke_max_over_ref", ke_max / e_ref);
    r.metric("gain_over_ref", (rec.energy_max() - e0) / e_ref);
    r.metric("end_change_over_ref", (rec.samples().back().energy - e0) / e_ref);
  }
}

int run(int argc, char** argv) {
  Options o;
  demps::io::CommandLine cli("stability_case", "one case of the stability table (docs/results/stability.md)");
  cli.add("--case", o.kind, "the case").one_of({"dem-stiffness", "overlap", "density", "dam-break", "drop", "fluid-pair"});
  cli.add("--name", o.name, "row name");
  cli.add("--out", o.out, "output directory");
  cli.add("--variant", o.variant, "fluid-pair: fluid scheme").one_of({"enhanced", "standard"});
  cli.add("--mode", o.mode, "overlap: initial-overlap policy").one_of({"refuse", "relax"});
  cli.add("--k", o.k, "grain contact stiffness [N/m]").greater_than(0.0).at_most(1e12);
  cli.add("--s", o.s, "grain specific density").greater_than(0.0).at_most(100.0);
  cli.add("--dt-factor", o.dt_factor, "fluid dt / automatic dt").greater_than(0.0).at_most(100.0);
  cli.add("--l0", o.l0, "fluid spacing [m] (0: case default)").at_least(0.0).at_most(1.0);
  cli.add("--end-time", o.end_time, "simulated time [s] (0: case default)").at_least(0.0).at_most(100.0);
  cli.add("--overlap", o.overlap, "overlap: initial overlap / radius").at_least(0.0).at_most(2.0);
  cli.add("--sep", o.sep, "fluid-pair: separation / l0").at_least(0.0).at_most(1.0);
  cli.add("--coincident", o.coincident, "overlap: one more grain exactly at another's centre");
  cli.add("--no-pair", o.no_pair, "fluid-pair: control run without the extra particle");
  cli.add("--no-grain", o.no_grain, "density: control run without the grain");
  cli.add("--grains", o.grains, "dem-stiffness: number of grains").range(2, 100000);
  cli.add("--dim", o.dim, "density, drop: spatial dimension").range(2, 3);
  cli.add("--self-test", o.self_test, "harness check instead of a case: nan (a NaN the library never sees), segv, hang")
      .one_of({"", "nan", "segv", "hang"});
  if (cli.parse(argc, argv) == demps::io::ParseResult::help) return 0;
  if (o.end_time == 0 && (o.kind == "dem-stiffness" || o.kind == "overlap")) o.end_time = o.kind == "overlap" ? 0.1 : 0.02;
  std::filesystem::create_directories(o.out);

  Result r;
  r.name = o.name.empty() ? o.kind : o.name;
  r.group = o.kind;
  const bool dem_only = o.kind == "dem-stiffness" || o.kind == "overlap";
  r.dim = dem_only ? "3" : ((o.kind == "density" || o.kind == "drop") ? std::to_string(o.dim) : "2");
  r.metric("threads", demps::parallel::max_threads());
  EnergyRecord rec;
  demps::Stopwatch wall;
  const double tolerance = dem_only ? 0.01 : 0.05;
  r.metric("gain_tolerance", tolerance);
  try {
    run_case(o, r, rec);
    energy_metrics(r, rec);
    const double gain = r.metrics.count("gain_over_ref") ? r.metrics["gain_over_ref"] : 1e300;
    const double ke = r.metrics.count("ke_max_over_ref") ? r.metrics["ke_max_over_ref"] : 1e300;
    if (gain <= tolerance && ke <= 1 + tolerance) {
      r.outcome = "stable";
    } else {
      r.outcome = "ENERGY GAIN";
      r.diagnostic = fmt::format("energy gain {:.3g} x E_ref (tolerance {}), KE max {:.3g} x E_ref", gain, tolerance, ke);
    }
  } catch (const SilentGarbage& e) {
    r.outcome = "SILENT GARBAGE";
    r.diagnostic = e.what();
  } catch (const demps::NumericalFailure& e) {
    r.outcome = "stopped";
    r.diagnostic = std::string("NumericalFailure: ") + e.what();
    r.metric("fail_step", double(e.step())).metric("fail_time", e.time()).metric("fail_particle", double(e.particle()));
  } catch (const demps::InvalidParameter& e) {
    r.outcome = "refused";
    r.diagnostic = std::string("InvalidParameter: ") + e.what();
  } catch (const std::exception& e) {
    r.outcome = "error";
    r.diagnostic = std::string("exception: ") + e.what();
  }
  if (r.outcome != "stable" && r.outcome != "ENERGY GAIN") energy_metrics(r, rec);
  r.metric("wall_seconds", wall.seconds());
  rec.write(std::filesystem::path(o.out) / "energy.csv");
  r.write(std::filesystem::path(o.out) / "result.json");
  fmt::print("{}: {}{}{}\n", r.name, r.outcome, r.diagnostic.empty() ? "" : " - ", r.diagnostic);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return demps::io::run_main(argc, argv, run); }
