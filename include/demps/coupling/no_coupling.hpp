#pragma once
// NoCoupling: fluid and grains side by side with no exchange. An empty type with empty parameters; the
// coupled solver then does exactly what the two solvers do on their own (tests/solver/coupled.test.cpp
// checks it bit for bit) and adds nothing to its size.
#include <vector>

namespace demps::coupling {

struct NoCoupling {
  static constexpr const char* name = "none";
  template <class Fluid, class Grains>
  struct bind {
    struct Parameters {};
    bind() = default;
    explicit bind(const Parameters&) {}
    const std::vector<typename Fluid::VecT>* before_fluid(Fluid&, Grains&) { return nullptr; }
    void after_fluid(Fluid&, Grains&, typename Fluid::scalar) {}
  };
};

}  // namespace demps::coupling
