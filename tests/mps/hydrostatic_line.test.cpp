// HydrostaticLine (mps/hydrostatic_line.hpp): which particles it fits, and what it reports, on a column of
// particles given an exact hydrostatic pressure.
#include <demps/core/particle_storage.hpp>
#include <demps/mps/hydrostatic_line.hpp>

#include <catch2/catch.hpp>

using namespace demps;

namespace {
using Storage = ParticleStorage<2, double, mps::BaseFields>;
struct Column {  // what HydrostaticLine reads of a fluid
  Storage s;
  const Storage& particles() const { return s; }
};

/// rows x cols fluid particles at spacing l0 (centres at (c + 1/2) l0, (r + 1/2) l0), top row on the free
/// surface, p = rho_g (z_zero - z); one wall row below with pressure p_wall; a far-off particle with garbage.
Column column(int rows, int cols, double l0, double rho_g, double z_zero, double p_wall) {
  Column c;
  auto add = [&](double x, double z, mps::ParticleKind k, bool surface, double p) {
    const std::size_t i = c.s.add();
    c.s.get<field::Position>()[i] = Vec<2, double>(x, z);
    c.s.get<field::Pressure>()[i] = p;
    c.s.get<mps::field::Kind>()[i] = std::uint8_t(k);
    c.s.get<mps::field::Surface>()[i] = surface;
  };
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < cols; ++k) {
      const double z = (r + 0.5) * l0;
      const bool top = r == rows - 1;
      // the top row is at p = 0 (Dirichlet), as the solver sets it
      add((k + 0.5) * l0, z, mps::ParticleKind::Fluid, top, top ? 0.0 : rho_g * (z_zero - z));
    }
  for (int k = 0; k < cols; ++k) add((k + 0.5) * l0, -0.5 * l0, mps::ParticleKind::Wall, false, p_wall);
  add(100.0 * l0, 3.5 * l0, mps::ParticleKind::Fluid, false, 1e9);  // outside the band: must be ignored
  return c;
}
}  // namespace

TEST_CASE("HydrostaticLine fits the interior rows only and places the zero of the line", "[mps][hydrostatic_line]") {
  const double l0 = 0.01, rho_g = 9810.0;
  const int rows = 10, cols = 8;
  const double z_zero = rows * l0;  // half a spacing above the top row's centres
  auto c = column(rows, cols, l0, rho_g, z_zero, rho_g * 0.1);
  mps::HydrostaticLine<2, double> line(Vec<2, double>(2 * l0, 0), Vec<2, double>(6 * l0, 0), l0, 1.5 * l0);
  line.sample(c);
  line.sample(c);
  CHECK(line.samples() == 2);
  // rows 1 .. 7 (z from 1.5 to 7.5 l0: the top row is at 9.5 l0, and 1.5 l0 below it is 8 l0), 4 columns
  // with centres in [2, 6] l0, twice
  CHECK(line.fit().count() == 2u * 7u * 4u);
  CHECK(line.gradient() == Approx(rho_g).epsilon(1e-12));
  CHECK(line.pressure_at(0.0) == Approx(rho_g * z_zero).epsilon(1e-12));
  CHECK(line.zero_height() == Approx(z_zero).epsilon(1e-12));
  CHECK(line.surface_particle_height() == Approx(9.5 * l0).epsilon(1e-12));
}

TEST_CASE("HydrostaticLine skips samples without a surface particle in the band and rejects a bad band",
          "[mps][hydrostatic_line]") {
  auto c = column(4, 4, 0.01, 9810.0, 0.04, 0.0);
  for (auto& s : c.s.get<mps::field::Surface>()) s = 0;
  mps::HydrostaticLine<2, double> line(Vec<2, double>(0, 0), Vec<2, double>(1, 0), 0.0, 0.0);
  line.sample(c);
  CHECK(line.samples() == 0);
  CHECK(line.fit().count() == 0);
  CHECK(std::isnan(line.surface_particle_height()));
  CHECK_THROWS_AS((mps::HydrostaticLine<2, double>(Vec<2, double>(1, 0), Vec<2, double>(1, 0), 0.0, 0.0)),
                  InvalidParameter);
  CHECK_THROWS_AS((mps::HydrostaticLine<2, double>(Vec<2, double>(0, 0), Vec<2, double>(1, 0), 0.0, -1.0)),
                  InvalidParameter);
}
