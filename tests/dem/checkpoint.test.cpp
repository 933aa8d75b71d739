// Grains restarted from a checkpoint continue bit for bit (contact history, Verlet list, velocity-Verlet
// forces and counters all carried), and a checkpoint of another grain type is refused.
#include <catch2/catch.hpp>
#include <demps/core/parallel.hpp>
#include <demps/dem.hpp>

#include <random>

using namespace demps;
using namespace demps::dem;

namespace {
constexpr double R = 0.00175, RHO = 1540;

template <class G>
struct Heap {
  using V = Vec<3, double>;
  static Box<3, double> box() { return Box<3, double>(V::Zero(), V(0.03, 0.02, 0.2), {true, true, false}); }
  static typename G::LawParameters law() {
    typename G::LawParameters p;
    if constexpr (requires { p.stiffness; }) p.stiffness = 500;
    else p.youngs_modulus = 1e6;
    p.restitution = 0.5;
    p.friction.mu = 0.4;
    return p;
  }
  static typename G::Parameters params() {
    typename G::Parameters p;
    p.gravity = V(1.0, 0.0, -9.81);  // a tilted gravity keeps the heap sliding along the periodic axis
    p.skin = 0.05 * R;                // a thin skin: the list (and the history remap) is rebuilt often
    return p;
  }
  G grains{box(), params(), law()};
  Heap() {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    grains.add_plane(Plane<3, double>(V::Zero(), V::UnitZ()));
    for (int layer = 0; layer < 6; ++layer)  // a jittered lattice, 4.25 mm apart: no initial overlap
      for (int i = 0; i < 7; ++i)
        for (int j = 0; j < 4; ++j)
          grains.add(V(0.0021 + 0.00425 * (i + 0.1 * u(rng)), 0.0021 + 0.005 * (j + 0.1 * u(rng)),
                       0.003 + 0.00425 * (layer + 0.1 * u(rng))),
                     R * (0.9 + 0.1 * u(rng)), RHO);
  }
};
}  // namespace

TEMPLATE_TEST_CASE("grains: a run restarted half-way ends in the same state, bit for bit", "[dem][checkpoint]",
                   (Grains<3, double, LinearSpringDashpot<>, FreeRotation>),
                   (Grains<3, double, HertzMindlin<>, LockedRotation>)) {
  using G = TestType;
  const int threads = parallel::max_threads();
  for (int nt : {1, 2}) {
    parallel::set_threads(nt);
    Heap<G> a;
    a.grains.advance(0.1);
    REQUIRE(a.grains.contacts() > 50);  // a heap with history to carry
    const auto mid = state_bytes(a.grains);
    const long rebuilds = a.grains.rebuilds();
    a.grains.advance(0.05);
    REQUIRE(a.grains.rebuilds() > rebuilds);  // the list (and history remap) is rebuilt after the restart point

    G b(Heap<G>::box(), Heap<G>::params(), Heap<G>::law());
    ArchiveReader in(mid);
    b.load_state(in);
    CHECK(in.at_end());
    b.advance(0.05);
    INFO(nt << " thread(s)");
    CHECK(b.steps() == a.grains.steps());
    CHECK(b.collisions() == a.grains.collisions());
    CHECK(b.storage().template get<dem::field::Position>() == a.grains.storage().template get<dem::field::Position>());
    CHECK(state_bytes(b) == state_bytes(a.grains));
  }
  parallel::set_threads(threads);
}

TEST_CASE("grains: a checkpoint of another law or rotation policy is refused", "[dem][checkpoint]") {
  using A = Grains<3, double, LinearSpringDashpot<>, FreeRotation>;
  using B = Grains<3, double, LinearSpringDashpot<>, LockedRotation>;
  using C = Grains<3, double, HertzMindlin<>, FreeRotation>;
  Heap<A> a;
  a.grains.advance(0.001);
  const auto saved = state_bytes(a.grains);
  B b(Heap<B>::box(), Heap<B>::params(), Heap<B>::law());
  ArchiveReader in(saved);
  CHECK_THROWS_WITH(b.load_state(in), Catch::Contains("is not this solver") && Catch::Contains("angular_velocity"));
  C c(Heap<C>::box(), Heap<C>::params(), Heap<C>::law());
  ArchiveReader in2(saved);
  CHECK_THROWS_WITH(c.load_state(in2), Catch::Contains("HertzMindlin"));
}
