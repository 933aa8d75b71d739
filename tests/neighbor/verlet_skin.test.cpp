// The Verlet-skin rebuild test (neighbor/verlet_skin.hpp): a uniform drift of the moving particles needs no
// rebuild among themselves, fixed particles give them the whole skin, shear and the periodic wrap are seen,
// and whenever the test says "still valid", no pair's separation has changed by more than the skin
// (checked against every pair of random displacement fields).
#include <catch2/catch.hpp>
#include <demps/neighbor/verlet_skin.hpp>

#include <random>
#include <vector>

using namespace demps;
using V = Vec<3, double>;

namespace {
const Box<3, double> box(V(0, 0, 0), V(1, 1, 1), {true, true, false});
auto all_moving = [](std::size_t) { return true; };
}  // namespace

TEST_CASE("verlet skin: a uniform drift needs no rebuild unless fixed particles are in the list", "[neighbor][skin]") {
  const double skin = 0.03;
  const std::vector<V> built{V(0.1, 0.1, 0.5), V(0.5, 0.5, 0.5), V(0.9, 0.2, 0.4)};
  std::vector<V> x = built;
  for (auto& p : x) p += V(4 * skin, 0, 0);  // four skins along x, the same for all
  CHECK_FALSE(neighbor::skin_exceeded(box, std::span<const V>(x), std::span<const V>(built), all_moving, skin));
  // the same drift with a fixed particle (index 2, not moved): the pair (0, 2) changed by 4 skins
  std::vector<V> y = built;
  for (std::size_t i = 0; i < 2; ++i) y[i] += V(0.9 * skin, 0, 0);
  auto first_two = [](std::size_t i) { return i < 2; };
  CHECK_FALSE(neighbor::skin_exceeded(box, std::span<const V>(y), std::span<const V>(built), first_two, skin));
  for (std::size_t i = 0; i < 2; ++i) y[i] += V(0.2 * skin, 0, 0);  // 1.1 skins from the fixed one
  CHECK(neighbor::skin_exceeded(box, std::span<const V>(y), std::span<const V>(built), first_two, skin));
}

TEST_CASE("verlet skin: shear and the periodic wrap", "[neighbor][skin]") {
  const double skin = 0.03;
  const std::vector<V> built{V(0.5, 0.5, 0.5), V(0.5, 0.6, 0.5)};
  std::vector<V> x = built;
  x[0] += V(0.45 * skin, 0, 0);
  x[1] -= V(0.45 * skin, 0, 0);  // relative change 0.9 skin: still valid
  CHECK_FALSE(neighbor::skin_exceeded(box, std::span<const V>(x), std::span<const V>(built), all_moving, skin));
  x[0] += V(0.1 * skin, 0, 0);
  x[1] -= V(0.1 * skin, 0, 0);  // 1.1 skins
  CHECK(neighbor::skin_exceeded(box, std::span<const V>(x), std::span<const V>(built), all_moving, skin));
  // a particle that crossed the periodic face has moved a little, not a box length
  const std::vector<V> b2{V(0.99, 0.5, 0.5), V(0.5, 0.5, 0.5)};
  std::vector<V> x2{V(0.005, 0.5, 0.5), V(0.5, 0.5, 0.5)};
  CHECK_FALSE(neighbor::skin_exceeded(box, std::span<const V>(x2), std::span<const V>(b2), all_moving, skin));
  // a changed particle count always rebuilds
  CHECK(neighbor::skin_exceeded(box, std::span<const V>(x2), std::span<const V>(built).subspan(0, 1), all_moving, skin));
}

TEST_CASE("verlet skin: 'still valid' guarantees every pair moved apart or together by at most the skin",
          "[neighbor][skin]") {
  const double skin = 0.03;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> pos(0.05, 0.95), unit(-1, 1);
  int valid = 0, rebuild = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const std::size_t n = 30;
    std::vector<V> built(n), x(n);
    std::vector<char> moves(n);
    const bool with_fixed = trial % 2 == 0;
    // a common drift (a few skins; less with fixed particles, which see all of it) and a spread around it
    const V drift = (with_fixed ? 0.5 : 3.0) * skin * V(unit(rng), unit(rng), 0);
    const double spread = (trial % 4 + 1) * 0.1 * skin;
    for (std::size_t i = 0; i < n; ++i) {
      built[i] = V(pos(rng), pos(rng), pos(rng));
      moves[i] = !(with_fixed && i % 5 == 0);
      x[i] = moves[i] ? V(built[i] + drift + spread * V(unit(rng), unit(rng), unit(rng))) : built[i];
    }
    auto moving = [&](std::size_t i) { return moves[i] != 0; };
    if (neighbor::skin_exceeded(box, std::span<const V>(x), std::span<const V>(built), moving, skin)) {
      ++rebuild;
      continue;
    }
    ++valid;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        const V change = box.nearest_image(x[i] - built[i]) - box.nearest_image(x[j] - built[j]);
        CHECK(change.norm() <= skin * (1 + 1e-12));
      }
  }
  CHECK(valid > 50);  // both outcomes occur, so the guarantee was exercised
  CHECK(rebuild > 50);
}
