// Kernel concept: both kernels in both dimensions and precisions pass; look-alikes do not.
#include <demps/kernel.hpp>

namespace {
using namespace demps::kernel;
static_assert(Kernel<Wendland<2, float>> && Kernel<Wendland<3, double>>);
static_assert(Kernel<KoshizukaOka<2, double>> && Kernel<KoshizukaOka<3, float>>);
static_assert(KernelTemplate<Wendland> && KernelTemplate<KoshizukaOka>);

struct MissingSecondDerivative {
  using scalar = double;
  static constexpr int dim = 3;
  double radius() const { return 1; }
  double w(double) const { return 0; }
  double dw(double) const { return 0; }
};
struct WrongDimension {
  using scalar = double;
  static constexpr int dim = 4;
  double radius() const { return 1; }
  double w(double) const { return 0; }
  double dw(double) const { return 0; }
  double d2w(double) const { return 0; }
};
struct IntegerScalar {
  using scalar = int;
  [[maybe_unused]] static constexpr int dim = 3;
  int radius() const { return 1; }
  int w(int) const { return 0; }
  int dw(int) const { return 0; }
  int d2w(int) const { return 0; }
};
static_assert(!Kernel<MissingSecondDerivative>);
static_assert(!Kernel<WrongDimension>);
static_assert(!Kernel<IntegerScalar>);
static_assert(!Kernel<double>);
}  // namespace
