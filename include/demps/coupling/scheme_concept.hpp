#pragma once
// The coupling role: how a fluid solver and a grain solver exchange information within one coupled step
// (docs/theory/coupling.md). A scheme S is a tag with S::bind<Fluid, Grains>, the state the scheme needs
// for that pair of solvers, which provides
//   before_fluid(fluid, grains) -> const std::vector<VecT>*   projection of the grains onto the fluid
//                                  (eqs. 3-5); returns the extra fluid acceleration by particle id, or null
//   after_fluid(fluid, grains, dt)                             fluid force on the grains (eqs. 6-7, 9)
// and S::name. NoCoupling is the empty scheme: nothing is stored and nothing is computed.
#include <concepts>
#include <string_view>
#include <vector>

namespace demps::coupling {

template <class S, class Fluid, class Grains>
concept CouplingScheme =
    requires { typename S::template bind<Fluid, Grains>; } &&
    std::default_initializable<typename S::template bind<Fluid, Grains>::Parameters> &&
    std::constructible_from<typename S::template bind<Fluid, Grains>,
                            typename S::template bind<Fluid, Grains>::Parameters> &&
    requires(typename S::template bind<Fluid, Grains>& b, Fluid& f, Grains& g, typename Fluid::scalar dt) {
      { S::name } -> std::convertible_to<std::string_view>;
      { b.before_fluid(f, g) } -> std::same_as<const std::vector<typename Fluid::VecT>*>;
      { b.after_fluid(f, g, dt) } -> std::same_as<void>;
    };

}  // namespace demps::coupling
