// Long run (label: validation): one grain (d = 3.5 mm) settling in still water in a 3D tank at the paper's
// resolution l0 = d, against Ferguson & Church (2004) (0.233 m/s for s = 1.54), and a neutrally buoyant
// grain that must stay put. The target is 10 %; at l0 = d the coupling resolves no wake, so this measures
// how far the paper's resolution is from the reference (docs/results/sheetflow.md has the numbers and the
// l0/d dependence).
#include "../coupling/coupled_tank.hpp"

#include <catch2/catch.hpp>

using namespace demps;

namespace {
struct Fall {
  double terminal = 0, drift = 0, max_disp = 0;
};

Fall settle(double s, double end_time) {
  const double d = 0.0035;
  test::CoupledTank<3, coupling::VolumeFraction, dem::FreeRotation> c(d, 10 * d, 40 * d);
  const Vec<3, double> x0(5 * d, 5 * d, 34 * d);
  c.solver.grains().add(x0, d / 2, s * 1000);
  std::vector<double> z, w;
  Fall f;
  c.solver.run_until(end_time, [&](const auto& sv) {
    const auto& gs = sv.grains().storage();
    z.push_back(gs.template get<dem::field::Position>()[0][2]);
    w.push_back(gs.template get<dem::field::Velocity>()[0][2]);
    f.max_disp = std::max(f.max_disp, (gs.template get<dem::field::Position>()[0] - x0).norm() / d);
  });
  const auto settled = coupling::settled_speed<double>(z, w, x0[2], d);  // as examples/settling
  if (settled.samples >= 4) {
    f.terminal = settled.speed;
    f.drift = settled.drift;
  }
  return f;
}
}  // namespace

TEST_CASE("settling velocity of the paper's grain at l0 = d", "[validation][coupling][settling]") {
  const double ref = coupling::FergusonChurch<double>{}(0.0035, 1.54, 1e-6, 9.81);
  const Fall f = settle(1.54, 0.8);
  INFO("terminal velocity " << f.terminal << " m/s, reference " << ref << " m/s (" << 100 * (f.terminal / ref - 1)
                            << " %), drift over the window " << 100 * f.drift << " %");
  CHECK(f.terminal > 0);
  CHECK(std::abs(f.drift) < 0.15);                    // it has reached a terminal velocity
  CHECK(f.terminal == Approx(ref).epsilon(0.10));      // the target (missed at l0 = d, see the header)
}

TEST_CASE("a neutrally buoyant grain stays at rest in 3D", "[validation][coupling][settling]") {
  const Fall f = settle(1.0, 0.5);
  INFO("largest displacement " << f.max_disp << " d");
  CHECK(f.max_disp < 0.25);
}
