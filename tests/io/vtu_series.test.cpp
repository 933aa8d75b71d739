// A time series: numbered .vtu files plus a .pvd that lists them with their times; the .pvd is
// rewritten (atomically) after every frame, and each frame reads back in VTK with its own positions.
#include "io_test_support.hpp"
#include "vtk_dump.hpp"

#include <demps/io/vtu_series.hpp>

using namespace demps;
using demps_test::TempDir;

TEMPLATE_TEST_CASE_SIG("VTU series writes frames and a .pvd that VTK can follow", "[io][pvd]", ((int D, class T), D, T),
                       (2, float), (3, double)) {
  TempDir dir;
  io::VtuSeries series(dir / "out" / "frames", "particles");
  const std::vector<double> times = {0.0, 1.0 / 3.0, 2.5e-3 + 1.0};
  std::vector<Vec<D, T>> pts(3);
  std::vector<T> p(3);
  for (std::size_t f = 0; f < times.size(); ++f) {
    for (std::size_t i = 0; i < pts.size(); ++i) {
      pts[i] = Vec<D, T>::Constant(static_cast<T>(double(f) + 0.125 * double(i)));
      p[i] = static_cast<T>(-double(f * 10 + i));
    }
    io::VtuFrame<D, T> frame(pts);
    frame.add("pressure", p);
    const auto written = series.write(frame, times[f]);
    CHECK(written.filename().string() == fmt::format("particles_{:06d}.vtu", f));
    CHECK(series.frames() == f + 1);
    // After every frame the .pvd is complete and lists exactly the frames written so far.
    const std::string pvd = demps_test::read_file(dir / "out" / "frames" / "particles.pvd");
    CHECK(pvd.find("</VTKFile>") != std::string::npos);
    CHECK(series.collection().entries().size() == f + 1);
  }
  const auto listing = demps_test::listing(dir / "out" / "frames");
  CHECK(listing == std::vector<std::string>{"particles.pvd", "particles_000000.vtu", "particles_000001.vtu",
                                            "particles_000002.vtu"});

  const auto dump = demps_test::parse_dump(demps_test::run_python(
      demps_test::test_script("vtk_dump.py"), {(dir / "out" / "frames" / "particles.pvd").string()}));
  REQUIRE(dump.pvds.size() == 1);
  REQUIRE(dump.pvds[0].datasets.size() == 3);
  REQUIRE(dump.files.size() == 3);
  for (std::size_t f = 0; f < 3; ++f) {
    CHECK(demps_test::to_double(dump.pvds[0].datasets[f].first) == times[f]);
    CHECK(dump.pvds[0].datasets[f].second == fmt::format("particles_{:06d}.vtu", f));  // relative to the .pvd
    const auto& v = dump.files[f];
    CHECK(v.points == 3);
    REQUIRE(v.time.has_value());
    CHECK(*v.time == times[f]);
    REQUIRE(v.xyz.size() == 9);
    for (std::size_t i = 0; i < 3; ++i) {
      CHECK(demps_test::to_double(v.xyz[3 * i]) == static_cast<double>(static_cast<T>(double(f) + 0.125 * double(i))));
      CHECK(demps_test::to_double(v.xyz[3 * i + 2]) == (D == 3 ? demps_test::to_double(v.xyz[3 * i]) : 0.0));
      CHECK(demps_test::to_double(v.arrays.at("pressure").values[i]) == -double(f * 10 + i));
    }
  }
}

TEST_CASE("PVD entries are stored relative to the collection's directory", "[io][pvd]") {
  TempDir dir;
  std::filesystem::create_directories(dir / "a" / "b");
  io::PvdWriter pvd(dir / "a" / "run.pvd");
  pvd.add(0.5, dir / "a" / "b" / "f.vtu");
  pvd.add(1.5, dir / "c.vtu");
  REQUIRE(pvd.entries().size() == 2);
  CHECK(pvd.entries()[0].file == "b/f.vtu");
  CHECK(pvd.entries()[1].file == "../c.vtu");
  CHECK_THROWS_AS(pvd.add(std::numeric_limits<double>::infinity(), dir / "x.vtu"), InvalidParameter);
  CHECK(pvd.entries().size() == 2);
  const std::string text = demps_test::read_file(dir / "a" / "run.pvd");
  CHECK(text.find("timestep=\"0.5\"") != std::string::npos);
  CHECK(text.find("file=\"../c.vtu\"") != std::string::npos);
  CHECK_THROWS_AS(io::VtuSeries(dir.path(), "a/b"), InvalidParameter);
}

TEST_CASE("PVD resume after a restart keeps the frames up to the restart time, exactly", "[io][pvd][checkpoint]") {
  TempDir dir;
  const double t1 = 0.1 + 0.2;  // a time that prints with 17 digits
  {
    io::PvdWriter pvd(dir / "run.pvd");
    pvd.add(0.0, dir / "f_0.vtu");
    pvd.add(t1, dir / "a&b.vtu");  // escaped in the XML, unescaped on reading
    pvd.add(0.5, dir / "f_2.vtu");
    pvd.add(0.7, dir / "f_3.vtu");
  }
  io::PvdWriter resumed(dir / "run.pvd");
  resumed.resume_before(0.5);
  REQUIRE(resumed.entries().size() == 3);
  CHECK(resumed.entries()[1].time == t1);
  CHECK(resumed.entries()[1].file == "a&b.vtu");
  CHECK(resumed.entries()[2].time == 0.5);
  resumed.resume_before(0.4);  // the file was rewritten with the three kept frames
  CHECK(resumed.entries().size() == 2);
  io::PvdWriter none(dir / "absent.pvd");
  none.resume_before(1.0);
  CHECK(none.entries().empty());
}
