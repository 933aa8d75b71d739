// CSV: every double (including the awkward ones) reads back bit for bit; headers are quoted per RFC 4180;
// the appender keeps files line-complete across reopen.
#include "io_test_support.hpp"

#include <demps/io/csv_writer.hpp>

#include <bit>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

using namespace demps;
using demps_test::TempDir;

namespace {
std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') out.push_back(cur), cur.clear();
    else cur += c;
  }
  out.push_back(cur);
  return out;
}
double parse(const std::string& s) {
  double v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  REQUIRE(ec == std::errc{});
  REQUIRE(p == s.data() + s.size());
  return v;
}
}  // namespace

TEST_CASE("CSV round-trips every double exactly", "[io][csv]") {
  TempDir dir;
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> values = {0.1, 1.0 / 3.0, -2.0 / 7.0, 1e-300, 4.9406564584124654e-324, 1.7976931348623157e308,
                                      123456789012345678.0, -0.0, 3.0, 0.1f, inf, -inf};
  io::CsvTable t({"z", "value"});
  for (std::size_t i = 0; i < values.size(); ++i) t.add_row({double(i), values[i]});
  t.add_row({99.0, std::nan("")});
  t.write(dir / "t.csv");
  CHECK(demps_test::listing(dir.path()) == std::vector<std::string>{"t.csv"});
  const auto ls = lines(demps_test::read_file(dir / "t.csv"));
  REQUIRE(ls.size() == values.size() + 2);
  CHECK(ls[0] == "z,value");
  for (std::size_t i = 0; i < values.size(); ++i) {
    const auto c = cells(ls[i + 1]);
    REQUIRE(c.size() == 2);
    CHECK(parse(c[0]) == double(i));
    CHECK(std::bit_cast<std::uint64_t>(parse(c[1])) == std::bit_cast<std::uint64_t>(values[i]));  // -0.0 too
  }
  CHECK(std::isnan(parse(cells(ls.back())[1])));
  CHECK_THROWS_AS(t.add_row({1.0}), InvalidParameter);
  CHECK_THROWS_AS(io::CsvTable({}), InvalidParameter);
}

TEST_CASE("CSV tables from columns; headers quoted when needed", "[io][csv]") {
  const std::vector<float> z = {0.5f, 1.5f};
  const std::vector<int> n = {3, -4};
  const std::vector<double> u = {1e-3, 2e-3};
  auto t = io::CsvTable::from_columns({"z [m]", "count, total", "say \"u\""}, z, n, u);
  CHECK(t.to_string() == "z [m],\"count, total\",\"say \"\"u\"\"\"\n0.5,3,0.001\n1.5,-4,0.002\n");
  const std::vector<double> short_col = {1.0};
  CHECK_THROWS_AS(io::CsvTable::from_columns({"a", "b"}, u, short_col), InvalidParameter);
  CHECK_THROWS_AS(io::CsvTable::from_columns({"a", "b", "c"}, u, u), InvalidParameter);
}

TEST_CASE("CSV appender flushes every row and continues a file after a restart", "[io][csv]") {
  TempDir dir;
  const auto p = dir / "series.csv";
  {
    io::CsvAppender a(p, {"t", "E"});
    a.row({0.0, 1.25});
    // Flushed: another reader sees the row while the writer is still open.
    CHECK(demps_test::read_file(p) == "t,E\n0,1.25\n");
    a.row({0.5, 1.0 / 3.0});
    CHECK_THROWS_AS(a.row({1.0}), InvalidParameter);
  }
  // Simulate a run killed in the middle of a row, then a restart in append mode.
  demps_test::write_text(p, demps_test::read_file(p) + "1.0,0.9");
  {
    io::CsvAppender a(p, {"t", "E"}, io::CsvAppender::Mode::append);
    a.row({1.0, 0.75});
  }
  const auto ls = lines(demps_test::read_file(p));
  REQUIRE(ls.size() == 4);
  CHECK(ls[0] == "t,E");
  CHECK(parse(cells(ls[2])[1]) == 1.0 / 3.0);
  CHECK(ls[3] == "1,0.75");
  CHECK_THROWS_AS(io::CsvAppender(p, {"t", "other"}, io::CsvAppender::Mode::append), io::IoError);
  CHECK(lines(demps_test::read_file(p)).size() == 4);  // refused append did not touch it
  // Append to a file that does not exist yet: header first.
  { io::CsvAppender a(dir / "new.csv", {"x"}, io::CsvAppender::Mode::append); a.row({2.0}); }
  CHECK(demps_test::read_file(dir / "new.csv") == "x\n2\n");
  CHECK_THROWS_AS(io::CsvAppender(dir / "nope" / "x.csv", {"x"}), io::IoError);
  // A run killed while writing the header: the restart starts the file again.
  demps_test::write_text(dir / "cut.csv", "time,ene");
  { io::CsvAppender a(dir / "cut.csv", {"time", "energy"}, io::CsvAppender::Mode::append); a.row({1.0, 2.0}); }
  CHECK(demps_test::read_file(dir / "cut.csv") == "time,energy\n1,2\n");
}

TEST_CASE("CSV appender after a restart cuts the rows written after the restart time", "[io][csv][checkpoint]") {
  TempDir dir;
  const auto p = dir / "ts.csv";
  {
    io::CsvAppender a(p, {"t", "u"});
    for (double t : {0.0, 0.1, 0.2, 0.3}) a.row({t, 2 * t});
  }
  {
    io::CsvAppender a(p, {"t", "u"}, io::CsvAppender::Mode::append, 0.1);
    a.row({0.2, 7.0});
  }
  CHECK(demps_test::read_file(p) == "t,u\n0,0\n0.1,0.2\n0.2,7\n");
}
