// The fluid's time-step control: the smallest of the four limits wins and is named; the body-force limit
// keeps a particle starting at rest within 0.15^2 / 2 l0 of a step (docs/theory/mps.md, "Time step").
#include <catch2/catch.hpp>
#include <demps/mps/time_step.hpp>

#include <algorithm>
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

TEST_CASE("time step: landing on an end time takes no sliver of a step", "[mps][time_step]") {
  const double dt = 1e-3;
  CHECK(step_to_land(dt, 5e-2) == dt);
  CHECK(step_to_land(dt, 1e-2) == dt);
  CHECK(step_to_land(dt, 9.5e-3) == Approx(9.5e-3 / 10));  // the last steps share what remains
  CHECK(step_to_land(dt, 1.5e-3) == Approx(0.75e-3));
  CHECK(step_to_land(dt, 1e-3) == 1e-3);
  CHECK(step_to_land(dt, 3e-4) == 3e-4);  // only a remaining interval shorter than dt gives a short step
  // Walk to the end from every offset: the run lands exactly and no step is below 0.9 dt.
  for (int k = 0; k < 200; ++k) {
    const double end = 0.05 + 1e-3 * k / 199.0;
    double t = 0, shortest = dt;
    int steps = 0;
    while (t < end * (1 - 1e-12)) {
      const double h = step_to_land(dt, end - t);
      CHECK(h <= dt * (1 + 1e-9));
      shortest = std::min(shortest, h);
      t += h;
      ++steps;
    }
    CHECK(t == Approx(end).epsilon(1e-12));
    CHECK(shortest >= 0.9 * dt * (1 - 1e-9));
    CHECK(steps == int(std::ceil(end / dt - 1e-9)));  // no extra step
  }
}
