// The binary archive under checkpoints: values come back as written, every mismatch is refused by name,
// and a short or lying buffer is an error, never a read past the end.
#include <catch2/catch.hpp>
#include <demps/core/state_archive.hpp>

#include <cmath>
#include <limits>

using namespace demps;

namespace {
using Storage = ParticleStorage<3, double, FieldList<field::Position, field::Velocity, field::Id, field::Pressure>>;

ArchiveReader reader_of(const ArchiveWriter& w) { return ArchiveReader(w.bytes()); }
}  // namespace

TEST_CASE("archive: numbers, Eigen vectors, text and vectors round-trip exactly", "[core][archive]") {
  ArchiveWriter w;
  w.tag("block");
  w.put(std::int64_t(-42));
  w.put(std::numeric_limits<double>::denorm_min());
  w.put(-0.0);
  w.put(Vec<3, double>(1.0 / 3.0, -2.5e-300, 7.0));
  w.text("a name with spaces");
  w.put_vector(std::vector<float>{1.5f, -2.25f});
  w.put_vector(std::vector<Vec<2, double>>{Vec<2, double>(1, 2), Vec<2, double>(3, 4)});

  auto r = reader_of(w);
  r.expect("block");
  CHECK(r.get<std::int64_t>() == -42);
  CHECK(r.get<double>() == std::numeric_limits<double>::denorm_min());
  CHECK(std::signbit(r.get<double>()));
  CHECK(r.get<Vec<3, double>>() == Vec<3, double>(1.0 / 3.0, -2.5e-300, 7.0));
  CHECK(r.text() == "a name with spaces");
  std::vector<float> f;
  r.get_vector(f, "floats", 2);
  CHECK(f == std::vector<float>{1.5f, -2.25f});
  std::vector<Vec<2, double>> v;
  r.get_vector(v, "vectors");
  REQUIRE(v.size() == 2);
  CHECK(v[1] == Vec<2, double>(3, 4));
  CHECK(r.at_end());
}

TEST_CASE("archive: a wrong block, a wrong length and a truncated buffer are refused", "[core][archive]") {
  ArchiveWriter w;
  w.tag("fluid");
  w.put_vector(std::vector<double>{1, 2, 3});
  {
    auto r = reader_of(w);
    CHECK_THROWS_WITH(r.expect("grains"), Catch::Contains("'fluid' found where 'grains' was expected"));
  }
  {
    auto r = reader_of(w);
    r.expect("fluid");
    std::vector<double> v;
    CHECK_THROWS_WITH(r.get_vector(v, "pressure", 4), Catch::Contains("'pressure' has 3 entries, expected 4"));
  }
  {
    auto bytes = w.bytes();
    bytes.resize(bytes.size() - 1);
    ArchiveReader r(bytes);
    r.expect("fluid");
    std::vector<double> v;
    CHECK_THROWS_WITH(r.get_vector(v, "pressure"), Catch::Contains("file ends first"));
  }
  {  // a length field that claims more than the buffer holds must not allocate or read past the end
    ArchiveWriter lie;
    lie.put(std::uint64_t(1) << 60);
    ArchiveReader r(lie.bytes());
    CHECK_THROWS_AS(r.text(), ArchiveError);
  }
}

TEST_CASE("archive: a storage comes back field by field; another field set or box is refused", "[core][archive]") {
  Storage s;
  s.resize(3);
  s.get<field::Position>()[2] = Vec<3, double>(0.1, 0.2, 0.3);
  s.get<field::Id>() = {7, 8, 9};
  s.get<field::Pressure>()[1] = 1234.5;
  ArchiveWriter w;
  save_storage(w, s);
  Storage back;
  auto r = reader_of(w);
  load_storage(r, back);
  CHECK(back.size() == 3);
  CHECK(back.get<field::Position>() == s.get<field::Position>());
  CHECK(back.get<field::Id>() == s.get<field::Id>());
  CHECK(back.get<field::Pressure>() == s.get<field::Pressure>());
  CHECK(field_names(s) == "position,velocity,id,pressure");

  ParticleStorage<3, double, FieldList<field::Position, field::Mass, field::Id, field::Pressure>> other;
  auto r2 = reader_of(w);
  CHECK_THROWS_WITH(load_storage(r2, other), Catch::Contains("'velocity' found where 'mass' was expected"));

  const Box<3, double> box(Vec<3, double>::Zero(), Vec<3, double>::Ones(), {true, false, false});
  ArchiveWriter wb;
  save_box(wb, box);
  auto rb = reader_of(wb);
  CHECK_NOTHROW(check_box(rb, box));
  const Box<3, double> shifted(Vec<3, double>::Zero(), Vec<3, double>(1, 1, 2), {true, false, false});
  auto rb2 = reader_of(wb);
  CHECK_THROWS_WITH(check_box(rb2, shifted), Catch::Contains("box upper corner"));
}
