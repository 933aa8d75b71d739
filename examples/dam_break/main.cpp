// The dam break of Martin & Moyce (1952): a water column of width L and height 2L collapses in a tank of
// length 4L. The surge front x_front(t) is compared, in Z = x_front/L against T = t sqrt(2g/L), with the
// experiment (GUIDE.md section 3) until it reaches the far wall.
//   dam_break --out out/dam_break [--dim 2|3] [--l0 0.0073] [--variant enhanced] [--probe x,y[,z]]... [--vtk]
// Writes front.csv (t, x_front, T, Z), probes.csv (t, p0, p1, ..., f0, f1, ...) and summary.json with
// front_rmse. p<k> is the pressure of the wall particle nearest to the k-th --probe point, f<k> the fluid's
// pressure extrapolated to the point itself (a sensor in the wall face: give a point on the face).
#include "common/mps_case.hpp"

#include <demps/io/csv_writer.hpp>
#include <demps/io/run_main.hpp>
#include <demps/mps/face_probe.hpp>

#include <array>
#include <cmath>
#include <sstream>

using namespace demps;

namespace {
// Martin & Moyce (1952), n^2 = 2 (column height 2a): (T, Z) with T = t sqrt(2g/a), Z = x/a.
constexpr std::array<std::array<double, 2>, 10> martin_moyce = {{{0.832, 1.217}, {1.219, 1.474}, {1.997, 2.292},
                                                                 {2.547, 2.995}, {3.345, 4.134}, {4.034, 4.944},
                                                                 {4.418, 5.881}, {5.091, 6.980}, {5.685, 7.945},
                                                                 {6.306, 8.966}}};

struct Case {
  examples::MpsFlags f;
  // The tank walls are 6 L high: the run-up jet on the far wall climbs about 0.8 m (5.5 L) and the
  // returning wave overtops a 3 L wall on the left at t = 0.6-0.7 s.
  double tank_length = 4 * 0.146, tank_height = 6 * 0.146, column_width = 0.146, column_height = 2 * 0.146;
  double depth = 0.146;  // 3D: tank and column extent along y
  double headroom = 0;   // free space above the tank [m]; 0: one tank height
  double g = 9.81;
  std::vector<std::string> probes;
};

std::vector<double> parse_point(const std::string& s, int dim) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto x = io::detail::parse_finite<double>(item);
    if (!x) throw InvalidParameter("--probe", s, fmt::format("{} comma-separated finite numbers", dim));
    v.push_back(*x);
  }
  if (int(v.size()) != dim) throw InvalidParameter("--probe", s, fmt::format("{} comma-separated finite numbers", dim));
  return v;
}

/// Root-mean-square of Z_sim(T_ref) - Z_ref over the reference points the front reached before the wall.
double front_rmse(const std::vector<double>& T, const std::vector<double>& Z, double z_wall, int& used) {
  double sum = 0;
  used = 0;
  for (const auto& [tr, zr] : martin_moyce) {
    if (zr >= z_wall || T.empty() || tr > T.back()) continue;
    std::size_t k = 1;
    while (k < T.size() && T[k] < tr) ++k;
    if (k >= T.size()) continue;
    const double a = (tr - T[k - 1]) / std::max(1e-300, T[k] - T[k - 1]);
    const double z = Z[k - 1] + a * (Z[k] - Z[k - 1]);
    sum += (z - zr) * (z - zr);
    ++used;
  }
  return used ? std::sqrt(sum / used) : std::numeric_limits<double>::quiet_NaN();
}

template <class Fluid>
void run(const Case& c) {
  using T = typename Fluid::scalar;
  constexpr int D = Fluid::dim;
  using V = Vec<D, T>;
  const auto p = examples::gravity_case_params<Fluid>(c.f, c.g, std::sqrt(2.0 * c.g * c.column_height));
  V size = V::Zero();
  size[0] = T(c.tank_length);
  if constexpr (D == 3) size[1] = T(c.depth);
  size[D - 1] = T(c.tank_height);
  const auto tank = examples::open_tank<Fluid>(size, p, T(c.headroom > 0 ? c.headroom : c.tank_height));
  Fluid fluid(tank.domain(), p);
  scene::build_tank_walls(tank, [&](const V& x, mps::ParticleKind k) { fluid.add(x, k); });
  V col = tank.hi;
  col[0] = T(c.column_width);
  col[D - 1] = T(c.column_height);
  scene::build_fluid_block(tank.lo, col, p.l0, [&](const V& x) { fluid.add(x, mps::ParticleKind::Fluid); });

  // Probes: the wall particle nearest to each point, followed by id (p<k>), and a face sensor at the point
  // itself (f<k>: the fluid's pressure extrapolated to it from the fluid within re, mps/face_probe.hpp;
  // nan while no water is there).
  std::vector<std::int64_t> probe_ids;
  std::vector<mps::FacePressureProbe<D, T>> faces;
  for (const auto& s : c.probes) {
    const auto pt = parse_point(s, D);
    V q;
    for (int a = 0; a < D; ++a) q[a] = T(pt[std::size_t(a)]);
    probe_ids.push_back(mps::nearest_wall_id(fluid, q));
    faces.emplace_back(q, p.re_over_l0 * p.l0);
  }

  const double L = c.column_width, tscale = std::sqrt(2.0 * c.g / L);
  const double x_wall = c.tank_length - 0.5 * c.f.l0;  // front particle centre touching the wall
  std::vector<double> t_front, x_front, T_front, Z_front;
  std::vector<std::vector<double>> probe_series(2 * probe_ids.size() + 1);
  bool reached_wall = false;
  double output_seconds = 0;
  auto write_series = [&] {
    const std::filesystem::path out(c.f.out);
    io::CsvTable::from_columns({"t", "x_front", "T", "Z"}, t_front, x_front, T_front, Z_front).write(out / "front.csv");
    std::vector<std::string> header{"t"};
    for (std::size_t k = 0; k < probe_ids.size(); ++k) header.push_back(fmt::format("p{}", k));
    for (std::size_t k = 0; k < faces.size(); ++k) header.push_back(fmt::format("f{}", k));
    io::CsvTable table(header);
    for (std::size_t r = 0; r < probe_series[0].size(); ++r) {
      std::vector<double> row;
      for (const auto& s : probe_series) row.push_back(s[r]);
      table.add_row(std::span<const double>(row));
    }
    table.write(out / "probes.csv");
  };
  const auto run = examples::run_fluid(fluid, c.f, output_seconds, [&](const Fluid& fl) {
    const auto& x = fl.particles().template get<field::Position>();
    const auto& kind = fl.particles().template get<mps::field::Kind>();
    double xf = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (kind[i] == std::uint8_t(mps::ParticleKind::Fluid)) xf = std::max(xf, double(x[i][0]));
    if (!reached_wall) {
      t_front.push_back(double(fl.time()));
      x_front.push_back(xf);
      T_front.push_back(double(fl.time()) * tscale);
      Z_front.push_back(xf / L);
      reached_wall = xf >= x_wall;
    }
    if (!probe_ids.empty()) {
      const auto& id = fl.particles().template get<field::Id>();
      const auto& pr = fl.particles().template get<field::Pressure>();
      probe_series[0].push_back(double(fl.time()));
      for (std::size_t k = 0; k < probe_ids.size(); ++k)
        for (std::size_t i = 0; i < id.size(); ++i)
          if (id[i] == probe_ids[k]) probe_series[k + 1].push_back(double(pr[i]));
      for (std::size_t k = 0; k < faces.size(); ++k) probe_series[probe_ids.size() + k + 1].push_back(faces[k].read(fl));
    }
  }, write_series);
  int used = 0;
  const double rmse = front_rmse(T_front, Z_front, c.tank_length / L, used);
  {
    ScopedTimer t(output_seconds);
    write_series();
  }
  auto s = examples::mps_summary("dam_break", fluid, c.f, run, output_seconds);
  s.metric("front_rmse", rmse).metric("front_points_compared", double(used));
  s.metric("front_Z_final", Z_front.empty() ? 0.0 : Z_front.back());
  s.parameter("tank_length", c.tank_length).parameter("column_width", c.column_width)
      .parameter("column_height", c.column_height).parameter("tank_height", c.tank_height);
  std::printf("dam_break %s %dD: front rmse (Z) = %.4f over %d points, %ld steps\n", Fluid::variant().c_str(), D,
              rmse, used, fluid.steps());
  io::finish_run(s, c.f.out);
}
}  // namespace

int main(int argc, char** argv) {
  return io::run_main(argc, argv, [](int ac, char** av) {
    Case c;
    c.f.out = "out/dam_break";
    c.f.l0 = 0.146 / 20;
    c.f.end_time = 0.3;
    io::CommandLine cli("dam_break", "dam break of Martin & Moyce (1952): surge front against the experiment");
    examples::add_mps_flags(cli, c.f);
    cli.add("--tank-length", c.tank_length, "tank length [m]").greater_than(0.0).at_most(100.0);
    cli.add("--tank-height", c.tank_height, "tank height [m]").greater_than(0.0).at_most(100.0);
    cli.add("--column-width", c.column_width, "water column width L [m]").greater_than(0.0).at_most(100.0);
    cli.add("--column-height", c.column_height, "water column height [m]").greater_than(0.0).at_most(100.0);
    cli.add("--depth", c.depth, "3D: tank and column extent along y [m]").greater_than(0.0).at_most(100.0);
    cli.add("--headroom", c.headroom, "free space above the tank [m] (0: one tank height)").at_least(0.0).at_most(1000.0);
    cli.add("--probe", c.probes, "pressure probe at the wall point x,y[,z] (repeatable)");
    if (cli.parse(ac, av) == io::ParseResult::help) return 0;
    if (c.column_width > c.tank_length || c.column_height > c.tank_height)
      throw InvalidParameter("--column-width/--column-height", fmt::format("{}/{}", c.column_width, c.column_height),
                             "a column inside the tank (<= --tank-length/--tank-height)");
    if (c.column_width < 4 * c.f.l0 || c.column_height < 4 * c.f.l0)
      throw InvalidParameter("--l0", fmt::format("{}", c.f.l0), "at most a quarter of the column size");
    for (const auto& s : c.probes) parse_point(s, c.f.dim);
    examples::validate(c.f);
    parallel::set_threads(c.f.threads);
    std::filesystem::create_directories(c.f.out);
    examples::dispatch_fluid(c.f, [&]<class Fluid>() { run<Fluid>(c); });
    return 0;
  });
}
