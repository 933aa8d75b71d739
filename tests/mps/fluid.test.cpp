// The fluid step end to end: invariants at rest, the start of the hydrostatic tank, refusals of bad input
// and the diagnostics of a run that goes bad. (Long hydrostatic and dam-break runs are examples whose
// numbers are in docs/results/mps.md.)
#include "tank_fixture.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace demps;

TEMPLATE_TEST_CASE("fluid at rest without gravity stays exactly at rest", "[mps][fluid]",
                   (mps::StandardFluid<2, double>), (mps::HlHsEcsFluid<2, double>), (mps::HlHsEcsDsFluid<2, double>),
                   (mps::EnhancedFluid<2, double>), (mps::EnhancedFluid<3, double>)) {
  constexpr int D = TestType::dim;
  test::Tank<TestType> tank(D == 2 ? 0.1 : 0.06, D == 2 ? 0.05 : 0.04, 0.01, 0.0);
  for (int k = 0; k < 20; ++k) tank.fluid.step();
  for (const auto& u : tank.fluid.particles().template get<field::Velocity>()) CHECK(u.norm() == 0.0);
  // The lattice at rest has n <= n0 everywhere, so the standard source pulls (clamped to 0); HS sees no flow.
  for (double p : tank.fluid.particles().template get<field::Pressure>()) CHECK(p == 0.0);
}

TEMPLATE_TEST_CASE("hydrostatic tank: the first steps give the bottom wall rho g H", "[mps][fluid][hydrostatic]",
                   (mps::HlHsEcsFluid<2, double>), (mps::HlHsEcsDsFluid<2, double>), (mps::EnhancedFluid<2, double>),
                   (mps::EnhancedFluid<3, double>)) {
  // HS-based sources see the fall of the first step against the bottom and build the hydrostatic field at
  // once (the standard source needs the column to compress first, so it is not in this list). Long-run
  // behaviour (noise, drift, stability) is measured by examples/hydrostatic and reported, not asserted here.
  constexpr int D = TestType::dim;
  test::Tank<TestType> tank(D == 2 ? 0.2 : 0.08, 0.1, 0.01);
  double sum = 0;
  const int steps = 5;
  for (int k = 0; k < steps; ++k) {
    tank.fluid.step();
    sum += tank.probe_pressure() / tank.rho_g_h;
  }
  INFO(TestType::variant() << " " << D << "D: mean p_bottom/(rho g H) over " << steps << " steps = " << sum / steps);
  CHECK(sum / steps == Approx(1.0).epsilon(0.1));
  CHECK(tank.fluid.ppe_stats().failures == 0);
}

TEST_CASE("fluid refuses bad parameters and bad particles before the first step", "[mps][fluid][errors]") {
  using F = mps::EnhancedFluid<2, double>;
  const Box<2, double> box(Vec<2, double>(0, 0), Vec<2, double>(1, 1));
  F::Params p;
  p.l0 = 0.02;
  auto bad = [&](auto change) {
    F::Params q = p;
    change(q);
    return q;
  };
  CHECK_THROWS_WITH(F(box, bad([](auto& q) { q.density = -1000; })), Catch::Contains("density"));
  CHECK_THROWS_WITH(F(box, bad([](auto& q) { q.l0 = std::nan(""); })), Catch::Contains("l0"));
  CHECK_THROWS_WITH(F(box, bad([](auto& q) { q.dt_max = 0; })), Catch::Contains("dt_max"));
  CHECK_THROWS_WITH(F(box, bad([](auto& q) { q.viscosity = -1e-3; })), Catch::Contains("viscosity"));
  CHECK_THROWS_WITH(F(box, bad([](auto& q) { q.alpha_ds = 1.5; })), Catch::Contains("alpha_ds"));
  CHECK_THROWS_WITH(F(box, bad([](auto& q) { q.re_over_l0 = 0.5; })), Catch::Contains("re_over_l0"));
  CHECK_THROWS_WITH(F(box, bad([](auto& q) { q.gravity[1] = std::numeric_limits<double>::infinity(); })),
                    Catch::Contains("gravity"));
  CHECK_THROWS_WITH(F(box, bad([](auto& q) { q.source_relaxation = 0; })), Catch::Contains("source_relaxation"));
  // a relaxation only the standard source has: refused for HS by name, taken by the standard variant
  CHECK_THROWS_WITH(F(box, bad([](auto& q) { q.source_relaxation = 0.2; })),
                    Catch::Contains("source_relaxation") && Catch::Contains("HS source has no relaxation"));
  using S = mps::StandardFluid<2, double>;
  S::Params ps;
  ps.l0 = 0.02;
  ps.re_over_l0 = 2.1;
  ps.source_relaxation = 0.2;
  CHECK_NOTHROW(S(box, ps));
  // alpha_DS without a stabilisation would be read by nothing: refused by name, before anything is built;
  // taken by the DS fluid and by the standard fluid's collision model (both set d_ij = alpha_DS l0)
  auto with_alpha = [&](auto params) {
    params.l0 = 0.02;
    params.alpha_ds = 0.7;
    return params;
  };
  using H = mps::HlHsEcsFluid<2, double>;
  CHECK_THROWS_WITH(H::validate(with_alpha(H::Params{})),
                    Catch::Contains("alpha_ds") && Catch::Contains("no stabilisation is composed"));
  CHECK_THROWS_WITH(H(box, with_alpha(H::Params{})), Catch::Contains("alpha_ds"));
  CHECK_THROWS_WITH(S(box, [&] {
                      auto q = with_alpha(S::Params{});
                      q.re_over_l0 = 2.1;
                      return q;
                    }()),
                    Catch::Contains("alpha_ds"));
  CHECK_NOTHROW(H(box, [&] {
    auto q = with_alpha(H::Params{});
    q.alpha_ds = H::Params{}.alpha_ds;  // the default, set explicitly, is no refusal
    return q;
  }()));
  CHECK(F(box, with_alpha(F::Params{})).courant() == Approx(0.3));  // eq. (17): 1 - alpha_DS
  using C = mps::StandardCmFluid<2, double>;
  CHECK_NOTHROW(C::validate([&] {
    auto q = with_alpha(C::Params{});
    q.re_over_l0 = 2.1;
    return q;
  }()));
  F empty(box, p);
  CHECK_THROWS_WITH(empty.initialize(), Catch::Contains("fluid particles"));
  F outside(box, p);
  outside.add(Vec<2, double>(0.5, 0.5), mps::ParticleKind::Fluid);
  outside.add(Vec<2, double>(1.5, 0.5), mps::ParticleKind::Fluid);
  CHECK_THROWS_WITH(outside.initialize(), Catch::Contains("particle 1 position"));
}

TEST_CASE("the wall-velocity names round-trip and anything else is refused by name", "[mps][fluid][errors]") {
  for (auto w : {mps::WallVelocity::zero, mps::WallVelocity::extrapolated})
    CHECK(mps::wall_velocity_from_name(mps::wall_velocity_name(w)) == w);
  CHECK(mps::wall_velocity_name(mps::WallVelocity::extrapolated) == "extrapolated");
  CHECK_THROWS_WITH(mps::wall_velocity_from_name("slip", "--wall-velocity"),
                    Catch::Contains("--wall-velocity") && Catch::Contains("zero or extrapolated"));
}

TEST_CASE("the walls' extrapolated velocities are the same sums on one thread and on two", "[mps][fluid][threads]") {
  using F = mps::EnhancedFluid<3, double>;
  const double l0 = 0.02;
  const int threads = parallel::max_threads();
  std::vector<std::vector<Vec<3, double>>> seen;
  for (int nt : {1, 2}) {
    parallel::set_threads(nt);
    test::Tank<F> tank(8 * l0, 5 * l0, l0, 0.0);
    // a sheared, swirling start, so every wall particle sees a different mean
    auto& u = tank.fluid.particles().template get<field::Velocity>();
    const auto& x = tank.fluid.particles().template get<field::Position>();
    const auto& kind = tank.fluid.particles().template get<mps::field::Kind>();
    for (std::size_t i = 0; i < u.size(); ++i)
      if (kind[i] == std::uint8_t(mps::ParticleKind::Fluid))
        u[i] = Vec<3, double>(std::sin(31 * x[i][2]), std::cos(17 * x[i][0]), 0.1 * std::sin(23 * x[i][1]));
    tank.fluid.step();
    seen.push_back(tank.fluid.viscous_velocities());
  }
  parallel::set_threads(threads);
  REQUIRE(seen[0].size() > 0);
  CHECK(seen[0] == seen[1]);
  // the walls carry something: a non-zero mean behind every face the fluid touches
  double largest = 0;
  for (const auto& v : seen[0]) largest = std::max(largest, v.norm());
  CHECK(largest > 0.1);
}

TEST_CASE("a run that goes bad stops with what, when and which particle", "[mps][fluid][errors]") {
  using F = mps::EnhancedFluid<2, double>;
  test::Tank<F> tank(0.1, 0.05, 0.01);
  tank.fluid.step();
  auto& u = tank.fluid.particles().get<field::Velocity>();
  const auto& kind = tank.fluid.particles().get<mps::field::Kind>();
  std::size_t victim = 0;
  while (kind[victim] != std::uint8_t(mps::ParticleKind::Fluid)) ++victim;
  const auto id = tank.fluid.particles().get<field::Id>()[victim];
  u[victim][0] = std::numeric_limits<double>::quiet_NaN();
  try {
    tank.fluid.step();
    FAIL("no failure reported");
  } catch (const NumericalFailure& e) {
    CHECK(e.step() == 2);
    CHECK(e.time() > 0.0);
    CHECK(e.particle() == id);
  }
}

TEST_CASE("DS inside the fluid step acts on the end-of-step separation, not on the predicted one twice",
          "[mps][fluid][ds]") {
  // Two isolated fluid particles (both free-surface, so p = 0 and the step is prediction + DS only), no
  // gravity, no viscosity. By the time DS runs the predictor has already moved them by dt u*, so what DS
  // must judge is r*_ij + dt (u - u*)_ij. Before the fix the fluid passed u, counting dt u* twice.
  using F = mps::HlHsEcsDsFluid<2, double>;
  const double l0 = 0.01;
  F::Params p;
  p.l0 = l0;
  p.viscosity = 0;
  p.dt_max = 0.01;  // the Courant bound 0.2 l0 / 0.05 = 0.04 s does not bind: dt = 0.01 s
  const double d_ij = p.alpha_ds * l0;
  auto run_pair = [&](double start, double speed) {
    F f(Box<2, double>(Vec<2, double>(-0.1, -0.1), Vec<2, double>(0.1, 0.1)), p);
    f.add(Vec<2, double>(-start / 2, 0), mps::ParticleKind::Fluid, Vec<2, double>(speed, 0));
    f.add(Vec<2, double>(start / 2, 0), mps::ParticleKind::Fluid, Vec<2, double>(-speed, 0));
    const double dt = f.step();
    REQUIRE(dt == Approx(0.01));
    const auto& x = f.particles().get<field::Position>();
    return (x[1] - x[0]).norm();
  };
  // Closing by 2 * 0.05 * 0.01 = 0.1 l0 from 0.95 l0: ends at 0.85 l0 > d_ij = 0.8 l0, so DS must not act
  // (the old call predicted 0.75 l0 and pushed the pair to 0.9 l0).
  CHECK(run_pair(0.95 * l0, 0.05) == Approx(0.85 * l0).epsilon(1e-12));
  // From 0.85 l0 the same closing would end at 0.75 l0 < d_ij: DS stops the pair exactly at d_ij.
  CHECK(run_pair(0.85 * l0, 0.05) == Approx(d_ij).epsilon(1e-12));
}

TEST_CASE("the fluid's rebuilt neighbour list leaves dummy rows empty and keeps every pair of the others",
          "[mps][fluid][neighbor]") {
  // A 2D tank whose water starts sheared (u = 0.3 m/s z / H): it moves, so the list is rebuilt. No step
  // reads a dummy's row, so the rebuilds leave them empty; a fluid or wall row must still hold every
  // particle within re at the current positions (the skin's promise), found here by brute force.
  using F = mps::EnhancedFluid<2, double>;
  test::Tank<F> tank(0.1, 0.06, 0.005);
  auto& x = tank.fluid.particles().template get<field::Position>();
  auto& u = tank.fluid.particles().template get<field::Velocity>();
  const auto& kind = tank.fluid.particles().template get<mps::field::Kind>();
  for (std::size_t i = 0; i < x.size(); ++i)
    if (kind[i] == std::uint8_t(mps::ParticleKind::Fluid)) u[i] = Vec<2, double>(0.3 * x[i][1] / 0.06, 0);
  for (int k = 0; k < 40; ++k) tank.fluid.step();
  REQUIRE(tank.fluid.list_builds() > 2);
  const auto& list = tank.fluid.neighbors();
  const double re = tank.fluid.kernel().radius();
  const auto& box = tank.fluid.box();
  std::size_t dummies = 0, rows_checked = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto row = list.of(Index(i));
    if (kind[i] == std::uint8_t(mps::ParticleKind::Dummy)) {
      ++dummies;
      REQUIRE(row.empty());
      continue;
    }
    ++rows_checked;
    for (std::size_t j = 0; j < x.size(); ++j)
      if (j != i && box.nearest_image(Vec<2, double>(x[j] - x[i])).norm() < re)
        REQUIRE(std::find(row.begin(), row.end(), Index(j)) != row.end());
  }
  CHECK(dummies > 100);
  CHECK(rows_checked > 100);
}

TEST_CASE("the walls' kept pairs give the walls' velocity of the current list after rebuilds", "[mps][fluid]") {
  // extrapolate_wall_velocity keeps each thread's (fluid, wall) pairs from one list build to the next.
  // After steps with rebuilds, the walls' velocities must still be -sum_f w u_f / sum_f w over the fluid
  // particles within re now, recomputed here by brute force.
  using F = mps::EnhancedFluid<3, double>;
  const double l0 = 0.02;
  test::Tank<F> tank(8 * l0, 5 * l0, l0, 9.81);
  test::stir(tank, Vec<3, double>(0.4, 0.3, 0.1));
  for (int k = 0; k < 30; ++k) tank.fluid.step();
  REQUIRE(tank.fluid.list_builds() > 3);
  // The velocities the next prediction extrapolates from are this state's; step once more and compare
  // with the state it started from.
  const auto fs = tank.fluid.particles();  // a copy: the state at the start of the step
  tank.fluid.step();
  const auto& x = fs.template get<field::Position>();
  const auto& u = fs.template get<field::Velocity>();
  const auto& kind = fs.template get<mps::field::Kind>();
  const auto& id = fs.template get<field::Id>();
  const auto& k = tank.fluid.kernel();
  // viscous_velocities() is in the order of the step (after its sort, if it sorted): match by id
  const auto& seen_by_index = tank.fluid.viscous_velocities();
  const auto& id_after = tank.fluid.particles().template get<field::Id>();
  std::vector<Vec<3, double>> seen(x.size());
  for (std::size_t i = 0; i < id_after.size(); ++i) {
    const auto at = std::size_t(std::find(id.begin(), id.end(), id_after[i]) - id.begin());
    REQUIRE(at < x.size());
    seen[at] = seen_by_index[i];
  }
  std::size_t walls_with_fluid = 0;
  double worst = 0;
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (kind[j] == std::uint8_t(mps::ParticleKind::Fluid)) continue;
    Vec<3, double> s = Vec<3, double>::Zero();
    double w = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (kind[i] != std::uint8_t(mps::ParticleKind::Fluid)) continue;
      const double r = tank.fluid.box().nearest_image(x[j] - x[i]).norm();
      if (r > 0 && r < k.radius()) {
        s += k.w(r) * u[i];
        w += k.w(r);
      }
    }
    const Vec<3, double> want = w > 0 ? Vec<3, double>(-s / w) : Vec<3, double>::Zero();
    worst = std::max(worst, (seen[j] - want).norm());
    walls_with_fluid += w > 0 ? 1 : 0;
  }
  CHECK(walls_with_fluid > 100);
  CHECK(worst < 1e-12);
}
