// Long run (label: validation): one grain (d = 3.5 mm) settling in still water in a 3D tank at the paper's
// resolution l0 = d, against Ferguson & Church (2004) (0.233 m/s for s = 1.54), and a neutrally buoyant
// grain that must stay put. The target is 10 %; at l0 = d the coupling resolves no wake, so this measures
// how far the paper's resolution is from the reference (docs/results/sheetflow.md has the numbers and the
// l0/d dependence). As in examples/settling, the water first relaxes alone from its initial lattice (the
// column sinks by about l0 over the first second) and the grain is released into it afterwards.
#include "../coupling/coupled_tank.hpp"

#include <demps/diagnostics/tracer_cloud.hpp>

#include <catch2/catch.hpp>

using namespace demps;

namespace {
struct Fall {
  double terminal = 0, drift = 0, max_disp = 0, max_disp_from_fluid = 0;
};

constexpr double kD = 0.0035, kSettle = 1.0;

/// The grain released at kSettle into the enhanced fluid; max_disp_from_fluid follows the mean position of
/// the fluid particles that started within 1.5 d of the grain's centre.
Fall settle(double s, double fall_time) {
  test::CoupledTank<3, coupling::VolumeFraction, dem::FreeRotation, dem::FluidForcing, mps::EnhancedFluid<3, double>>
      c(kD, 10 * kD, 40 * kD);
  const Vec<3, double> x0(5 * kD, 5 * kD, 34 * kD);
  c.solver.fluid().initialize();
  c.solver.run_until(kSettle, [](const auto&) {});
  c.solver.grains().add(x0, kD / 2, s * 1000);

  const diagnostics::TracerCloud<3, double> near(c.solver.fluid().particles(), c.solver.fluid().box(), x0, 1.5 * kD);
  REQUIRE(near.size() >= 8);

  std::vector<double> z, w;
  Fall f;
  c.solver.run_until(kSettle + fall_time, [&](const auto& sv) {
    const auto& gs = sv.grains().storage();
    const Vec<3, double> xg = gs.template get<dem::field::Position>()[0];
    z.push_back(xg[2]);
    w.push_back(gs.template get<dem::field::Velocity>()[0][2]);
    f.max_disp = std::max(f.max_disp, (xg - x0).norm() / kD);
    f.max_disp_from_fluid = std::max(f.max_disp_from_fluid, ((xg - x0) - near.displacement(sv.fluid().particles())).norm() / kD);
  });
  const auto settled = coupling::settled_speed<double>(z, w, x0[2], kD);  // as examples/settling
  if (settled.samples >= 4) {
    f.terminal = settled.speed;
    f.drift = settled.drift;
  }
  return f;
}
}  // namespace

TEST_CASE("settling velocity of the paper's grain at l0 = d", "[validation][coupling][settling]") {
  const double ref = coupling::FergusonChurch<double>{}(kD, 1.54, 1e-6, 9.81);
  const Fall f = settle(1.54, 0.8);
  INFO("terminal velocity " << f.terminal << " m/s, reference " << ref << " m/s (" << 100 * (f.terminal / ref - 1)
                            << " %), drift over the window " << 100 * f.drift << " %");
  CHECK(f.terminal > 0);
  CHECK(std::abs(f.drift) < 0.15);                    // it has reached a terminal velocity
  CHECK(f.terminal == Approx(ref).epsilon(0.10));      // the target (missed at l0 = d, see the header)
}

TEST_CASE("a neutrally buoyant grain stays at rest in 3D", "[validation][coupling][settling]") {
  const Fall f = settle(1.0, 0.5);
  // The criterion. It fails (0.59 d on 2026-12-13) because the water itself is not at rest: the
  // enhanced fluid in this 3D tank keeps an rms velocity of 1.1-1.4 cm/s for any dt from 0.7 to 2.8 ms, and
  // the grain goes with it (docs/results/sheetflow.md, "Neutral buoyancy"); the INFO line shows both.
  // Measured 2026-12-13 (session 7): 0.63 d; relative to the mean of the 9 fluid particles that started
  // within 1.5 d of it, 0.43 d (0.41 d for the 8 within 1.25 d, 0.56 d for the 110 within 3 d). So the
  // grain does not simply go with its neighbours either; that is not asserted because no criterion for
  // it is settled (the 8 particles' mean is itself a noisy proxy of the water the grain overlaps).
  INFO("largest displacement " << f.max_disp << " d; relative to the mean of the fluid particles that started "
       "around it " << f.max_disp_from_fluid << " d");
  CHECK(f.max_disp < 0.25);
}
