#pragma once
// The DEM-MPS solver: a fluid solver and a grain solver, each with its own policies, and a coupling scheme,
// composed at compile time:
//
//   using Sheetflow = demps::Coupled<Fluid, Grains, demps::coupling::VolumeFraction>;
//
// One coupled step of the fluid's dt (docs/theory/coupling.md explains the order):
//   projection of the grains onto the fluid (eqs. 3-5)  ->  MPS step on the mixture (eqs. 10-18)
//   ->  fluid force on the grains (eqs. 6-7, 9)          ->  DEM sub-steps over the same dt (eqs. 19-23).
// With coupling::NoCoupling the step is exactly the fluid's step followed by grains.advance(dt), and the
// scheme adds nothing to the solver's size. A scene without grains skips the DEM part.
#include "demps/core/archive.hpp"
#include "demps/core/box.hpp"
#include "demps/core/timer.hpp"
#include "demps/coupling/no_coupling.hpp"
#include "demps/coupling/scheme_concept.hpp"

#include <string>

namespace demps {

/// Wall time per part of the coupled step [s], summed over the run.
struct CoupledTimings {
  double coupling = 0, fluid = 0, dem = 0;
};

template <class FluidT, class GrainsT, class Scheme = coupling::NoCoupling>
  requires coupling::CouplingScheme<Scheme, FluidT, GrainsT> && (FluidT::dim == GrainsT::VecT::RowsAtCompileTime)
class Coupled {
public:
  using Fluid = FluidT;
  using Grains = GrainsT;
  using scheme_type = typename Scheme::template bind<FluidT, GrainsT>;
  using SchemeParameters = typename scheme_type::Parameters;
  using T = typename FluidT::scalar;
  static constexpr int dim = FluidT::dim;

  /// Both solvers in one domain box; scenes are then built through fluid().add(...) and grains().add(...).
  /// (The solvers are built in place: a fluid owns its PPE solver, which Eigen makes non-movable.)
  Coupled(const Box<dim, T>& box, const typename FluidT::Params& fluid_params,
          const typename GrainsT::Parameters& grain_params, const typename GrainsT::LawParameters& law_params,
          const SchemeParameters& scheme_params = {})
      : fluid_(box, fluid_params), grains_(box, grain_params, law_params), scheme_(scheme_params) {}

  static std::string variant() { return FluidT::variant() + " | " + std::string(Scheme::name); }

  FluidT& fluid() noexcept { return fluid_; }
  const FluidT& fluid() const noexcept { return fluid_; }
  GrainsT& grains() noexcept { return grains_; }
  const GrainsT& grains() const noexcept { return grains_; }
  scheme_type& scheme() noexcept { return scheme_; }
  const scheme_type& scheme() const noexcept { return scheme_; }
  T time() const noexcept { return fluid_.time(); }
  long steps() const noexcept { return fluid_.steps(); }
  /// DEM sub-steps taken in the last coupled step.
  int last_substeps() const noexcept { return substeps_; }
  const CoupledTimings& timings() const noexcept { return timings_; }

  /// Checkpoints (io/checkpoint.hpp): the scheme's name, then both solvers' states, then the scheme's own
  /// state if it carries any from one step to the next (VolumeFraction recomputes everything per step).
  void save_state(ArchiveWriter& out) const {
    out.tag("Coupled");
    out.text(variant());
    fluid_.save_state(out);
    grains_.save_state(out);
    if constexpr (requires { scheme_.save_state(out); }) scheme_.save_state(out);
    out.put(std::int32_t(substeps_));
  }
  void load_state(ArchiveReader& in) {
    in.expect("Coupled");
    check_signature(in, variant());
    fluid_.load_state(in);
    grains_.load_state(in);
    if constexpr (requires { scheme_.load_state(in); }) scheme_.load_state(in);
    substeps_ = int(in.get<std::int32_t>());
  }

  /// One coupled step; returns its dt (the fluid's).
  T step() {
    const std::vector<typename FluidT::VecT>* extra = nullptr;
    {
      ScopedTimer t(timings_.coupling);
      extra = scheme_.before_fluid(fluid_, grains_);  // projection, eqs. (3)-(5)
    }
    T dt;
    {
      ScopedTimer t(timings_.fluid);
      dt = fluid_.step(extra);  // MPS on the mixture, eqs. (10)-(18)
    }
    {
      ScopedTimer t(timings_.coupling);
      scheme_.after_fluid(fluid_, grains_, dt);  // fluid force on the grains, eqs. (6)-(7)
    }
    if (grains_.size() > 0) {
      ScopedTimer t(timings_.dem);
      substeps_ = grains_.advance(dt);  // contacts and motion, eqs. (19)-(23)
    }
    return dt;
  }

  /// Steps until time() >= t_end; f(*this) after each step. The last step is the fluid's own dt (it may
  /// end past t_end by less than one step).
  template <class F>
  void run_until(T t_end, F&& after_step) {
    while (time() < t_end * (T(1) - T(1e-12))) {
      step();
      after_step(*this);
    }
  }

private:
  FluidT fluid_;
  GrainsT grains_;
  [[no_unique_address]] scheme_type scheme_;
  CoupledTimings timings_{};
  int substeps_ = 0;
};

}  // namespace demps
