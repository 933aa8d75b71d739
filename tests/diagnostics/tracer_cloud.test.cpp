// TracerCloud (diagnostics/tracer_cloud.hpp): which particles it picks, and their mean displacement followed
// by id through a reordering and across a periodic boundary.
#include <demps/core/particle_storage.hpp>
#include <demps/diagnostics/tracer_cloud.hpp>
#include <demps/mps/particle_kind.hpp>

#include <catch2/catch.hpp>

#include <algorithm>

using namespace demps;

namespace {
using Storage = ParticleStorage<2, double, mps::BaseFields>;
using V = Vec<2, double>;

void add(Storage& s, std::int64_t id, const V& x, mps::ParticleKind k) {
  const std::size_t i = s.add();
  s.get<field::Position>()[i] = x;
  s.get<field::Id>()[i] = id;
  s.get<mps::field::Kind>()[i] = std::uint8_t(k);
}
}  // namespace

TEST_CASE("TracerCloud follows its fluid particles by id, across a periodic boundary", "[diagnostics][tracer_cloud]") {
  const Box<2, double> box(V(0, 0), V(1, 1), {true, false});
  Storage s;
  add(s, 0, V(0.02, 0.5), mps::ParticleKind::Fluid);  // in (across x = 0 from the centre)
  add(s, 1, V(0.97, 0.5), mps::ParticleKind::Fluid);  // in
  add(s, 2, V(0.99, 0.55), mps::ParticleKind::Wall);  // near, but a wall: out
  add(s, 3, V(0.5, 0.5), mps::ParticleKind::Fluid);   // far: out
  const diagnostics::TracerCloud<2, double> cloud(s, box, V(0.995, 0.5), 0.05);
  REQUIRE(cloud.size() == 2);
  CHECK(cloud.displacement(s).norm() == Approx(0.0).margin(1e-15));

  // move the two tracers (particle 1 across x = 1, wrapped to 0.01) and the others, then reorder the storage
  Storage m;
  add(m, 3, V(0.9, 0.1), mps::ParticleKind::Fluid);
  add(m, 1, V(0.01, 0.52), mps::ParticleKind::Fluid);  // +0.04, +0.02
  add(m, 2, V(0.99, 0.55), mps::ParticleKind::Wall);
  add(m, 0, V(0.04, 0.46), mps::ParticleKind::Fluid);  // +0.02, -0.04
  const V d = cloud.displacement(m);
  CHECK(d[0] == Approx(0.03).epsilon(1e-12));
  CHECK(d[1] == Approx(-0.01).epsilon(1e-12));
}

TEST_CASE("TracerCloud refuses an empty cloud and a lost particle", "[diagnostics][tracer_cloud]") {
  const Box<2, double> box(V(0, 0), V(1, 1));
  Storage s;
  add(s, 0, V(0.5, 0.5), mps::ParticleKind::Fluid);
  CHECK_THROWS_AS((diagnostics::TracerCloud<2, double>(s, box, V(0.1, 0.1), 0.05)), InvalidParameter);
  CHECK_THROWS_AS((diagnostics::TracerCloud<2, double>(s, box, V(0.5, 0.5), 0.0)), InvalidParameter);
  const diagnostics::TracerCloud<2, double> cloud(s, box, V(0.5, 0.5), 0.05);
  Storage empty;
  CHECK_THROWS_AS(cloud.displacement(empty), InvalidParameter);
}
