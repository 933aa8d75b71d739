// FluidParams::sort_every: the fluid re-sorts its particles by cell at the start of every sort_every-th step
// (most list builds come after the prediction and do not sort, so without it the order decays), a fluid
// already in cell order is neither permuted nor rebuilt, and a negative period is refused by name.
#include "tank_fixture.hpp"

#include <demps/neighbor/cell_list.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace demps;

namespace {
using F = mps::EnhancedFluid<3, double>;
constexpr double l0 = 0.02;

/// A 3D tank (the fluid's sort period set) whose water starts stirred: particles cross cells every few steps.
struct StirredTank : test::Tank<F> {
  explicit StirredTank(int sort_every)
      : test::Tank<F>(8 * l0, 5 * l0, l0, 9.81, [&](F::Params& p) { p.sort_every = sort_every; }) {
    test::stir(*this, Vec<3, double>(0.6, 0.5, 0.2));
  }
};

/// The ids in the cell order of the fluid's current positions (the fluid's own grid: same box, same cutoff).
std::vector<std::int64_t> ids_in_cell_order(const F& fluid) {
  const auto& x = fluid.particles().template get<field::Position>();
  const auto& id = fluid.particles().template get<field::Id>();
  neighbor::CellList<3, double> cells(fluid.box(),
                                      fluid.kernel().radius() + fluid.params().skin_over_l0 * fluid.params().l0);
  const auto perm = cells.sort_order(std::span<const Vec<3, double>>(x.data(), x.size()));
  std::vector<std::int64_t> out;
  for (const Index k : perm) out.push_back(id[std::size_t(k)]);
  return out;
}

/// Steps the fluid `steps` times; for each step, its step count at the start and whether it ran on storage
/// in the cell order of its start state (a sort at the start uses those positions, and the particles keep
/// that order through the step).
std::vector<std::pair<long, bool>> steps_started_sorted(F& fluid, int steps) {
  std::vector<std::pair<long, bool>> out;
  for (int k = 0; k < steps; ++k) {
    const long at = fluid.steps();
    const auto expected = ids_in_cell_order(fluid);
    fluid.step();
    out.emplace_back(at, fluid.particles().template get<field::Id>() == expected);
  }
  return out;
}

int count_sorted(const std::vector<std::pair<long, bool>>& s) {
  int n = 0;
  for (const auto& [at, sorted] : s) n += sorted ? 1 : 0;
  return n;
}
}  // namespace

TEST_CASE("the fluid re-sorts by cell on every sort_every-th step, and only then", "[mps][fluid][neighbor]") {
  StirredTank every(1);
  every.fluid.step();  // the first step sorts in initialize()
  CHECK(count_sorted(steps_started_sorted(every.fluid, 20)) == 20);

  // Without the periodic sort only the start-of-step rebuilds sort: the order falls behind the particles.
  StirredTank never(0);
  never.fluid.step();
  CHECK(count_sorted(steps_started_sorted(never.fluid, 20)) < 20);

  // Every 5th step: a step whose step count is a multiple of 5 at its start runs sorted; the others need not.
  StirredTank fifth(5);
  fifth.fluid.step();
  const auto s = steps_started_sorted(fifth.fluid, 20);
  int multiples = 0;
  for (const auto& [at, sorted] : s)
    if (at % 5 == 0) {
      ++multiples;
      CHECK(sorted);
    }
  CHECK(multiples == 4);
  CHECK(count_sorted(s) < 20);  // not every step
}

TEST_CASE("a fluid already in cell order is neither permuted nor rebuilt by the periodic sort", "[mps][fluid][neighbor]") {
  // Water at rest without gravity stays exactly at rest: every periodic sort finds the order unchanged, so
  // the list of the first step serves every step (a sort that always rebuilt would count one per step).
  test::Tank<F> tank(6 * l0, 4 * l0, l0, 0.0, [](F::Params& p) { p.sort_every = 1; });
  tank.fluid.step();
  const long builds = tank.fluid.list_builds();
  const auto ids = tank.fluid.particles().template get<field::Id>();
  for (int k = 0; k < 10; ++k) tank.fluid.step();
  CHECK(tank.fluid.list_builds() == builds);
  CHECK(tank.fluid.particles().template get<field::Id>() == ids);
}

TEST_CASE("a negative sort_every is refused by name", "[mps][fluid][errors]") {
  mps::FluidParams<3, double> p;
  p.sort_every = -1;
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("sort_every"));
  p.sort_every = 0;
  CHECK_NOTHROW(p.validate());
}
