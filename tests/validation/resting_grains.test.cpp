// Validation (label: validation, ~15 s): grains resting in still water under the pore pressure share with
// the walls' extrapolated velocity (the library's default since session 16) feel only the buoyancy. Fails
// today: one grain's mean horizontal force is 0.0223 of the buoyancy, over the 2 % the other shares meet
// (0.0054 mixture, 0.0059 pore_water; pore with zero walls 0.0116), tests/coupling/volume_fraction.test.cpp.
// The pore share multiplies the fluid's velocity noise by rho / (1 - phi); the extrapolated walls raise the
// noise the floor grains see. docs/results/sheetflow.md, "Session 16".
#include "../coupling/resting_grains.hpp"

#include <catch2/catch.hpp>

using namespace demps;

TEST_CASE("pore share, extrapolated walls: grains at rest in still water feel only the buoyancy",
          "[validation][coupling]") {
  test::check_only_buoyancy(
      test::resting_grain_forces_over_buoyancy(coupling::PressureShare::pore, mps::WallVelocity::extrapolated));
}
