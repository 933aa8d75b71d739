// FacePressureProbe (mps/face_probe.hpp): the plane through the fluid particles near a face point reads a
// linear pressure field exactly at the point, on jittered half-lattices in 2D and 3D, ignores wall and
// dummy particles, and says NaN when the particles near the point do not span a plane.
#include <demps/core/box.hpp>
#include <demps/core/particle_storage.hpp>
#include <demps/mps/face_probe.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace demps;

namespace {
template <int D>
struct HalfLattice {  // what the probe reads of a fluid
  ParticleStorage<D, double, mps::BaseFields> s;
  Box<D, double> b;
  const ParticleStorage<D, double, mps::BaseFields>& particles() const { return s; }
  const Box<D, double>& box() const { return b; }
};

/// n^D lattice sites at spacing l0 above the face z = 0 (centres at (k + 1/2) l0, jittered by +-jitter l0),
/// given p = p0 + grad . x; two rows of wall and dummy particles below the face given 1e9 (to be ignored).
template <int D>
HalfLattice<D> half_lattice(int n, double l0, double p0, const Vec<D, double>& grad, double jitter_l0 = 0.2) {
  HalfLattice<D> h;
  h.b = Box<D, double>(Vec<D, double>::Constant(-3 * l0), Vec<D, double>::Constant((n + 3) * l0));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-jitter_l0 * l0, jitter_l0 * l0);
  const int total = int(std::pow(n, D));
  for (int m = 0; m < total; ++m) {
    Vec<D, double> c;
    int rest = m;
    for (int a = 0; a < D; ++a) {
      c[a] = rest % n;
      rest /= n;
    }
    if (c[D - 1] == 0)  // under the bottom lattice row: a wall particle, a dummy below it
      for (int row : {-1, -2}) {
        Vec<D, double> xw = (c + Vec<D, double>::Constant(0.5)) * l0;
        xw[D - 1] = (row + 0.5) * l0;
        const std::size_t i = h.s.add();
        h.s.template get<field::Position>()[i] = xw;
        h.s.template get<field::Pressure>()[i] = 1e9;
        h.s.template get<mps::field::Kind>()[i] = std::uint8_t(row == -1 ? mps::ParticleKind::Wall : mps::ParticleKind::Dummy);
      }
    Vec<D, double> x = (c + Vec<D, double>::Constant(0.5)) * l0;
    for (int a = 0; a < D; ++a) x[a] += jitter(rng);
    const std::size_t i = h.s.add();
    h.s.template get<field::Position>()[i] = x;
    h.s.template get<field::Pressure>()[i] = p0 + grad.dot(x);
    h.s.template get<mps::field::Kind>()[i] = std::uint8_t(mps::ParticleKind::Fluid);
  }
  return h;
}

template <int D>
void check_linear_field_read_at_the_face() {
  const double l0 = 0.01, rho_g = 9810.0, depth = 0.08;
  Vec<D, double> grad = Vec<D, double>::Zero();
  grad[D - 1] = -rho_g;  // hydrostatic with p = 0 at z = depth
  grad[0] = 321.0;       // and a horizontal part, so that the whole plane is tested
  const auto h = half_lattice<D>(8, l0, rho_g * depth, grad);
  Vec<D, double> q = Vec<D, double>::Constant(4 * l0);
  q[D - 1] = 0;  // on the face, l0/2 below the bottom row's lattice centres
  const mps::FacePressureProbe<D, double> probe(q, 3 * l0);
  const double exact = rho_g * depth + grad.dot(q);
  CHECK(probe.read(h) == Approx(exact).epsilon(1e-12));  // the 1e9 of the walls and dummies would show
}
}  // namespace

TEST_CASE("FacePressureProbe reads a linear pressure at the face point, 2D", "[mps][face_probe]") {
  check_linear_field_read_at_the_face<2>();
}

TEST_CASE("FacePressureProbe reads a linear pressure at the face point, 3D", "[mps][face_probe]") {
  check_linear_field_read_at_the_face<3>();
}

TEST_CASE("FacePressureProbe: NaN in dry air, refuses a bad radius or point", "[mps][face_probe]") {
  const auto h = half_lattice<2>(4, 0.01, 0.0, Vec<2, double>(0, -9810.0));
  const mps::FacePressureProbe<2, double> dry(Vec<2, double>(0.02, 0.5), 0.03);
  CHECK(std::isnan(dry.read(h)));
  // on an unjittered lattice a support that reaches only the bottom row (centres at 0.5 l0, the next row at
  // 1.5 l0) cannot resolve the vertical: NaN, not a guess
  const auto flat = half_lattice<2>(4, 0.01, 0.0, Vec<2, double>(0, -9810.0), 0.0);
  const mps::FacePressureProbe<2, double> shallow(Vec<2, double>(0.02, 0.0), 0.012);
  CHECK(std::isnan(shallow.read(flat)));
  const mps::FacePressureProbe<2, double> deep(Vec<2, double>(0.02, 0.0), 0.03);
  CHECK(deep.read(flat) == Approx(0.0).margin(1e-6));  // p = -rho g z is 0 on the face
  CHECK_THROWS_AS((mps::FacePressureProbe<2, double>(Vec<2, double>(0, 0), 0.0)), InvalidParameter);
  CHECK_THROWS_AS((mps::FacePressureProbe<2, double>(Vec<2, double>(std::nan(""), 0), 0.03)), InvalidParameter);
}
