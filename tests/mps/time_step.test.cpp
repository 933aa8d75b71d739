// The fluid's time-step control: the smallest of the four limits wins and is named; the body-force limit
// keeps a particle starting at rest within 0.15^2 / 2 l0 of a step (docs/theory/mps.md, "Time step").
#include <catch2/catch.hpp>
#include <demps/mps/time_step.hpp>

#include <cmath>

using namespace demps::mps;

TEST_CASE("time step: the smallest limit binds and is reported", "[mps][time_step]") {
  const double l0 = 0.0035, g = 9.81;
  TimeStepLimits<double> lim{0.2, 0.125, 1.0};
  SECTION("user maximum") {
    lim.dt_max = 1e-4;
    const auto c = choose_time_step(lim, l0, 0.1, 1e-6, g);
    CHECK(c.dt == 1e-4);
    CHECK(c.limit == StepLimit::user);
  }
  SECTION("Courant") {
    const auto c = choose_time_step(lim, l0, 10.0, 1e-6, g);
    CHECK(c.dt == Approx(0.2 * l0 / 10.0));
    CHECK(c.limit == StepLimit::courant);
  }
  SECTION("viscous") {
    const auto c = choose_time_step(lim, l0, 1e-3, 1.0, g);
    CHECK(c.dt == Approx(0.125 * l0 * l0 / 1.0));
    CHECK(c.limit == StepLimit::viscous);
  }
  SECTION("body force: a fluid at rest under gravity") {
    const auto c = choose_time_step(lim, l0, 0.0, 1e-6, g);
    CHECK(c.limit == StepLimit::force);
    CHECK(c.dt == Approx(0.15 * std::sqrt(l0 / g)));
    CHECK(0.5 * g * c.dt * c.dt <= 0.0113 * l0);  // the free-fall displacement of one step
    // the value at which the enhanced fluid in a 3D still tank blew up (docs/results/stability.md) is above it
    CHECK(c.dt < 0.0047 * std::sqrt(l0 / 0.0035));
  }
  SECTION("nothing binds: the user maximum") {
    const auto c = choose_time_step(lim, l0, 0.0, 0.0, 0.0);
    CHECK(c.dt == 1.0);
    CHECK(c.limit == StepLimit::user);
  }
}
