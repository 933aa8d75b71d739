// The grain solver: inclines, energy over many collisions, periodic contacts and history across re-sorting,
// initial overlaps, stiffness range, time-step refusal, sub-stepping, force split and determinism.
#include <catch2/catch.hpp>
#include <demps/dem.hpp>

#include <Eigen/Cholesky>

#include <cmath>
#include <map>
#include <numbers>
#include <algorithm>
#include <random>

using namespace demps;
using namespace demps::dem;
namespace df = demps::dem::field;

namespace {
constexpr double R = 0.00175, RHO = 1540, G = 9.81;

template <int D, class Rot>
double incline_acceleration(double theta_deg, double mu) {
  typename LinearSpringDashpot<>::template bind<D, double>::Parameters lp;
  lp.stiffness = 1e4;
  lp.restitution = 0.3;
  lp.friction.mu = mu;
  InclineSetup s;
  s.theta_deg = theta_deg;
  const InclineResult r = run_incline<D, double, LinearSpringDashpot<>, Rot>(s, lp);
  REQUIRE(r.on_plane);  // it stays on the plane
  return r.acceleration;
}
}  // namespace

TEMPLATE_TEST_CASE_SIG("incline: rolling, sliding and locked accelerations within 1 %", "[dem][incline]", ((int D), D),
                       2, 3) {
  const double beta = D == 2 ? 0.5 : 0.4;  // I = beta m r^2
  const int threads = parallel::max_threads();
  parallel::set_threads(1);  // one grain: parallel regions would only cost
  const double mu = 0.3;
  for (double theta : {10.0, 25.0, 45.0, 60.0}) {
    const double th = theta * std::numbers::pi / 180;
    const bool rolls = std::tan(th) <= mu * (1 + beta) / beta;  // 3.5 mu in 3D, 3 mu in 2D
    const double a_free = rolls ? G * std::sin(th) / (1 + beta) : G * (std::sin(th) - mu * std::cos(th));
    const double a_free_sim = incline_acceleration<D, FreeRotation>(theta, mu);
    INFO("theta " << theta << " rolls " << rolls << " expected " << a_free << " measured " << a_free_sim);
    CHECK(a_free_sim == Approx(a_free).epsilon(0.01));
    if (std::tan(th) > mu) {  // locked rotation always slides (and sticks below the friction angle)
      const double a_locked = G * (std::sin(th) - mu * std::cos(th));
      const double a_locked_sim = incline_acceleration<D, LockedRotation>(theta, mu);
      INFO("locked: expected " << a_locked << " measured " << a_locked_sim);
      CHECK(a_locked_sim == Approx(a_locked).epsilon(0.01));
    }
  }
  CHECK(std::abs(incline_acceleration<D, LockedRotation>(10.0, mu)) < 1e-3 * G);  // tan 10 deg < mu: sticks
  parallel::set_threads(threads);
}

TEST_CASE("e = 1, mu = 0: energy conserved to 1e-6 over many collisions", "[dem][energy]") {
  // 300 collisions here (fast under sanitizers); tests/validation/dem_impact_sweep.test.cpp runs 1000
  // two grains on a periodic axis meet head-on, part, and meet again through the boundary
  using Gr = Grains<3, double, LinearSpringDashpot<>, FreeRotation>;
  // two grains: one thread (a parallel region per list rebuild costs more than the whole step here)
  const int threads = parallel::max_threads();
  parallel::set_threads(1);
  GrainsParameters<3, double> p;
  p.gravity.setZero();
  p.dt_ratio = 500;  // the drift is a random walk of O((omega dt)^2) per collision: 5e-5 at t_c/50 (docs/results/dem.md)
  p.skin = 0.1 * R;
  Gr::LawParameters lp;
  lp.restitution = 1.0;
  lp.friction.mu = 0.0;
  const double L = 4.2 * R;  // the smallest period the list allows: short flights between collisions
  Gr g(Box<3, double>(Vec<3, double>(-L / 2, -L, -L), Vec<3, double>(L / 2, L, L), {true, false, false}), p, lp);
  g.add(Vec<3, double>(-1.05 * R, 0, 0), R, RHO, Vec<3, double>(3, 0, 0));
  g.add(Vec<3, double>(1.05 * R, 0, 0), R, RHO, Vec<3, double>(-3, 0, 0));
  g.setup();
  const double e0 = g.kinetic_energy();
  while (g.collisions() < 300 || g.contacts() > 0) g.step();
  const double e1 = g.kinetic_energy();
  INFO("collisions " << g.collisions() << " steps " << g.steps() << " relative change " << (e1 - e0) / e0);
  CHECK(std::abs(e1 - e0) <= 1e-6 * e0);
  // each collision counted once globally and once for each grain
  CHECK(g.storage().get<df::Collisions>()[0] == g.collisions());
  CHECK(g.storage().get<df::Collisions>()[1] == g.collisions());
  parallel::set_threads(threads);
}

TEST_CASE("a sticking contact across a periodic boundary keeps its history", "[dem][periodic]") {
  // A grain pressed sideways against a fixed one while both sit on a plane: the same scene in the middle of
  // the box and straddling the periodic boundary must give the same tangential spring and trajectory.
  using Gr = Grains<3, double, LinearSpringDashpot<>, FreeRotation>;
  auto run = [](double shift) {
    GrainsParameters<3, double> p;
    p.gravity = Vec<3, double>(0.5, 0.3, -G);
    p.skin = 0.1 * R;
    p.sort_every = 1;
    Gr::LawParameters lp;
    lp.friction.mu = 0.5;
    const double L = 12 * R;
    Gr g(Box<3, double>(Vec<3, double>(0, 0, -L), Vec<3, double>(L, L, L), {true, true, false}), p, lp);
    g.add_plane(Plane<3, double>(Vec<3, double>::Zero(), Vec<3, double>::UnitZ()));
    g.add(Vec<3, double>(shift + 1.995 * R, 0.5 * R, R), R, RHO);
    g.add(Vec<3, double>(shift, 0.5 * R, R), R, RHO, Vec<3, double>::Zero(), true);
    for (int k = 0; k < 3000; ++k) g.step();
    const auto& id = g.storage().get<df::Id>();
    const std::size_t i = id[0] == 0 ? 0 : 1;
    const Vec<3, double> x = g.storage().get<df::Position>()[i];
    return std::pair{x, g.rebuilds()};
  };
  const auto [mid, rebuilds_mid] = run(6 * R);
  const auto [edge, rebuilds_edge] = run(0.0);  // the fixed grain sits on the boundary x = 0
  const Box<3, double> box(Vec<3, double>(0, 0, -12 * R), Vec<3, double>(12 * R, 12 * R, 12 * R), {true, true, false});
  const Vec<3, double> d = box.minimum_image(Vec<3, double>((mid - Vec<3, double>(6 * R, 0, 0)) - edge));
  INFO("difference " << d.norm() << " rebuilds " << rebuilds_mid << " " << rebuilds_edge);
  CHECK(d.norm() < 1e-9 * R);
  CHECK(rebuilds_edge > 1);
}

TEST_CASE("history survives re-sorting: sorting every rebuild gives the same settled pile", "[dem][history]") {
  using Gr = Grains<3, double, LinearSpringDashpot<>, FreeRotation>;
  auto run = [](int sort_every) {
    GrainsParameters<3, double> p;
    p.skin = 0.05 * R;  // many rebuilds
    p.sort_every = sort_every;
    Gr::LawParameters lp;
    lp.friction.mu = 0.4;
    lp.stiffness = 2e3;  // soft: a longer step, so the pile falls and settles in few steps
    const double L = 10 * R;
    Gr g(Box<3, double>(Vec<3, double>(0, 0, 0), Vec<3, double>(L, L, 30 * R), {true, true, false}), p, lp);
    g.add_plane(Plane<3, double>(Vec<3, double>::Zero(), Vec<3, double>::UnitZ()));
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Vec<3, double>> sites;
    for (int k = 0; k < 5; ++k)  // a loose lattice, jittered, falling
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
          sites.emplace_back((i + 0.5 + 0.05 * u(rng)) * 2.4 * R, (j + 0.5 + 0.05 * u(rng)) * 2.4 * R,
                             (k + 1) * 2.5 * R);
    std::shuffle(sites.begin(), sites.end(), rng);  // added out of cell order: the first sort permutes
    for (const auto& x : sites) g.add(x, R * (0.9 + 0.2 * u(rng)), RHO);
    for (int k = 0; k < 6000; ++k) g.step();
    std::size_t moved = 0;
    for (std::size_t i = 0; i < g.size(); ++i) moved += g.storage().get<df::Id>()[i] != std::int64_t(i);
    if (sort_every > 0) CHECK(moved > 40);
    std::map<std::int64_t, Vec<3, double>> by_id;
    for (std::size_t i = 0; i < g.size(); ++i) by_id[g.storage().get<df::Id>()[i]] = g.storage().get<df::Position>()[i];
    return std::tuple{by_id, g.rebuilds(), g.history().lost()};
  };
  const auto [a, ra, la] = run(0);
  const auto [b, rb, lb] = run(1);
  double worst = 0;
  for (const auto& [id, x] : a) worst = std::max(worst, (x - b.at(id)).norm());
  INFO("rebuilds " << ra << " " << rb << " worst difference " << worst);
  CHECK(ra > 20);
  CHECK(la == 0);
  CHECK(lb == 0);
  CHECK(worst < 1e-6 * R);  // only summation order differs
}

TEST_CASE("initial overlaps are refused, or relaxed without an explosion", "[dem][overlap]") {
  using Gr = Grains<3, double, LinearSpringDashpot<>, LockedRotation>;
  const Box<3, double> box(Vec<3, double>::Constant(-0.02), Vec<3, double>::Constant(0.02));
  GrainsParameters<3, double> p;
  p.gravity.setZero();
  {
    Gr g(box, p, {});
    g.add(Vec<3, double>(0, 0, 0), R, RHO);
    g.add(Vec<3, double>(1.2 * R, 0, 0), R, RHO);  // 0.8 R overlap
    CHECK_THROWS_WITH(g.setup(), Catch::Contains("initial overlap") && Catch::Contains("id 0 and id 1"));
  }
  p.initial_overlap = InitialOverlap::relax;
  Gr g(box, p, {});
  g.add(Vec<3, double>(0, 0, 0), R, RHO);
  g.add(Vec<3, double>(1.2 * R, 0, 0), R, RHO);
  g.add(Vec<3, double>(0.6 * R, 1.0 * R, 0), R, RHO);
  g.setup();
  CHECK(g.initial_overlaps() >= 2);
  CHECK(g.relax_sweeps() >= 1);
  const auto& x = g.storage().get<df::Position>();
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i + 1; j < 3; ++j) CHECK((x[i] - x[j]).norm() >= 2 * R * (1 - p.overlap_tolerance));
  for (int k = 0; k < 200; ++k) g.step();
  CHECK(g.kinetic_energy() < 1e-6);  // relaxed, not launched
}

TEST_CASE("stiffness 1e2 to 1e8 N/m: stable with the automatic dt", "[dem][stiffness]") {
  for (double k : {1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8}) {
    ImpactSetup<double> s;
    s.speed = 0.5;
    LinearSpringDashpotLaw<3, double, ConstantFriction>::Parameters lp;
    lp.stiffness = k;
    lp.restitution = 0.5;
    const auto r = run_impact<3, double, LinearSpringDashpot<>, LockedRotation>(s, lp);
    INFO("k = " << k << " dt " << r.dt << " e " << r.restitution);
    CHECK(r.restitution == Approx(0.5).epsilon(0.01));
    CHECK(r.collision_time / r.dt == Approx(50).epsilon(1e-9));
    // a small column resting on a plane stays at rest
    using Gr = Grains<3, double, LinearSpringDashpot<>, LockedRotation>;
    GrainsParameters<3, double> p;
    Gr g(Box<3, double>(Vec<3, double>(-0.01, -0.01, 0), Vec<3, double>(0.01, 0.01, 0.05)), p, lp);
    g.add_plane(Plane<3, double>(Vec<3, double>::Zero(), Vec<3, double>::UnitZ()));
    for (int i = 0; i < 5; ++i) g.add(Vec<3, double>(0, 0, R + 2 * R * i), R, RHO);
    for (int step = 0; step < 2000; ++step) g.step();
    const auto& x = g.storage().get<df::Position>();
    for (std::size_t i = 0; i < g.size(); ++i) CHECK(std::isfinite(x[i][2]));
    CHECK(g.contacts() == 4);
    CHECK(g.wall_contacts() == 1);
  }
}

TEST_CASE("a dt above t_c / min_dt_ratio is refused, naming dt and the collision time", "[dem][dt]") {
  using Gr = Grains<3, double, LinearSpringDashpot<>, LockedRotation>;
  GrainsParameters<3, double> p;
  p.dt = 1e-3;
  Gr g(Box<3, double>(Vec<3, double>::Constant(-0.01), Vec<3, double>::Constant(0.01)), p, {});
  g.add(Vec<3, double>::Zero(), R, RHO);
  CHECK_THROWS_WITH(g.setup(), Catch::Contains("'dt'") && Catch::Contains("collision time"));
  p.dt = 0;
  p.dt_ratio = 5;  // below min_dt_ratio
  CHECK_THROWS_WITH(Gr(Box<3, double>(), p, {}), Catch::Contains("dt_ratio"));
}

TEST_CASE("advance(dt_outer) takes whole sub-steps no longer than dt", "[dem][substep]") {
  using Gr = Grains<2, double, LinearSpringDashpot<>, FreeRotation>;
  GrainsParameters<2, double> p;
  Gr g(Box<2, double>(Vec<2, double>(-0.01, 0), Vec<2, double>(0.01, 0.02)), p, {});
  g.add_plane(Plane<2, double>(Vec<2, double>::Zero(), Vec<2, double>::UnitY()));
  g.add(Vec<2, double>(0, 0.01), R, RHO);
  g.setup();
  const double dt = g.dt(), outer = 7.3 * dt;
  CHECK(g.advance(outer) == 8);
  CHECK(g.time() == Approx(outer).epsilon(1e-12));
  CHECK(g.advance(2 * dt) == 2);
  // free fall: y = y0 - g t^2 / 2 (before touching the plane), velocity Verlet is exact for constant force
  CHECK(g.storage().get<df::Position>()[0][1] == Approx(0.01 - 0.5 * G * g.time() * g.time()).epsilon(1e-12));
}

TEST_CASE("force split: contact, gravity and an external force", "[dem][forces]") {
  using Gr = Grains<3, double, LinearSpringDashpot<>, FreeRotation, FluidForcing>;
  GrainsParameters<3, double> p;
  Gr g(Box<3, double>(Vec<3, double>(-0.01, -0.01, 0), Vec<3, double>(0.01, 0.01, 0.02)), p, {});
  g.add_plane(Plane<3, double>(Vec<3, double>::Zero(), Vec<3, double>::UnitZ()));
  g.add(Vec<3, double>(0, 0, R), R, RHO);        // resting on the plane
  g.add(Vec<3, double>(0.005, 0, 0.01), R, RHO);  // held up by an external force equal to its weight
  g.setup();
  auto& s = g.storage();
  s.get<df::ExternalForce>()[1] = -g.gravity_force(1);
  for (int k = 0; k < 20000; ++k) g.step();
  const double w = (g.gravity_force(0)).norm();
  CHECK(s.get<df::ContactForce>()[0][2] == Approx(w).epsilon(1e-3));
  CHECK((s.get<df::ContactForce>()[0] + g.gravity_force(0)).norm() < 1e-3 * w);
  CHECK(s.get<df::Position>()[1][2] == Approx(0.01).epsilon(1e-12));
  CHECK(s.get<df::ContactForce>()[1].norm() == 0.0);
  CHECK((s.get<df::Force>()[1]).norm() < 1e-12 * w);
}

TEST_CASE("identical runs give identical results; thread counts agree to round-off", "[dem][determinism]") {
  using Gr = Grains<3, double, HertzMindlin<>, FreeRotation>;
  auto run = [](int threads) {
    parallel::set_threads(threads);
    GrainsParameters<3, double> p;
    Gr::LawParameters lp;
    lp.youngs_modulus = 1e7;
    const double L = 30 * R;
    Gr g(Box<3, double>(Vec<3, double>(0, 0, 0), Vec<3, double>(L, L, 40 * R), {true, true, false}), p, lp);
    g.add_plane(Plane<3, double>(Vec<3, double>::Zero(), Vec<3, double>::UnitZ()));
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.1, 0.1);
    for (int k = 0; k < 8; ++k)
      for (int j = 0; j < 12; ++j)
        for (int i = 0; i < 12; ++i)
          g.add(Vec<3, double>((i + 0.5 + u(rng)) * 2.5 * R, (j + 0.5 + u(rng)) * 2.5 * R, (k + 1) * 2.5 * R), R,
                RHO, Vec<3, double>(u(rng), u(rng), -0.2));
    for (int k = 0; k < 600; ++k) g.step();
    std::vector<Vec<3, double>> x(g.size());
    for (std::size_t i = 0; i < g.size(); ++i)
      x[std::size_t(g.storage().get<df::Id>()[i])] = g.storage().get<df::Position>()[i];
    return x;
  };
  const int nt = parallel::max_threads();
  const auto a = run(nt), b = run(nt), c = run(1);
  parallel::set_threads(nt);
  double same = 0, across = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    same = std::max(same, (a[i] - b[i]).norm());
    across = std::max(across, (a[i] - c[i]).norm());
  }
  CHECK(a.size() == 1152);
  CHECK(same == 0.0);
  CHECK(across < 1e-6 * R);
}

TEST_CASE("contact forces and torques on 2 and 3 threads match one thread's, pairs across thread blocks included",
          "[dem][determinism]") {
  // Each thread writes its own block of grains and spills reactions on other blocks' grains (compute_forces):
  // a dense periodic pile has pairs across every block boundary and across the periodic seam.
  using Gr = Grains<3, double, LinearSpringDashpot<>, FreeRotation>;
  auto forces = [](int threads) {
    parallel::set_threads(threads);
    GrainsParameters<3, double> p;
    p.initial_overlap = InitialOverlap::relax;
    Gr::LawParameters lp;
    lp.stiffness = 1e3;
    const double L = 24 * R;
    Gr g(Box<3, double>(Vec<3, double>(0, 0, 0), Vec<3, double>(L, L, 40 * R), {true, true, false}), p, lp);
    g.add_plane(Plane<3, double>(Vec<3, double>::Zero(), Vec<3, double>::UnitZ()));
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-0.08, 0.08);
    for (int k = 0; k < 8; ++k)
      for (int j = 0; j < 12; ++j)
        for (int i = 0; i < 12; ++i)  // spacing 2 R (1 +- 0.08), overlaps relaxed: a touching pile
          g.add(Vec<3, double>((i + 0.5 + u(rng)) * 2 * R, (j + 0.5 + u(rng)) * 2 * R, (k + 0.6 + u(rng)) * 2 * R), R,
                RHO, Vec<3, double>(u(rng), u(rng), u(rng)));
    g.setup();
    for (int k = 0; k < 200; ++k) g.step();
    std::vector<Vec<3, double>> f(g.size()), q(g.size());
    for (std::size_t i = 0; i < g.size(); ++i) {
      f[std::size_t(g.storage().get<df::Id>()[i])] = g.storage().get<df::ContactForce>()[i];
      q[std::size_t(g.storage().get<df::Id>()[i])] = g.storage().get<df::Torque>()[i];
    }
    return std::pair{f, q};
  };
  const int nt = parallel::max_threads();
  const auto [f1, q1] = forces(1);
  double fmax = 0, qmax = 0;
  for (std::size_t i = 0; i < f1.size(); ++i) {
    fmax = std::max(fmax, f1[i].norm());
    qmax = std::max(qmax, q1[i].norm());
  }
  REQUIRE(fmax > 0);
  REQUIRE(qmax > 0);
  for (int threads : {2, 3}) {
    const auto [f, q] = forces(threads);
    double df = 0, dq = 0;
    for (std::size_t i = 0; i < f1.size(); ++i) {
      df = std::max(df, (f[i] - f1[i]).norm());
      dq = std::max(dq, (q[i] - q1[i]).norm());
    }
    INFO(threads << " threads: largest force difference " << df / fmax << ", torque " << dq / qmax << " of the largest");
    CHECK(df < 1e-9 * fmax);
    CHECK(dq < 1e-9 * qmax);
  }
  parallel::set_threads(nt);
}

TEST_CASE("invalid parameters are refused with the parameter named", "[dem][parameters]") {
  LinearSpringDashpotLaw<3, double, ConstantFriction>::Parameters lp;
  lp.restitution = 0;
  CHECK_THROWS_WITH((LinearSpringDashpotLaw<3, double, ConstantFriction>(lp)), Catch::Contains("contact.restitution"));
  lp.restitution = 0.5;
  lp.stiffness = -1;
  CHECK_THROWS_WITH((LinearSpringDashpotLaw<3, double, ConstantFriction>(lp)), Catch::Contains("contact.stiffness"));
  HertzMindlinLaw<2, float, HeightInterpolatedFriction>::Parameters hp;
  hp.friction.height_sheet = -1;
  CHECK_THROWS_WITH((HertzMindlinLaw<2, float, HeightInterpolatedFriction>(hp)), Catch::Contains("friction.height_sheet"));
  GrainsParameters<3, double> p;
  p.max_overlap = 2;
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("max_overlap"));
  using Gr = Grains<3, double, LinearSpringDashpot<>, LockedRotation>;
  Gr g(Box<3, double>(), GrainsParameters<3, double>{}, {});
  CHECK_THROWS_WITH(g.add(Vec<3, double>::Zero(), -1, RHO), Catch::Contains("grain radius"));
}

TEST_CASE("fixed grains form a rough bed: they never move and carry the weight of a resting grain", "[dem][fixed]") {
  using Gr = Grains<3, double, LinearSpringDashpot<>, LockedRotation>;  // no rolling about the hollow
  GrainsParameters<3, double> p;
  Gr::LawParameters lp;
  lp.friction.mu = 0.5;
  const double L = 12 * R;
  Gr g(Box<3, double>(Vec<3, double>(0, 0, -L), Vec<3, double>(L, L, L), {true, true, false}), p, lp);
  // three fixed grains in a triangle, one free grain dropped into the hollow above them
  const double s = 2 * R;
  const Vec<3, double> c(6 * R, 6 * R, 0);
  std::vector<Vec<3, double>> base{c + Vec<3, double>(-s / 2, -s / (2 * std::sqrt(3.0)), 0),
                                   c + Vec<3, double>(s / 2, -s / (2 * std::sqrt(3.0)), 0),
                                   c + Vec<3, double>(0, s / std::sqrt(3.0), 0)};
  for (const auto& b : base) g.add(b, R, RHO, Vec<3, double>::Zero(), true);
  g.add(c + Vec<3, double>(0, 0, 2.2 * R), R, RHO);
  for (int k = 0; k < 40000; ++k) g.step();  // it bounces (e = 0.7) until about step 24000
  const auto& st = g.storage();
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (!st.get<df::Fixed>()[i]) continue;
    const auto id = std::size_t(st.get<df::Id>()[i]);
    CHECK((st.get<df::Position>()[i] - base[id]).norm() == 0.0);
  }
  std::size_t free_i = 0;
  while (st.get<df::Fixed>()[free_i]) ++free_i;
  CHECK(g.contacts() == 3);
  CHECK(st.get<df::Velocity>()[free_i].norm() < 1e-6);
  CHECK(st.get<df::ContactForce>()[free_i][2] == Approx(-g.gravity_force(Index(free_i))[2]).epsilon(1e-4));
  CHECK(std::abs(st.get<df::Position>()[free_i][0] - c[0]) < 1e-3 * R);  // centred in the hollow
}
