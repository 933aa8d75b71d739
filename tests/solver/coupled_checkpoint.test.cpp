// The coupled solver restarted from a checkpoint continues bit for bit, and two runs of the same scene
// with the same thread count are identical (the checkpoint holds no wall-clock data).
#include "../coupling/coupled_tank.hpp"

#include <catch2/catch.hpp>
#include <demps/core/parallel.hpp>
#include <demps/io/checkpoint.hpp>

#include <filesystem>
#include <fstream>

using namespace demps;

namespace {
using Tank = test::CoupledTank<2, coupling::VolumeFraction, dem::FreeRotation, dem::FluidForcing>;

void drop_grains(Tank& c) {
  for (int k = 0; k < 6; ++k)
    c.solver.grains().add(Vec<2, double>(0.008 + 0.0045 * k, 0.03 + 0.002 * (k % 3)), 0.00175, 1540.0);
}
}  // namespace

TEST_CASE("coupled: restarted half-way from a checkpoint file, the run ends with the same bytes", "[solver][checkpoint]") {
  const int threads = parallel::max_threads();
  parallel::set_threads(std::min(2, std::max(1, threads)));
  const auto dir = std::filesystem::temp_directory_path() / "demps-coupled-checkpoint";
  std::filesystem::create_directories(dir);
  constexpr int half = 40;

  Tank a(0.004, 0.04, 0.04, 2e4);
  drop_grains(a);
  for (int k = 0; k < half; ++k) a.solver.step();
  io::write_checkpoint(dir / "mid.ckp", a.solver);
  double vmax = 0;  // the grains sink through the water in the second half: fluid forces, then contacts
  for (int k = 0; k < half; ++k) {
    a.solver.step();
    for (const auto& x : a.solver.grains().storage().get<dem::field::Velocity>()) vmax = std::max(vmax, x.norm());
  }
  io::write_checkpoint(dir / "end.ckp", a.solver);
  CHECK(vmax > 0.01);

  // restart: an empty coupled solver of the same type and box; the scene comes from the file
  Tank::Solver b(a.tank.domain(), Tank::fluid_params(0.004), Tank::grain_params(), Tank::law_params(2e4));
  io::read_checkpoint(dir / "mid.ckp", b);
  CHECK(b.steps() == half);
  for (int k = 0; k < half; ++k) b.step();
  io::write_checkpoint(dir / "restarted.ckp", b);
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::vector<char>(std::istreambuf_iterator<char>(in), {});
  };
  CHECK(slurp(dir / "restarted.ckp") == slurp(dir / "end.ckp"));

  // a coupled checkpoint is not a fluid checkpoint
  Tank::Fluid fluid(a.tank.domain(), Tank::fluid_params(0.004));
  CHECK_THROWS_WITH(io::read_checkpoint(dir / "mid.ckp", fluid), Catch::Contains("'Coupled' found where 'mps::Fluid'"));
  parallel::set_threads(threads);
}

TEST_CASE("coupled: two runs of the same scene are identical for a fixed thread count", "[solver][checkpoint]") {
  const int threads = parallel::max_threads();
  for (int nt : {1, 2}) {
    parallel::set_threads(nt);
    Tank a(0.004, 0.04, 0.04, 2e4), b(0.004, 0.04, 0.04, 2e4);
    drop_grains(a);
    drop_grains(b);
    for (int k = 0; k < 50; ++k) {
      a.solver.step();
      b.solver.step();
    }
    INFO(nt << " thread(s)");
    CHECK(state_bytes(a.solver) == state_bytes(b.solver));
  }
  parallel::set_threads(threads);
}
