// sort_by_cell moves every field of a particle storage together, and says whether it moved anything.
#include <demps/core/particle_storage.hpp>
#include <demps/neighbor/brute_force.hpp>
#include <demps/neighbor/sort_by_cell.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

using namespace demps;
using namespace demps::neighbor;

TEMPLATE_TEST_CASE("sort_by_cell permutes every field with the same permutation", "[neighbor][sort]", float, double) {
  using T = TestType;
  using V = Vec<3, T>;
  using Storage = ParticleStorage<3, T, FieldList<field::Position, field::Velocity, field::Pressure, field::Id>>;
  const Box<3, T> box(V::Zero(), V(2, 1, 1), {true, false, true});
  Storage ps;
  ps.resize(1000);
  std::mt19937 gen(9);
  std::uniform_real_distribution<double> u(0, 1);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const V x(T(2 * u(gen)), T(u(gen)), T(u(gen)));
    ps.template get<field::Position>()[i] = x;
    ps.template get<field::Velocity>()[i] = V(x[1], x[2], x[0]);  // a function of the position: must follow it
    ps.template get<field::Pressure>()[i] = x[0] + 10 * x[1];
    ps.template get<field::Id>()[i] = std::int64_t(i);
  }
  const auto before = ps.template get<field::Position>();
  CellList<3, T> cells(box, T(0.1));
  CHECK(sort_by_cell(ps, cells));  // random order: particles moved
  REQUIRE(ps.size() == 1000);
  std::vector<std::int64_t> ids = ps.template get<field::Id>();
  std::sort(ids.begin(), ids.end());
  for (std::size_t i = 0; i < ids.size(); ++i) REQUIRE(ids[i] == std::int64_t(i));
  bool moved = false;
  for (std::size_t k = 0; k < ps.size(); ++k) {
    const auto id = std::size_t(ps.template get<field::Id>()[k]);
    const V& x = ps.template get<field::Position>()[k];
    REQUIRE(x == before[id]);
    REQUIRE(ps.template get<field::Velocity>()[k] == V(x[1], x[2], x[0]));
    REQUIRE(ps.template get<field::Pressure>()[k] == x[0] + 10 * x[1]);
    moved = moved || id != k;
  }
  CHECK(moved);
  // Sorted storage is left as it is by a second sort.
  const auto ids_sorted = ps.template get<field::Id>();
  CHECK_FALSE(sort_by_cell(ps, cells));
  CHECK(ps.template get<field::Id>() == ids_sorted);
  // One particle carried into another cell: the order changes again, and sort_by_cell says so.
  auto& xm = ps.template get<field::Position>();
  std::swap(xm.front(), xm.back());
  CHECK(sort_by_cell(ps, cells));
  CHECK_FALSE(sort_by_cell(ps, cells));
  // And the neighbour lists of the sorted storage match the oracle.
  const auto& xs = ps.template get<field::Position>();
  NeighborList a, b;
  cells.build(std::span<const V>(xs), FullList{}, a);
  BruteForce<3, T>(box, T(0.1)).build(std::span<const V>(xs), FullList{}, b);
  CHECK(a.indices == b.indices);
  CHECK(a.offsets == b.offsets);
}
