// Dynamic stabilisation (eqs. 16-18): an approaching pair closer than d_ij ends the step exactly at d_ij,
// pair momentum is conserved, nothing happens beyond d_ij, and a fixed neighbour gives the fluid particle
// the whole correction.
#include <demps/mps/stabilization.hpp>
#include <demps/neighbor/brute_force.hpp>

#include <catch2/catch.hpp>

using namespace demps;

namespace {
struct Pair2 {
  Box<2, double> box{Vec<2, double>(-1, -1), Vec<2, double>(1, 1)};
  std::vector<Vec<2, double>> x;
  std::vector<Vec<2, double>> u;
  std::vector<double> rho;
  std::vector<std::uint8_t> kind;
  neighbor::NeighborList list;
  mps::PairView<2, double> view() {
    neighbor::BruteForce<2, double>(box, 0.5).build(std::span<const Vec<2, double>>(x), neighbor::FullList{}, list);
    return {box, std::span<const Vec<2, double>>(x), list, std::span<const std::uint8_t>(kind)};
  }
};
}  // namespace

TEST_CASE("DS separates an approaching pair to exactly d_ij and conserves pair momentum", "[mps][ds]") {
  const double l0 = 0.01, dt = 1e-3;
  const mps::DynamicStabilization<2, double> ds(mps::StabilizationParams<double>{0.8, l0});
  REQUIRE(ds.d_ij() == Approx(0.008));
  for (double rho_j : {1000.0, 2650.0}) {
    Pair2 s;
    s.x = {Vec<2, double>(0, 0), Vec<2, double>(0.009, 0.001)};
    s.u = {Vec<2, double>(1.5, 0.3), Vec<2, double>(-1.0, 0.7)};  // closing fast, with a sideways part
    s.rho = {1000.0, rho_j};
    s.kind = {0, 0};
    std::vector<Vec<2, double>> du(2);
    ds.correction(s.view(), std::span<const Vec<2, double>>(s.u), std::span<const double>(s.rho), dt,
                  std::span<Vec<2, double>>(du));
    const Vec<2, double> before = s.x[1] - s.x[0] + dt * (s.u[1] - s.u[0]);
    REQUIRE(before.norm() < ds.d_ij());  // the case really needs DS
    const Vec<2, double> after = s.x[1] - s.x[0] + dt * (s.u[1] + du[1] - s.u[0] - du[0]);
    CHECK(after.norm() == Approx(ds.d_ij()).epsilon(1e-12));
    const Vec<2, double> momentum = s.rho[0] * du[0] + s.rho[1] * du[1];
    CHECK(momentum.norm() < 1e-12 * s.rho[0] * du[0].norm());
    // The push is along the current separation and repulsive.
    const Vec<2, double> e = (s.x[1] - s.x[0]).normalized();
    CHECK(du[0].dot(e) < 0.0);
    CHECK(du[1].dot(e) > 0.0);
    CHECK(std::abs(du[0].dot(Vec<2, double>(-e[1], e[0]))) < 1e-12);
  }
}

TEST_CASE("DS does nothing to pairs that stay beyond d_ij", "[mps][ds]") {
  const double l0 = 0.01, dt = 1e-3;
  const mps::DynamicStabilization<2, double> ds(mps::StabilizationParams<double>{0.8, l0});
  Pair2 s;
  s.x = {Vec<2, double>(0, 0), Vec<2, double>(0.0085, 0)};
  s.u = {Vec<2, double>(0.2, 0), Vec<2, double>(-0.2, 0)};  // ends at 0.0081 > d_ij = 0.008
  s.rho = {1000.0, 1000.0};
  s.kind = {0, 0};
  std::vector<Vec<2, double>> du(2);
  ds.correction(s.view(), std::span<const Vec<2, double>>(s.u), std::span<const double>(s.rho), dt,
                std::span<Vec<2, double>>(du));
  CHECK(du[0].norm() == 0.0);
  CHECK(du[1].norm() == 0.0);
}

TEST_CASE("DS against a wall particle moves only the fluid particle, the whole way", "[mps][ds]") {
  const double l0 = 0.01, dt = 1e-3;
  const mps::DynamicStabilization<2, double> ds(mps::StabilizationParams<double>{0.8, l0});
  Pair2 s;
  s.x = {Vec<2, double>(0, 0.0075), Vec<2, double>(0, 0)};
  s.u = {Vec<2, double>(0, -0.5), Vec<2, double>(0, 0)};
  s.rho = {1000.0, 1000.0};
  s.kind = {0, std::uint8_t(mps::ParticleKind::Wall)};
  std::vector<Vec<2, double>> du(2);
  ds.correction(s.view(), std::span<const Vec<2, double>>(s.u), std::span<const double>(s.rho), dt,
                std::span<Vec<2, double>>(du));
  CHECK(du[1].norm() == 0.0);
  const Vec<2, double> after = s.x[0] + dt * (s.u[0] + du[0]) - s.x[1];
  CHECK(after.norm() == Approx(0.008).epsilon(1e-12));
}

TEST_CASE("DS parameters are validated", "[mps][ds][errors]") {
  CHECK_THROWS_AS((mps::DynamicStabilization<3, double>(mps::StabilizationParams<double>{1.5, 0.01})), InvalidParameter);
  CHECK_THROWS_AS((mps::DynamicStabilization<3, double>(mps::StabilizationParams<double>{0.8, -1.0})), InvalidParameter);
}

TEST_CASE("collision model: an approaching close pair rebounds with restitution e, momentum conserved",
          "[mps][collision]") {
  const double l0 = 0.01;
  const mps::CollisionModel<2, double> cm(mps::StabilizationParams<double>{0.8, l0});
  Pair2 s;
  s.x = {Vec<2, double>(0, 0), Vec<2, double>(0.007, 0.001)};  // closer than d_ij = 0.008
  s.u = {Vec<2, double>(1.5, 0.3), Vec<2, double>(-1.0, 0.7)};
  s.rho = {1000.0, 2650.0};
  s.kind = {0, 0};
  std::vector<Vec<2, double>> du(2);
  cm.correction(s.view(), std::span<const Vec<2, double>>(s.u), std::span<const double>(s.rho), 1e-3,
                std::span<Vec<2, double>>(du));
  const Vec<2, double> e = (s.x[1] - s.x[0]).normalized();
  const double vn_before = (s.u[1] - s.u[0]).dot(e);
  const double vn_after = (s.u[1] + du[1] - s.u[0] - du[0]).dot(e);
  REQUIRE(vn_before < 0.0);
  CHECK(vn_after == Approx(-mps::CollisionModel<2, double>::restitution * vn_before).epsilon(1e-12));
  CHECK((s.rho[0] * du[0] + s.rho[1] * du[1]).norm() < 1e-12 * s.rho[0] * du[0].norm());
  // The tangential relative velocity is untouched.
  const Vec<2, double> t(-e[1], e[0]);
  CHECK((du[1] - du[0]).dot(t) == Approx(0.0).margin(1e-12));
  // A separating pair, or one beyond d_ij, is left alone.
  std::swap(s.u[0], s.u[1]);
  cm.correction(s.view(), std::span<const Vec<2, double>>(s.u), std::span<const double>(s.rho), 1e-3,
                std::span<Vec<2, double>>(du));
  CHECK(du[0].norm() == 0.0);
  CHECK(du[1].norm() == 0.0);
}
