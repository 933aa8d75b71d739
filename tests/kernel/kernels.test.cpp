// Mathematical invariants of every kernel, for D in {2,3} and T in {float,double}.
#include <demps/kernel.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace demps;
using namespace demps::kernel;

#define DEMPS_ALL_KERNELS                                                                                  \
  (Wendland<2, float>), (Wendland<2, double>), (Wendland<3, float>), (Wendland<3, double>),                 \
      (KoshizukaOka<2, float>), (KoshizukaOka<2, double>), (KoshizukaOka<3, float>), (KoshizukaOka<3, double>)

TEMPLATE_TEST_CASE("kernel vanishes at and beyond re and is positive and decreasing inside", "[kernel]",
                   DEMPS_ALL_KERNELS) {
  using T = typename TestType::scalar;
  STATIC_REQUIRE(Kernel<TestType>);
  const T re = T(0.021);
  const TestType k(re);
  CHECK(k.radius() == re);
  CHECK(k.w(re) == T(0));
  CHECK(k.w(T(1.5) * re) == T(0));
  CHECK(k.dw(T(1.5) * re) == T(0));
  CHECK(k.d2w(T(1.5) * re) == T(0));
  T prev = k.w(T(0.01) * re);
  for (int i = 2; i < 100; ++i) {
    const T r = re * T(i) / T(100);
    const T w = k.w(r);
    CHECK(w > T(0));
    CHECK(w < prev);
    CHECK(k.dw(r) < T(0));
    prev = w;
  }
}

TEMPLATE_TEST_CASE("kernel derivatives agree with central finite differences", "[kernel]", (Wendland<2, double>),
                   (Wendland<3, double>), (KoshizukaOka<2, double>), (KoshizukaOka<3, double>)) {
  const double re = 0.021;
  const TestType k(re);
  const double h = 1e-6 * re;
  for (double q : {0.1, 0.25, 0.4, 0.5, 0.63, 0.8, 0.95}) {
    const double r = q * re;
    const double fd1 = (k.w(r + h) - k.w(r - h)) / (2 * h);
    const double fd2 = (k.dw(r + h) - k.dw(r - h)) / (2 * h);
    const double s1 = std::abs(k.dw(r)) + 1.0 / re;
    const double s2 = std::abs(k.d2w(r)) + 1.0 / (re * re);
    CHECK(std::abs(fd1 - k.dw(r)) < 1e-7 * s1);
    CHECK(std::abs(fd2 - k.d2w(r)) < 1e-7 * s2);
  }
}

TEMPLATE_TEST_CASE("w'/r and the radial Laplacian: a kernel's own members agree with the composed forms", "[kernel]",
                   (Wendland<2, double>), (Wendland<3, double>), (Wendland<2, float>), (Wendland<3, float>),
                   (KoshizukaOka<2, double>), (KoshizukaOka<3, double>)) {
  using T = typename TestType::scalar;
  constexpr int D = TestType::dim;
  const T re = T(0.031);
  const TestType k(re);
  const T tol = std::is_same_v<T, float> ? T(2e-6) : T(1e-14);
  for (int s = 1; s <= 200; ++s) {
    const T r = re * T(s) / T(200);  // to r = re, where every form must give 0
    const T dwr = k.dw(r) / r, lap = k.d2w(r) + T(D - 1) * k.dw(r) / r;
    const T scale1 = std::abs(dwr) + T(1) / (re * re), scale2 = std::abs(lap) + T(1) / (re * re);
    CHECK(std::abs(kernel::dw_over_r(k, r) - dwr) <= tol * scale1);
    CHECK(std::abs(kernel::radial_laplacian(k, r) - lap) <= tol * scale2);
  }
  CHECK(kernel::dw_over_r(k, re) == T(0));
  CHECK(kernel::radial_laplacian(k, T(1.5) * re) == T(0));
}

TEMPLATE_TEST_CASE("Wendland is C2 at the support edge and flat at the centre", "[kernel]", (Wendland<2, double>),
                   (Wendland<3, float>), (Wendland<3, double>)) {
  using T = typename TestType::scalar;
  const T re = T(1);
  const TestType k(re);
  const T just_inside = re * (T(1) - T(1e-3));
  CHECK(std::abs(k.w(just_inside)) < T(1e-11));  // (1e-3)^4 * 5 = 5e-12
  CHECK(std::abs(k.dw(just_inside)) < T(3e-8));             // 20 * 1e-9
  CHECK(std::abs(k.d2w(just_inside)) < T(1e-4));            // 60 * 1e-6
  CHECK(k.w(T(0)) == T(1));
  CHECK(k.dw(T(0)) == T(0));
  CHECK(k.d2w(T(0)) == Approx(T(-20)));
}

TEST_CASE("Koshizuka-Oka slope at re is -1/re (the kernel is not smooth there)", "[kernel]") {
  const KoshizukaOka<2, double> k(2.0);
  CHECK(k.dw(2.0 * (1 - 1e-12)) == Approx(-0.5));
  CHECK(k.dw(2.0) == 0.0);
}

TEST_CASE("kernels refuse a non-positive or non-finite radius", "[kernel][errors]") {
  CHECK_THROWS_AS((Wendland<3, double>(0.0)), InvalidParameter);
  CHECK_THROWS_AS((KoshizukaOka<2, float>(-1.0f)), InvalidParameter);
  CHECK_THROWS_WITH((Wendland<2, double>(std::nan(""))), Catch::Contains("kernel radius re"));
}

// ---------------------------------------------------------------------------------------------------------
// n0 and lambda on lattices, checked against sums written out by hand from the list of lattice shells:
// {r^2 : multiplicity} for points with r < re (in units of l0).
namespace {
struct Shell {
  int r2;
  int count;
};
// 2D square lattice: r^2 = 1 (4), 2 (4), 4 (4) inside 2.1; plus 5 (8), 8 (4), 9 (4) inside 3.1.
constexpr Shell square21[] = {{1, 4}, {2, 4}, {4, 4}};
constexpr Shell square31[] = {{1, 4}, {2, 4}, {4, 4}, {5, 8}, {8, 4}, {9, 4}};
// 3D cubic lattice: 1 (6), 2 (12), 3 (8), 4 (6) inside 2.1; plus 5 (24), 6 (24), 8 (12), 9 (6 + 24) inside 3.1.
constexpr Shell cubic21[] = {{1, 6}, {2, 12}, {3, 8}, {4, 6}};
constexpr Shell cubic31[] = {{1, 6}, {2, 12}, {3, 8}, {4, 6}, {5, 24}, {6, 24}, {8, 12}, {9, 30}};

template <class F, std::size_t N>
void shell_sums(const Shell (&shells)[N], F w, double& n0, double& lambda, int& count) {
  double s = 0, s2 = 0;
  count = 0;
  for (const Shell& sh : shells) {
    const double r = std::sqrt(double(sh.r2));
    s += sh.count * w(r);
    s2 += sh.count * sh.r2 * w(r);
    count += sh.count;
  }
  n0 = s;
  lambda = s2 / s;
}
}  // namespace

TEST_CASE("n0 and lambda on square and cubic lattices match the hand-summed shells", "[kernel][lattice]") {
  const double l0 = 1.0;
  const auto ko = [](double re) { return [re](double r) { return re / r - 1.0; }; };
  const auto wl = [](double re) {
    return [re](double r) {
      const double q = r / re;
      return std::pow(1 - q, 4) * (1 + 4 * q);
    };
  };
  double n0, lambda;
  int count;
  // Koshizuka-Oka, 2D, re = 2.1: n0 = 4(2.1-1) + 4(2.1/sqrt2-1) + 4(2.1/2-1) = 6.5397..., the classic value.
  shell_sums(square21, ko(2.1), n0, lambda, count);
  CHECK(n0 == Approx(4 * 1.1 + 4 * (2.1 / std::sqrt(2.0) - 1) + 4 * 0.05));
  CHECK(n0 == Approx(6.5397).epsilon(1e-4));
  {
    const auto ref = lattice_reference(KoshizukaOka<2, double>(2.1 * l0), l0);
    CHECK(ref.neighbors == count);
    CHECK(ref.n0 == Approx(n0).epsilon(1e-12));
    CHECK(ref.lambda == Approx(lambda).epsilon(1e-12));
  }
  auto run = [&](auto kernel, auto weight, const auto& shells) {
    shell_sums(shells, weight, n0, lambda, count);
    const auto ref = lattice_reference(kernel, l0);
    CHECK(ref.neighbors == count);
    CHECK(ref.n0 == Approx(n0).epsilon(1e-12));
    CHECK(ref.lambda == Approx(lambda).epsilon(1e-12));
  };
  run(KoshizukaOka<2, double>(2.1), ko(2.1), square21);
  run(KoshizukaOka<2, double>(3.1), ko(3.1), square31);
  run(KoshizukaOka<3, double>(2.1), ko(2.1), cubic21);
  run(KoshizukaOka<3, double>(3.1), ko(3.1), cubic31);
  run(Wendland<2, double>(2.1), wl(2.1), square21);
  run(Wendland<2, double>(3.1), wl(3.1), square31);
  run(Wendland<3, double>(2.1), wl(2.1), cubic21);
  run(Wendland<3, double>(3.1), wl(3.1), cubic31);
  // Shell counts: 12 and 28 neighbours in 2D, 32 and 122 in 3D.
  CHECK(lattice_reference(Wendland<2, double>(2.1), 1.0).neighbors == 12);
  CHECK(lattice_reference(Wendland<2, double>(3.1), 1.0).neighbors == 28);
  CHECK(lattice_reference(Wendland<3, double>(2.1), 1.0).neighbors == 32);
  CHECK(lattice_reference(Wendland<3, double>(3.1), 1.0).neighbors == 122);
}

TEMPLATE_TEST_CASE("lattice reference scales with l0 as the kernel radius does", "[kernel][lattice]", float, double) {
  // n0 is dimensionless and depends only on re/l0; lambda scales with l0^2.
  const auto a = lattice_reference(Wendland<3, TestType>(TestType(3.1)), TestType(1));
  const auto b = lattice_reference(Wendland<3, TestType>(TestType(3.1 * 0.004)), TestType(0.004));
  CHECK(b.n0 == Approx(a.n0).epsilon(1e-5));
  CHECK(b.lambda == Approx(a.lambda * 0.004 * 0.004).epsilon(1e-5));
}
