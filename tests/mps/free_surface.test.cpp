// Free-surface detection: the top row of a lattice block is found, and a disordered interior (a fully
// periodic box of jittered particles, which has no surface at all) is not mistaken for one. Before the
// neighbour-asymmetry test was limited to particles with a depleted support, 1-10 % of such interior
// particles got p = 0 and the inclined-channel flow of the sheetflow case collapsed (n/n0 -> 1.8).
#include <demps/mps/variants.hpp>
#include <demps/scene/tank.hpp>

#include <catch2/catch.hpp>

#include <random>

using namespace demps;

namespace {
template <class F>
std::size_t surface_count(F& f) {
  std::size_t n = 0;
  for (auto s : f.particles().template get<mps::field::Surface>()) n += s;
  return n;
}
}  // namespace

TEMPLATE_TEST_CASE("a disordered periodic interior has no free surface", "[mps][free_surface]",
                   (mps::HlHsEcsDsFluid<2, double>), (mps::HlHsEcsDsFluid<3, double>), (mps::StandardFluid<3, double>)) {
  using F = TestType;
  constexpr int D = F::dim;
  using V = Vec<D, double>;
  const double l0 = 0.01;
  const int cells = D == 2 ? 24 : 12;
  std::array<bool, D> per{};
  per.fill(true);
  const Box<D, double> box(V::Zero(), V::Constant(cells * l0), per);
  typename F::Params p;
  p.l0 = l0;
  p.re_over_l0 = mps::default_re_over_l0<F>;
  if (std::getenv("DEMPS_TEST_OLD_SURFACE")) p.surface.asymmetry_below = 2.0;  // the rule before the fix
  for (double jitter : {0.1, 0.2}) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-jitter * l0, jitter * l0);
    F g(box, p);
    scene::build_fluid_block(V::Zero().eval(), V::Constant(cells * l0).eval(), l0, [&](const V& x) {
      V y = x;
      for (int a = 0; a < D; ++a) y[a] += u(rng);
      g.add(box.wrap(y), mps::ParticleKind::Fluid);
    });
    g.step();
    // particles with a full support are never flagged (whatever their neighbours' arrangement); the rest
    // may be (a hole in a random packing is a legitimate low-n particle)
    const auto& n = g.particles().template get<mps::field::NumberDensity>();
    const auto& s = g.particles().template get<mps::field::Surface>();
    const double full = g.surface_thresholds().asymmetry_below * g.reference().n0;
    std::size_t full_flagged = 0;
    for (std::size_t i = 0; i < n.size(); ++i) full_flagged += (s[i] && n[i] >= full) ? 1 : 0;
    INFO(F::variant() << " " << D << "D, jitter " << jitter << " l0: " << surface_count(g) << " of "
                      << g.particles().size() << " flagged, " << full_flagged << " of them with a full support");
    CHECK(full_flagged == 0);
    if (jitter <= 0.1) CHECK(surface_count(g) == 0);
    CHECK(surface_count(g) <= g.particles().size() / 25);
  }
}

TEMPLATE_TEST_CASE("the top row of a resting block is the free surface", "[mps][free_surface]",
                   (mps::HlHsEcsDsFluid<2, double>), (mps::HlHsEcsDsFluid<3, double>)) {
  using F = TestType;
  constexpr int D = F::dim;
  using V = Vec<D, double>;
  const double l0 = 0.01;
  std::array<bool, D> per{};
  per.fill(true);
  per[D - 1] = false;
  V hi = V::Constant(10 * l0);
  hi[D - 1] = 20 * l0;
  const Box<D, double> box(V::Zero(), hi, per);
  typename F::Params p;
  p.l0 = l0;
  p.re_over_l0 = mps::default_re_over_l0<F>;
  F f(box, p);
  V top = V::Constant(10 * l0);
  V lo = V::Zero();
  lo[D - 1] = 4 * l0;
  top[D - 1] = 12 * l0;
  scene::build_fluid_block(lo, top, l0, [&](const V& x) { f.add(x, mps::ParticleKind::Fluid); });
  f.step();
  const auto& x = f.particles().template get<field::Position>();
  const auto& s = f.particles().template get<mps::field::Surface>();
  std::size_t top_rows = 0, middle = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double z = x[i][D - 1];
    if (z > 11.4 * l0) top_rows += s[i] ? 0 : 1;    // top row: every particle is surface
    else if (z > 6.5 * l0 && z < 9.5 * l0) middle += s[i];  // away from both faces: none
  }
  CHECK(top_rows == 0);
  CHECK(middle == 0);
}
