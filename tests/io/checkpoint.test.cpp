// Checkpoint files: written atomically, read back exactly; a file that is not a checkpoint, of another
// version, truncated or corrupt is refused with its name and the reason.
#include <catch2/catch.hpp>
#include <demps/io/checkpoint.hpp>

#include <filesystem>
#include <fstream>

using namespace demps;
namespace fs = std::filesystem;

namespace {
struct State {
  std::vector<double> x;
  std::int64_t step = 0;
  void save_state(ArchiveWriter& w) const {
    w.tag("State");
    w.put(step);
    w.put_vector(x);
  }
  void load_state(ArchiveReader& r) {
    r.expect("State");
    step = r.get<std::int64_t>();
    r.get_vector(x, "x");
  }
};

fs::path scratch(const char* name) {
  const fs::path dir = fs::temp_directory_path() / "demps-checkpoint-test";
  fs::create_directories(dir);
  return dir / name;
}
std::vector<char> slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void spit(const fs::path& p, const std::vector<char>& b) {
  std::ofstream out(p, std::ios::binary);
  out.write(b.data(), std::streamsize(b.size()));
}
}  // namespace

TEST_CASE("checkpoint file: round trip, no temporary left, same state same bytes", "[io][checkpoint]") {
  const auto path = scratch("a.ckp");
  State s{{1.0, 2.5, -3.0}, 17};
  io::write_checkpoint(path, s);
  CHECK_FALSE(fs::exists(path.string() + ".tmp"));
  State back;
  io::read_checkpoint(path, back);
  CHECK(back.step == 17);
  CHECK(back.x == s.x);
  const auto path2 = scratch("b.ckp");
  io::write_checkpoint(path2, back);
  CHECK(slurp(path) == slurp(path2));
}

TEST_CASE("checkpoint file: bad files are refused with the reason", "[io][checkpoint]") {
  const auto path = scratch("c.ckp");
  io::write_checkpoint(path, State{{1.0, 2.0}, 3});
  const auto good = slurp(path);
  State s;
  SECTION("missing") { CHECK_THROWS_WITH(io::read_checkpoint(scratch("none.ckp"), s), Catch::Contains("cannot open")); }
  SECTION("not a checkpoint") {
    spit(path, std::vector<char>(64, 'x'));
    CHECK_THROWS_WITH(io::read_checkpoint(path, s), Catch::Contains("not a demps checkpoint"));
  }
  SECTION("another version") {
    auto b = good;
    b[8] = char(b[8] + 1);
    spit(path, b);
    CHECK_THROWS_WITH(io::read_checkpoint(path, s), Catch::Contains("format version 2"));
  }
  SECTION("truncated") {
    auto b = good;
    b.resize(b.size() - 3);
    spit(path, b);
    CHECK_THROWS_WITH(io::read_checkpoint(path, s), Catch::Contains("truncated"));
  }
  SECTION("one flipped bit") {
    auto b = good;
    b[b.size() - 12] = char(b[b.size() - 12] ^ 4);
    spit(path, b);
    CHECK_THROWS_WITH(io::read_checkpoint(path, s), Catch::Contains("checksum"));
  }
  SECTION("another solver type") {
    struct Other {
      void save_state(ArchiveWriter&) const {}
      void load_state(ArchiveReader& r) { r.expect("Other"); }
    } o;
    CHECK_THROWS_WITH(io::read_checkpoint(path, o), Catch::Contains(path.string()) && Catch::Contains("'State' found"));
  }
}

TEST_CASE("checkpoint file names: '*' becomes the step", "[io][checkpoint]") {
  CHECK(io::checkpoint_path("out/run.*.ckp", 1200).string() == "out/run.1200.ckp");
  CHECK(io::checkpoint_path("out/run.ckp", 1200).string() == "out/run.ckp");
}
