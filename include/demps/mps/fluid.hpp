#pragma once
// The enhanced-MPS fluid solver, composed at compile time from one policy per role:
//
//   using Fluid = demps::mps::Fluid<3, double,
//       demps::kernel::Wendland,              // kernel
//       demps::mps::HigherOrderLaplacian,     // HL  (eq. 12)
//       demps::mps::HigherOrderSource,        // HS  (eq. 13)
//       demps::mps::ErrorCompensation,        // ECS (eq. 11)
//       demps::mps::StabilizedCorrectedGradient, // GC  (eqs. 14-15, with p^_i, standard at the surface)
//       demps::mps::DynamicStabilization>;    // DS  (eqs. 16-18)
//
// One step (projection method of Chorin 1968 as MPS uses it; docs/theory/mps.md gives the derivation):
//   neighbours -> [ECS: n^k, (Dn/Dt)^k] -> prediction u* = u + dt (nu lap u + g + f/rho), r* = r + dt u*
//   -> n*, (Dn/Dt)* -> free surface -> PPE (eq. 10) -> u = u* - dt/rho grad p -> [DS on the end-of-step
//   separation r*_ij + dt (u - u*)_ij] -> r = r* + dt (u - u*)
//   -> health check.
#include "demps/core/archive.hpp"
#include "demps/core/box.hpp"
#include "demps/core/errors.hpp"
#include "demps/core/parallel.hpp"
#include "demps/core/particle_storage.hpp"
#include "demps/core/state_archive.hpp"
#include "demps/core/timer.hpp"
#include "demps/kernel/kernel_concept.hpp"
#include "demps/kernel/lattice_reference.hpp"
#include "demps/mps/fluid_params.hpp"
#include "demps/mps/free_surface.hpp"
#include "demps/mps/gradient.hpp"
#include "demps/mps/laplacian.hpp"
#include "demps/mps/number_density.hpp"
#include "demps/mps/pair_view.hpp"
#include "demps/mps/particle_kind.hpp"
#include "demps/mps/ppe_assembly.hpp"
#include "demps/mps/ppe_solver_concept.hpp"
#include "demps/mps/pressure_projection_stats.hpp"
#include "demps/mps/source.hpp"
#include "demps/mps/stabilization.hpp"
#include "demps/mps/time_step.hpp"
#include "demps/neighbor/cell_list.hpp"
#include "demps/neighbor/sort_by_cell.hpp"
#include "demps/neighbor/verlet_skin.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace demps::mps {

/// Wall time per phase of the fluid step [s], summed over the run.
struct FluidTimings {
  double neighbor = 0, prediction = 0, ppe_assembly = 0, ppe_solve = 0, correction = 0, health = 0;
  double total() const { return neighbor + prediction + ppe_assembly + ppe_solve + correction + health; }
};

/// PPE statistics over the run.
struct PpeRunStats {
  long solves = 0, failures = 0;
  double iterations_sum = 0, iterations_max = 0, residual_max = 0, spmv_sum = 0;
  double iterations_mean() const { return solves ? iterations_sum / double(solves) : 0.0; }
  double spmv_mean() const { return solves ? spmv_sum / double(solves) : 0.0; }
};

template <int D, Scalar T, template <int, class> class KernelT, template <int, class> class LaplacianT,
          template <int, class> class SourceT, template <int, class> class CompensationT,
          template <int, class> class GradientT, template <int, class> class StabilizationT, class Solver>
  requires SpatialDimension<D> && kernel::Kernel<KernelT<D, T>> && LaplacianScheme<LaplacianT<D, T>, KernelT<D, T>> &&
           SourceScheme<SourceT<D, T>, T> && CompensationScheme<CompensationT<D, T>, T> &&
           GradientScheme<GradientT<D, T>, KernelT<D, T>> && StabilizationScheme<StabilizationT<D, T>, D, T> &&
           PpeSolver<Solver> && std::same_as<typename Solver::scalar, T>
class Fluid {
public:
  static constexpr int dim = D;
  using scalar = T;
  using VecT = Vec<D, T>;
  using Kernel = KernelT<D, T>;
  using Laplacian = LaplacianT<D, T>;
  using Source = SourceT<D, T>;
  using Compensation = CompensationT<D, T>;
  using Gradient = GradientT<D, T>;
  using Stabilization = StabilizationT<D, T>;
  using Fields = merge_fields_t<BaseFields, FieldList<field::Density, field::Viscosity>>;
  using Storage = ParticleStorage<D, T, Fields>;
  using Params = FluidParams<D, T>;
  using PpeSolverType = Solver;
  static constexpr std::string_view ppe_solver_name = Solver::name;

  Fluid(const Box<D, T>& box, const Params& params)
      : params_(validated(params)),
        box_(box),
        kernel_(params.l0 * params.re_over_l0),
        ref_(kernel::lattice_reference(kernel_, params.l0)),
        laplacian_(ref_),
        source_(make_source(ref_, params)),
        compensation_(ref_),
        gradient_(ref_),
        stabilization_(StabilizationParams<T>{params.alpha_ds, params.l0}),
        cells_(box, kernel_.radius() + params.skin_over_l0 * params.l0) {
    surface_ = auto_surface_thresholds(kernel_, params.l0);
    if (params.surface.beta > T(0)) surface_.beta = params.surface.beta;
    if (params.surface.gamma > T(0)) surface_.gamma = params.surface.gamma;
    if (params.surface.asymmetry_below > T(0)) surface_.asymmetry_below = params.surface.asymmetry_below;
    courant_ = params.courant != T(0) ? params.courant : (Stabilization::active ? T(1) - params.alpha_ds : T(0.2));
    // The number-density pass at r* also keeps the pairs the stabilisation visits (InRangeRows::near_radius),
    // 5 % beyond its radius, so that they hold every pair its own r^2 test keeps, whatever the rounding.
    if constexpr (requires(const Stabilization& s) { s.visit_radius(); })
      in_range_.near_radius = T(1.05) * stabilization_.visit_radius();
  }

  /// A human-readable name of the composed scheme, e.g. "Wendland+HL+HS+ECS+GC+DS".
  static std::string variant() {
    std::string s = Kernel::name;
    for (const char* part : {Laplacian::name, Source::name, Compensation::name, Gradient::name, Stabilization::name})
      if (part[0] != '\0') s += std::string("+") + part;
    return s;
  }

  /// Refuses what this composition cannot take, before anything is built: the ranges of
  /// FluidParams::validate, a source relaxation other than 1 for a source that has none, and an alpha_DS
  /// other than the default for a fluid without stabilisation (nothing would read it, and the Courant number
  /// would not follow eq. (17) either). Each would otherwise be ignored without a word. The constructor calls
  /// it; a scene may call it first, before a costly setup.
  static void validate(const Params& p) {
    p.validate();
    const Params defaults{};
    if constexpr (!source_takes_relaxation) {
      if (p.source_relaxation != defaults.source_relaxation)
        throw InvalidParameter("source_relaxation", fmt::format("{}", p.source_relaxation),
                               fmt::format("{} (the {} source has no relaxation)", defaults.source_relaxation,
                                           Source::name));
    }
    if constexpr (!Stabilization::active) {
      if (p.alpha_ds != defaults.alpha_ds)
        throw InvalidParameter("alpha_ds", fmt::format("{}", p.alpha_ds),
                               fmt::format("{} (no stabilisation is composed; set courant for the step)",
                                           defaults.alpha_ds));
    }
  }

  Storage& particles() noexcept { return particles_; }
  const Storage& particles() const noexcept { return particles_; }
  const Params& params() const noexcept { return params_; }
  const Box<D, T>& box() const noexcept { return box_; }
  const Kernel& kernel() const noexcept { return kernel_; }
  const kernel::LatticeReference<T>& reference() const noexcept { return ref_; }
  T time() const noexcept { return time_; }
  long steps() const noexcept { return step_; }
  T courant() const noexcept { return courant_; }
  /// The free-surface thresholds in use (auto values resolved).
  const FreeSurfaceParams<T>& surface_thresholds() const noexcept { return surface_; }
  const FluidTimings& timings() const noexcept { return timings_; }
  const PpeRunStats& ppe_stats() const noexcept { return ppe_run_; }
  const PpeStats<T>& last_ppe() const noexcept { return last_ppe_; }
  /// The projection's source and velocity corrections over the steps since construction or the last
  /// load_state (pressure_projection_stats.hpp; not saved in checkpoints).
  const PressureProjectionStats& pressure_projection_stats() const noexcept { return pressure_projection_; }
  /// The velocities the last step's viscous term read, indexed like particles(): the fluid's own, and -u~
  /// on wall and dummy particles (WallVelocity::extrapolated; empty with zero walls). For output and tests.
  const std::vector<VecT>& viscous_velocities() const noexcept { return wall_u_; }
  T last_dt() const noexcept { return last_dt_; }
  StepLimit last_limit() const noexcept { return last_limit_; }
  /// A solver that keeps a setup across steps (Solver::stable_rows, the AMG) gets a row for every pressure
  /// particle in storage order (ppe_assembly.hpp, PpeRows::stable), and is told when sorting reorders them.
  static constexpr PpeRows ppe_rows = requires { requires Solver::stable_rows; } ? PpeRows::stable : PpeRows::unknowns;

  Solver& ppe_solver() noexcept { return solver_; }
  const Solver& ppe_solver() const noexcept { return solver_; }
  /// Neighbour-list builds since construction or the last load_state (not saved in checkpoints).
  long list_builds() const noexcept { return list_builds_; }
  std::size_t count(ParticleKind k) const {
    const auto& kind = particles_.template get<field::Kind>();
    return std::size_t(std::count(kind.begin(), kind.end(), std::uint8_t(k)));
  }

  /// Appends one particle (density and viscosity from the parameters) and returns its index.
  std::size_t add(const VecT& x, ParticleKind kind, const VecT& u = VecT::Zero()) {
    const std::size_t i = particles_.add();
    particles_.template get<demps::field::Position>()[i] = x;
    particles_.template get<demps::field::Velocity>()[i] = u;
    particles_.template get<demps::field::Id>()[i] = static_cast<std::int64_t>(i);
    particles_.template get<field::Kind>()[i] = static_cast<std::uint8_t>(kind);
    particles_.template get<field::Density>()[i] = params_.density;
    particles_.template get<field::Viscosity>()[i] = params_.viscosity;
    initialized_ = false;
    return i;
  }

  /// Checks the scene once (call before the first step; step() calls it when needed).
  void initialize() {
    check_scene(true);
    sort_and_build(true);  // every row: the separation check and the initial n include the dummies
    check_separations();
    number_density(kernel_, view(), std::span<T>(particles_.template get<field::NumberDensity>()));
    initialized_ = true;
  }

  // ------------------------------------------------------------ checkpoints
  /// The solver type as a checkpoint records it: dimension, scalar, policies, PPE solver, fields.
  std::string checkpoint_signature() const {
    return fmt::format("demps::mps::Fluid<{}, {}> {} ppe={} fields={}", D, scalar_name<T>(), variant(), Solver::name,
                       field_names(particles_));
  }

  /// The complete state that the coming steps depend on: the particles in their current order, the
  /// positions the neighbour list was built from (the list is rebuilt from them on load, bit for bit), time,
  /// step count, the last dt (a coupling reads it) and the PPE statistics. Not the wall-clock timings.
  void save_state(ArchiveWriter& out) const {
    out.tag("mps::Fluid");
    out.text(checkpoint_signature());
    save_box(out, box_);
    out.put(params_.l0);
    out.put(kernel_.radius());
    out.put(std::uint8_t(initialized_));
    out.put(time_);
    out.put(std::int64_t(step_));
    out.put(last_dt_);
    out.put(std::uint8_t(last_limit_));
    out.put(std::int64_t(ppe_run_.solves));
    out.put(std::int64_t(ppe_run_.failures));
    for (double v : {ppe_run_.iterations_sum, ppe_run_.iterations_max, ppe_run_.residual_max, ppe_run_.spmv_sum}) out.put(v);
    save_storage(out, particles_);
    out.put_vector(x_built_);
  }

  /// Replaces the state with a saved one. The fluid must have been built with the same type, box, l0 and
  /// kernel radius (ArchiveError otherwise); its other parameters are this run's. Nothing changes unless
  /// the whole block reads correctly.
  void load_state(ArchiveReader& in) {
    in.expect("mps::Fluid");
    check_signature(in, checkpoint_signature());
    check_box(in, box_);
    expect_equal(in, params_.l0, "l0");
    expect_equal(in, kernel_.radius(), "kernel radius");
    const bool initialized = in.get<std::uint8_t>() != 0;
    const T time = in.get<T>();
    const auto step = in.get<std::int64_t>();
    const T last_dt = in.get<T>();
    const auto limit = in.get<std::uint8_t>();
    PpeRunStats run;
    run.solves = long(in.get<std::int64_t>());
    run.failures = long(in.get<std::int64_t>());
    for (double* v : {&run.iterations_sum, &run.iterations_max, &run.residual_max, &run.spmv_sum}) *v = in.get<double>();
    Storage particles;
    load_storage(in, particles);
    std::vector<VecT> x_built;
    in.get_vector(x_built, "positions at the last neighbour build");
    if (initialized && x_built.size() != particles.size())
      throw ArchiveError(fmt::format("{} positions at the last neighbour build for {} particles", x_built.size(),
                                     particles.size()));
    std::swap(particles_, particles);
    try {
      check_scene(false);  // saved positions are wrapped already (wrapping again could move them by round-off)
    } catch (...) {
      std::swap(particles_, particles);  // refused: the fluid keeps its state
      throw;
    }
    x_built_ = std::move(x_built);
    time_ = time;
    step_ = long(step);
    last_dt_ = last_dt;
    last_limit_ = StepLimit(limit);
    ppe_run_ = run;
    pressure_projection_ = PressureProjectionStats{};
    remaining_ = T(0);
    initialized_ = false;
    if (initialized) {
      build_list(std::span<const VecT>(x_built_), false);
      initialized_ = true;
    }
    if constexpr (requires { solver_.invalidate(); }) solver_.invalidate();  // no setup carried over
  }

  /// Two particles closer than this (x l0) at the start are refused: a coincident pair is invisible to the
  /// kernel (no direction) and doubles the local mass; a near-coincident one is kicked apart by DS at
  /// ~0.8 l0 per step (docs/results/stability.md).
  static constexpr double min_initial_separation = 0.05;

private:
  void check_separations() const {
    const auto& x = particles_.template get<demps::field::Position>();
    const auto& id = particles_.template get<demps::field::Id>();
    const T lim = T(min_initial_separation) * params_.l0, lim2 = lim * lim;
    for (std::size_t i = 0; i < x.size(); ++i)
      for (const Index jj : list_.of(Index(i))) {
        const auto j = std::size_t(jj);
        if (j <= i) continue;
        const T r2 = box_.nearest_image(VecT(x[j] - x[i])).squaredNorm();
        if (r2 < lim2)
          throw InvalidParameter(fmt::format("initial spacing of particles id {} and id {}", id[i], id[j]),
                                 fmt::format("{:.3g} l0", double(std::sqrt(r2) / params_.l0)),
                                 fmt::format(">= {} l0 (no two particles may start on top of each other)",
                                             min_initial_separation));
      }
  }

  /// Positions inside the domain (wrapped on periodic axes when wrap is set), finite velocities, positive
  /// densities.
  void check_scene(bool wrap) {
    if (count(ParticleKind::Fluid) == 0)
      throw InvalidParameter("fluid particles", "0", "at least one fluid particle");
    auto& x = particles_.template get<demps::field::Position>();
    const auto& u = particles_.template get<demps::field::Velocity>();
    const auto& rho = particles_.template get<field::Density>();
    const auto& mu = particles_.template get<field::Viscosity>();
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!x[i].allFinite() || !box_.contains(x[i]))
        throw InvalidParameter(fmt::format("particle {} position", i), fmt::format("({})", fmt::join(x[i], ", ")),
                               fmt::format("inside the box [{}] - [{}] on non-periodic axes",
                                           fmt::join(box_.lo(), ", "), fmt::join(box_.hi(), ", ")));
      if (wrap) x[i] = box_.wrap(x[i]);
      if (!u[i].allFinite())
        throw InvalidParameter(fmt::format("particle {} velocity", i), "non-finite", "finite values");
      check::positive("particle density", rho[i]);
      check::non_negative("particle viscosity", mu[i]);
    }
  }

public:
  /// Advances one step; returns its dt. Throws NumericalFailure when the state goes bad.
  /// external_acceleration (optional, e.g. from a coupling) is indexed by particle id, not by position in
  /// particles(): the step may re-sort the particles by cell before it uses it.
  T step(const std::vector<VecT>* external_acceleration = nullptr) {
    if (!initialized_) initialize();
    auto& x = particles_.template get<demps::field::Position>();
    auto& u = particles_.template get<demps::field::Velocity>();
    auto& p = particles_.template get<demps::field::Pressure>();
    const auto& kind = particles_.template get<field::Kind>();
    const auto& rho = particles_.template get<field::Density>();
    const auto& mu = particles_.template get<field::Viscosity>();
    const auto& id = particles_.template get<demps::field::Id>();
    auto& n = particles_.template get<field::NumberDensity>();
    const std::size_t N = x.size();
    const auto Ns = static_cast<std::ptrdiff_t>(N);

    {
      ScopedTimer t(timings_.neighbor);
      if (needs_rebuild()) sort_and_build();
      else if (sort_due() && sort_particles()) build_only();
    }
    const T dt = pick_dt();
    resize_scratch(N);

    {
      ScopedTimer t(timings_.prediction);
      // Prediction: viscosity through the chosen Laplacian (no-slip: fixed particles have u = 0), gravity.
      // ECS needs n^k and (Dn/Dt)^k at the start of the step on every row that carries pressure; they read
      // the same pairs as the viscous term, so one traversal gives all three (separate sums in the same
      // order: bit-identical to number_density_and_rate followed by the viscous pass, checked on the 2D
      // and 3D dam break when the two passes were fused).
      const T re = kernel_.radius();
      const auto v = view();
      // the velocities the viscous term reads: u itself, or u with the walls' extrapolated (FluidParams)
      const VecT* u_viscous = u.data();
      if (params_.wall_velocity == WallVelocity::extrapolated) {
        extrapolate_wall_velocity(u, kind);
        u_viscous = wall_u_.data();
      }
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
      for (std::ptrdiff_t ii = 0; ii < Ns; ++ii) {
        const auto i = std::size_t(ii);
        const bool fluid = kind[i] == std::uint8_t(ParticleKind::Fluid);
        const bool viscous = fluid && mu[i] > T(0);
        const bool ecs_row = Compensation::active && kind[i] != std::uint8_t(ParticleKind::Dummy);
        T n_sum = 0, rate_sum = 0;
        VecT lap = VecT::Zero();
        if (viscous || ecs_row) {
          const VecT ui = u[i];
          // The whole list, skin and all: its rows are filtered four wide (pair_view.hpp).
          v.for_each_neighbor_filtered(i, re, [&](std::size_t j, const VecT& d, T r) {
            if constexpr (Compensation::active) {
              n_sum += kernel_.w(r);
              rate_sum += kernel::dw_over_r(kernel_, r) * d.dot(u[j] - ui);  // the walls' true velocity
            }
            if (viscous) lap += laplacian_.coefficient(kernel_, r) * (u_viscous[j] - ui);
          });
        }
        if constexpr (Compensation::active) {
          n_k_[i] = n_sum;
          rate_k_[i] = rate_sum;
        }
        if (!fluid) {
          u_star_[i] = u[i];
          continue;
        }
        VecT a = (mu[i] / rho[i]) * lap + params_.gravity;
        if (external_acceleration) a += (*external_acceleration)[std::size_t(id[i])];
        u_star_[i] = u[i] + dt * a;
      }
      for (std::size_t i = 0; i < N; ++i)
        if (kind[i] == std::uint8_t(ParticleKind::Fluid)) {
          if (!u_star_[i].allFinite())  // caught here, before it spreads through the PPE
            throw NumericalFailure("non-finite velocity in the prediction", step_ + 1, double(time_),
                                   long(particles_.template get<demps::field::Id>()[i]));
          x[i] = box_.wrap(x[i] + dt * u_star_[i]);
        }
    }
    {
      ScopedTimer t(timings_.neighbor);
      if (needs_rebuild()) build_only();
    }
    double source_square = 0;  // for pressure_projection_stats()
    long source_rows = 0;
    {
      ScopedTimer t(timings_.ppe_assembly);
      // n and (Dn/Dt)* at r* (dummy rows are never read: not computed, 0). The pass keeps the pairs it
      // visits (in_range_), and every pass until the correction's end, at these same positions, reads them.
      if constexpr (Source::needs_rate)
        number_density_and_rate(kernel_, view(), std::span<const VecT>(u_star_), std::span<T>(n),
                                std::span<T>(rate_star_), &in_range_);
      else
        number_density(kernel_, view(), std::span<T>(n), Rows::carrying_pressure, &in_range_);
      const auto v = view_in_range();
      auto& surface = particles_.template get<field::Surface>();
      detect_free_surface(kernel_, v, std::span<const T>(n), ref_.n0, surface_, std::span<std::uint8_t>(surface));
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
      for (std::ptrdiff_t ii = 0; ii < Ns; ++ii) {
        const auto i = std::size_t(ii);
        T s = source_.source(SourceInputs<T>{n[i], Source::needs_rate ? rate_star_[i] : T(0)}, dt);
        if constexpr (Compensation::active) s -= compensation_.term(CompensationInputs<T>{n_k_[i], rate_k_[i]}, dt);
        source_i_[i] = s;
      }
      for (std::size_t i = 0; i < N; ++i)  // serial: the same sum on any thread count
        if (kind[i] == std::uint8_t(ParticleKind::Fluid) && !surface[i]) {
          source_square += double(source_i_[i]) * double(source_i_[i]);
          ++source_rows;
        }
      assemble_ppe(kernel_, laplacian_, v, std::span<const std::uint8_t>(surface), std::span<const T>(source_i_),
                   std::span<const T>(rho), std::span<const T>(p), dt, params_.bulk_modulus > T(0) ? T(1) / params_.bulk_modulus : T(0),
                   ppe_, ppe_rows, params_.ppe_density);
    }
    {
      ScopedTimer t(timings_.ppe_solve);
      solve_ppe();
      std::fill(p.begin(), p.end(), T(0));
      for (std::size_t r = 0; r < ppe_.particle.size(); ++r) {
        const T pr = ppe_.x[Eigen::Index(r)];
        p[std::size_t(ppe_.particle[r])] = params_.clamp_negative_pressure ? std::max(pr, T(0)) : pr;
      }
    }
    {
      ScopedTimer t(timings_.correction);
      const auto v = view_in_range();  // positions still r*
      gradient_.gradient(kernel_, v, std::span<const T>(p),
                         std::span<const std::uint8_t>(particles_.template get<field::Surface>()), std::span<VecT>(grad_));
      Vec<D, double> kick_sum = Vec<D, double>::Zero();
      double kick_square = 0, ds_square = 0;
      long fluid_count = 0;
      for (std::size_t i = 0; i < N; ++i)
        if (kind[i] == std::uint8_t(ParticleKind::Fluid)) {
          const VecT k = dt / rho[i] * grad_[i];
          u[i] = u_star_[i] - k;
          kick_sum -= k.template cast<double>();
          kick_square += double(k.squaredNorm());
          ++fluid_count;
        }
      if constexpr (Stabilization::active) {
        // The positions in v are already r* = r^k + dt u*; what still moves the particles this step is
        // u - u* (x += dt (u - u*) below). DS must predict the end-of-step separation from that motion:
        // passing u instead counted the predictor displacement dt u* twice, so DS fired on pairs that
        // would not have come closer than d_ij and kicked them apart by dt u*_ij too much
        // (tests/mps/fluid.test.cpp, "DS inside the fluid step...").
        // A collision model (uses_velocity) works on the particle velocity itself.
        if constexpr (requires { requires Stabilization::uses_velocity; }) {
          stabilization_.correction(v, std::span<const VecT>(u), std::span<const T>(rho), dt, std::span<VecT>(du_));
        } else {
          for (std::size_t i = 0; i < N; ++i) motion_[i] = u[i] - u_star_[i];
          stabilization_.correction(v, std::span<const VecT>(motion_), std::span<const T>(rho), dt, std::span<VecT>(du_));
        }
        for (std::size_t i = 0; i < N; ++i) {
          if (kind[i] == std::uint8_t(ParticleKind::Fluid)) ds_square += double(du_[i].squaredNorm());
          u[i] += du_[i];
        }
      }
      pressure_projection_.add(double(dt), rms(source_square, source_rows),
                               rms_about_mean(kick_sum, kick_square, fluid_count), rms(ds_square, fluid_count));
      for (std::size_t i = 0; i < N; ++i)
        if (kind[i] == std::uint8_t(ParticleKind::Fluid)) x[i] = box_.wrap(x[i] + dt * (u[i] - u_star_[i]));
    }
    time_ += dt;
    ++step_;
    {
      ScopedTimer t(timings_.health);
      check_health();
    }
    return dt;
  }

  /// Steps until time() >= t_end, landing on t_end without a sliver of a last step (step_to_land: the last
  /// ten steps share what remains, none below 0.9 of the allowed dt). f(*this) after each step.
  template <class F>
  void run_until(T t_end, F&& after_step) {
    while (time_ < t_end * (T(1) - T(1e-12))) {
      remaining_ = t_end - time_;
      step();
      after_step(*this);
    }
    remaining_ = T(0);
  }

  /// The fluid's neighbour list (cutoff re + skin). After the first step's rebuild a dummy particle's row is
  /// empty (build_list); the rows of fluid and wall particles are complete.
  const neighbor::NeighborList& neighbors() const noexcept { return list_; }
  PairView<D, T> view() const {
    return PairView<D, T>{box_, std::span<const VecT>(particles_.template get<demps::field::Position>()), list_,
                          std::span<const std::uint8_t>(particles_.template get<field::Kind>())};
  }

private:
  /// view() with the rows cut to re by this step's number-density pass at r* (in_range_): valid only
  /// from that pass to the end of the correction, while neither the positions nor the list change.
  PairView<D, T> view_in_range() const {
    PairView<D, T> v = view();
    v.in_range = &in_range_;
    return v;
  }
  static const Params& validated(const Params& p) {
    validate(p);
    return p;
  }

  void sort_and_build(bool all_rows = false) {
    sort_particles();
    build_only(all_rows);
  }
  /// Sorts the particles by cell; true when any moved (the list and a kept solver setup are then stale).
  bool sort_particles() {
    bool moved = false;
    with_step_context([&] { moved = neighbor::sort_by_cell(particles_, cells_); });
    if (moved) {
      if constexpr (requires { solver_.invalidate(); }) solver_.invalidate();  // rows are particles: reordered
    }
    return moved;
  }
  /// The periodic re-sort of FluidParams::sort_every, at the start of a step whose list is still valid: when
  /// the solver's kept setup is due anyway, or else on every sort_every-th step (a function of the step count,
  /// so a restarted run sorts where the uninterrupted one did).
  bool sort_due() const {
    if (params_.sort_every <= 0) return false;
    if constexpr (requires { solver_.setup_due(); })
      return solver_.setup_due();
    else
      return step_ % params_.sort_every == 0;
  }
  void build_only(bool all_rows = false) {
    const auto& x = particles_.template get<demps::field::Position>();
    build_list(std::span<const VecT>(x), all_rows);
    x_built_ = x;
    ++list_builds_;
  }
  /// The neighbour list at positions x. A dummy particle's row is left empty unless all_rows: no step reads
  /// it (dummies carry no pressure and do not move; they only count in the rows of others), and in a tank
  /// of the kernel's support the dummies are most of the walls (3 of the 4 layers at re = 3.1 l0).
  void build_list(std::span<const VecT> x, bool all_rows) {
    ++list_version_;
    if (all_rows) {
      with_step_context([&] { cells_.build(x, neighbor::FullList{}, list_); });
      return;
    }
    const auto& kind = particles_.template get<field::Kind>();
    skip_row_.resize(kind.size());
    for (std::size_t i = 0; i < kind.size(); ++i) skip_row_[i] = kind[i] == std::uint8_t(ParticleKind::Dummy) ? 1 : 0;
    with_step_context(
        [&] { cells_.build(x, neighbor::FullList{}, list_, std::span<const std::uint8_t>(skip_row_)); });
  }
  /// The neighbour search reports a bad position without knowing the step; add it.
  template <class F>
  void with_step_context(F&& f) {
    demps::with_step_context(f, step_ + 1, double(time_), particles_.template get<demps::field::Id>());
  }
  static constexpr bool source_takes_relaxation =
      std::constructible_from<Source, const kernel::LatticeReference<T>&, const SourceParams<T>&>;
  /// The source with its runtime parameters when it takes them (validate() has refused a relaxation for a
  /// source that has none).
  static Source make_source(const kernel::LatticeReference<T>& ref, const Params& p) {
    if constexpr (source_takes_relaxation) {
      return Source(ref, SourceParams<T>{p.source_relaxation});
    } else {
      return Source(ref);
    }
  }

  /// The skin test of neighbor/verlet_skin.hpp: fluid particles move, wall and dummy particles do not.
  bool needs_rebuild() const {
    const auto& x = particles_.template get<demps::field::Position>();
    const auto& kind = particles_.template get<field::Kind>();
    return neighbor::skin_exceeded(box_, std::span<const VecT>(x), std::span<const VecT>(x_built_),
                                   [&](std::size_t i) { return kind[i] == std::uint8_t(ParticleKind::Fluid); },
                                   params_.skin_over_l0 * params_.l0);
  }

  T pick_dt() {
    const auto& u = particles_.template get<demps::field::Velocity>();
    const auto& kind = particles_.template get<field::Kind>();
    const auto& rho = particles_.template get<field::Density>();
    const auto& mu = particles_.template get<field::Viscosity>();
    T umax = 0, numax = 0;
    for (std::size_t i = 0; i < u.size(); ++i)
      if (kind[i] == std::uint8_t(ParticleKind::Fluid)) {
        umax = std::max(umax, u[i].norm());
        numax = std::max(numax, mu[i] / rho[i]);
      }
    const auto c = choose_time_step(TimeStepLimits<T>{courant_, T(0.125), params_.dt_max}, params_.l0, umax, numax,
                                    T(params_.gravity.norm()));
    last_limit_ = c.limit;
    last_dt_ = remaining_ > T(0) ? step_to_land(c.dt, remaining_) : c.dt;
    return last_dt_;
  }

  /// wall_u_: u on fluid rows; on wall and dummy particles 2 u_wall - u~ = -u~, u~ = sum_f w u_f / sum_f w
  /// over the fluid particles f within re (Adami et al. 2012, eq. 22; walls at rest), zero without fluid
  /// around. Dummies carry no neighbour row, so the sums are scattered from the fluid rows. The rows are
  /// read in parallel, each thread over its contiguous block, listing its (wall, f, w) terms; the lists
  /// are added in thread order, which is the serial row order: the same sums for any thread count.
  /// The (fluid, wall) pairs of the list change only when it is rebuilt (walls and dummies never become
  /// fluid), so each thread keeps its block's pairs (wall_pairs_) from one build to the next and measures
  /// only those: a pass over the few fluid rows near a wall instead of every fluid row's neighbours.
  void extrapolate_wall_velocity(const std::vector<VecT>& u, const std::vector<std::uint8_t>& kind) {
    const std::size_t N = u.size();
    wall_u_.assign(N, VecT::Zero());
    wall_w_.assign(N, T(0));
    const T re = kernel_.radius();
    const auto& x = particles_.template get<demps::field::Position>();
    wall_terms_.resize(std::size_t(parallel::max_threads()));
    wall_pairs_.resize(std::size_t(parallel::max_threads()));
    int teams = 1;
#if defined(_OPENMP)
#pragma omp parallel
#endif
    {
      const int t = parallel::thread_id(), nt = parallel::team_size();
#if defined(_OPENMP)
#pragma omp single
#endif
      teams = nt;  // (implicit barrier)
      auto& pairs = wall_pairs_[std::size_t(t)];
      if (wall_pairs_version_ != list_version_ || wall_pairs_teams_ != nt) {
        pairs.clear();
        const auto block = parallel::block_of(static_cast<long long>(N), t, nt);
        for (auto i = std::size_t(block.begin); i < std::size_t(block.end); ++i) {
          if (kind[i] != std::uint8_t(ParticleKind::Fluid)) continue;
          for (const Index j : list_.of(static_cast<Index>(i)))
            if (kind[std::size_t(j)] != std::uint8_t(ParticleKind::Fluid)) pairs.push_back({std::size_t(j), i});
        }
      }
      auto& terms = wall_terms_[std::size_t(t)];
      terms.clear();
      const T re2 = re * re;
      for (const WallPair& q : pairs) {  // PairView::for_each_neighbor's test, on these pairs only
        const T r2 = box_.nearest_image(x[q.wall] - x[q.fluid]).squaredNorm();
        if (r2 >= re2 || r2 == T(0)) continue;
        terms.push_back({q.wall, q.fluid, kernel_.w(std::sqrt(r2))});
      }
    }
    wall_pairs_version_ = list_version_;
    wall_pairs_teams_ = teams;
    for (int t = 0; t < teams; ++t)
      for (const auto& term : wall_terms_[std::size_t(t)]) {
        wall_u_[term.wall] += term.w * u[term.fluid];
        wall_w_[term.wall] += term.w;
      }
    for (std::size_t j = 0; j < N; ++j)
      if (kind[j] == std::uint8_t(ParticleKind::Fluid)) wall_u_[j] = u[j];
      else if (wall_w_[j] > T(0)) wall_u_[j] /= -wall_w_[j];
  }

  void resize_scratch(std::size_t N) {
    for (auto* v : {&u_star_, &grad_, &du_}) v->resize(N);
    if constexpr (Stabilization::active) motion_.resize(N);
    for (auto* v : {&n_k_, &rate_k_, &rate_star_, &source_i_}) v->resize(N, T(0));
  }

  void solve_ppe() {
    if (ppe_.particle.empty()) {
      last_ppe_ = PpeStats<T>{0, T(0), 0.0, true, 0.0};
      return;
    }
    with_step_context([&] {
      solver_.compute(ppe_.A);
      last_ppe_ = solver_.solve(ppe_.b, ppe_.x, params_.ppe);
    });
    ++ppe_run_.solves;
    ppe_run_.iterations_sum += last_ppe_.iterations;
    ppe_run_.iterations_max = std::max(ppe_run_.iterations_max, double(last_ppe_.iterations));
    ppe_run_.residual_max = std::max(ppe_run_.residual_max, double(last_ppe_.residual));
    ppe_run_.spmv_sum += last_ppe_.spmv_equivalents;
    if (!ppe_.x.allFinite())
      throw NumericalFailure("non-finite pressure from the PPE solve", step_ + 1, double(time_));
    if (!last_ppe_.converged) {
      ++ppe_run_.failures;
      const std::string what = fmt::format("PPE solve ({}) did not converge: {} iterations, relative residual {:.3g} > {:.3g}",
                                           Solver::name, last_ppe_.iterations, double(last_ppe_.residual),
                                           double(params_.ppe.tolerance));
      if (params_.on_ppe_failure == PpeFailure::stop) throw NumericalFailure(what, step_ + 1, double(time_));
      if (ppe_run_.failures <= 10) fmt::print(stderr, "warning: {} at step {}\n", what, step_ + 1);
    }
  }

  void check_health() const {
    const auto& x = particles_.template get<demps::field::Position>();
    const auto& u = particles_.template get<demps::field::Velocity>();
    const auto& p = particles_.template get<demps::field::Pressure>();
    const auto& id = particles_.template get<demps::field::Id>();
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!u[i].allFinite()) throw NumericalFailure("non-finite velocity", step_, double(time_), long(id[i]));
      if (!std::isfinite(p[i])) throw NumericalFailure("non-finite pressure", step_, double(time_), long(id[i]));
      if (!x[i].allFinite() || !box_.contains(x[i]))
        throw NumericalFailure(fmt::format("particle left the domain at ({:.4g})", fmt::join(x[i], ", ")), step_,
                               double(time_), long(id[i]));
    }
  }

  Params params_;
  Box<D, T> box_;
  Kernel kernel_;
  kernel::LatticeReference<T> ref_;
  [[no_unique_address]] Laplacian laplacian_;
  [[no_unique_address]] Source source_;
  [[no_unique_address]] Compensation compensation_;
  [[no_unique_address]] Gradient gradient_;
  [[no_unique_address]] Stabilization stabilization_;
  Solver solver_;
  neighbor::CellList<D, T> cells_;
  neighbor::NeighborList list_;
  InRangeRows<T> in_range_;  // list_ cut to re at r* by the step's number-density pass (view_in_range)
  std::vector<std::uint8_t> skip_row_;  // 1 for the rows build_list leaves empty (dummies)
  Storage particles_;
  std::vector<VecT> x_built_, u_star_, grad_, du_, motion_;
  std::vector<T> n_k_, rate_k_, rate_star_, source_i_;
  std::vector<VecT> wall_u_;  // WallVelocity::extrapolated only (empty otherwise)
  std::vector<T> wall_w_;
  struct WallTerm {  // the fluid's index, not a copy of its velocity: 24 bytes a term, not 40 (3D, double)
    std::size_t wall, fluid;
    T w;
  };
  std::vector<std::vector<WallTerm>> wall_terms_;  // per thread (extrapolate_wall_velocity)
  struct WallPair {
    std::size_t wall, fluid;
  };
  std::vector<std::vector<WallPair>> wall_pairs_;  // per thread: the list's (fluid, wall) pairs, row order
  long list_version_ = 0, wall_pairs_version_ = -1;  // builds of list_; the build wall_pairs_ were taken from
  int wall_pairs_teams_ = 0;
  PpeSystem<T> ppe_;
  FreeSurfaceParams<T> surface_{};
  PpeStats<T> last_ppe_{};
  PpeRunStats ppe_run_{};
  PressureProjectionStats pressure_projection_{};
  FluidTimings timings_{};
  T courant_ = T(0.2), time_ = T(0), last_dt_ = T(0), remaining_ = T(0);
  StepLimit last_limit_ = StepLimit::user;
  long step_ = 0, list_builds_ = 0;
  bool initialized_ = false;
};

}  // namespace demps::mps
