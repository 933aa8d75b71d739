#pragma once
// The grain solver: spheres (discs in 2D) with a contact law, a rotation policy and an optional external
// force, in a box with periodic axes, plane walls and fixed grains (a rough bed). Velocity Verlet
// (kick-drift-kick; docs/theory/dem.md), contact detection on a half Verlet list rebuilt when a grain has
// moved more than half the skin, contact history aligned with that list and carried by particle id.
//
//   using Grains = demps::dem::Grains<3, double,
//       demps::dem::LinearSpringDashpot<demps::dem::HeightInterpolatedFriction>, demps::dem::LockedRotation>;
#include "demps/core/archive.hpp"
#include "demps/core/box.hpp"
#include "demps/core/errors.hpp"
#include "demps/core/fields.hpp"
#include "demps/core/parallel.hpp"
#include "demps/core/particle_storage.hpp"
#include "demps/core/state_archive.hpp"
#include "demps/core/timer.hpp"
#include "demps/core/types.hpp"
#include "demps/dem/contact.hpp"
#include "demps/dem/contact_history.hpp"
#include "demps/dem/external_force.hpp"
#include "demps/dem/fields.hpp"
#include "demps/dem/parameters.hpp"
#include "demps/dem/plane.hpp"
#include "demps/dem/rotation.hpp"
#include "demps/neighbor/neighbor_list.hpp"
#include "demps/dem/detail/search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace demps::dem {

/// Wall-clock seconds per phase, accumulated over the run.
struct GrainTimings {
  double neighbor = 0, contact = 0, integrate = 0;
};

template <int D, Scalar T, class Law, RotationModel Rotation, ExternalForceModel External = NoExternalForce>
  requires SpatialDimension<D> && ContactLaw<Law, D, T>
class Grains {
public:
  using law_type = typename Law::template bind<D, T>;
  using LawParameters = typename law_type::Parameters;
  using Parameters = GrainsParameters<D, T>;
  using VecT = Vec<D, T>;
  using Ang = angular_t<D, T>;
  using base_fields = FieldList<field::Position, field::Velocity, field::Force, field::Mass, field::Id,
                                field::Radius, field::Fixed, field::ContactForce, field::Collisions>;
  using fields = merge_fields_t<base_fields, typename Rotation::fields, external_fields_t<External, Rotation>>;
  using storage_type = ParticleStorage<D, T, fields>;
  static constexpr bool rotates = Rotation::rotates;
  static constexpr bool has_external = External::enabled;
  /// Below this many grains the loops run on one thread: a parallel region costs more than the work.
  static constexpr std::ptrdiff_t parallel_threshold = 1024;
  /// Entries of a contact row tested per chunk before their forces (pair_row).
  static constexpr Index contact_chunk = 32;

  Grains(const Box<D, T>& box, const Parameters& p, const LawParameters& lp) : box_(box), p_(p), law_(lp) {
    p_.validate();
  }

  // ------------------------------------------------------------------ scene
  /// Add a grain of radius r and density rho at x; returns its index (valid until the next re-sort) and
  /// gives it the next id.
  Index add(const VecT& x, T radius, T density, const VecT& v = VecT::Zero(), bool fixed = false) {
    check::positive("grain radius", radius);
    check::positive("grain density", density);
    for (int a = 0; a < D; ++a) {
      check::finite("grain position", x[a]);
      check::finite("grain velocity", v[a]);
    }
    const std::size_t i = s_.add();
    s_.template get<field::Position>()[i] = box_.wrap(x);
    s_.template get<field::Velocity>()[i] = fixed ? VecT::Zero() : v;
    s_.template get<field::Radius>()[i] = radius;
    s_.template get<field::Mass>()[i] = density * volume(radius);
    s_.template get<field::Id>()[i] = next_id_++;
    s_.template get<field::Fixed>()[i] = fixed ? 1 : 0;
    ready_ = false;
    return Index(i);
  }
  void add_plane(const Plane<D, T>& plane) {
    planes_.push_back(plane);
    ready_ = false;
  }
  /// Volume of a grain of radius r: a sphere in 3D, a disc of unit thickness in 2D.
  static T volume(T r) noexcept {
    return D == 3 ? T(4) / T(3) * std::numbers::pi_v<T> * r * r * r : std::numbers::pi_v<T> * r * r;
  }
  /// Moment of inertia (eq. 8 of the paper; docs/theory/dem.md): beta m r^2.
  static T inertia(T m, T r) noexcept { return inertia_factor<D, T>() * m * r * r; }

  // ----------------------------------------------------------------- access
  storage_type& storage() noexcept { return s_; }
  const storage_type& storage() const noexcept { return s_; }
  std::size_t size() const noexcept { return s_.size(); }
  const Box<D, T>& box() const noexcept { return box_; }
  const std::vector<Plane<D, T>>& planes() const noexcept { return planes_; }
  const law_type& law() const noexcept { return law_; }
  const Parameters& parameters() const noexcept { return p_; }
  /// Call after changing positions, radii or the grain order from outside: the next step rebuilds the list.
  void invalidate() noexcept { ready_ = false; }

  /// Prepare the run (validates dt, checks initial overlaps, builds the list, computes the first forces).
  /// step() calls it when needed.
  void setup() {
    if (s_.empty()) throw InvalidParameter("grains", "0", "at least one grain");
    compute_time_step();
    rebuild();
    handle_initial_overlaps();
    compute_forces();
    ready_ = true;
  }

  T dt() const noexcept { return dt_; }
  /// The smallest collision time among the contact types present (grain-grain, grain-wall).
  T collision_time() const noexcept { return tc_; }
  /// t_c / dt, reported with every run.
  T dt_ratio() const noexcept { return tc_ / dt_; }
  double time() const noexcept { return time_; }
  long steps() const noexcept { return steps_; }
  long rebuilds() const noexcept { return rebuilds_; }
  /// Total number of contacts that started (collisions) since the run began, grain-grain and grain-wall.
  std::int64_t collisions() const noexcept { return collisions_; }
  /// Grain pairs and grain-wall contacts touching now.
  std::size_t contacts() const noexcept { return contacts_; }
  std::size_t wall_contacts() const noexcept { return wall_contacts_; }
  /// Pairs in the Verlet list.
  std::size_t list_pairs() const noexcept { return list_.pairs(); }
  const GrainTimings& timings() const noexcept { return timings_; }
  /// Initial overlaps found above the tolerance, and the relaxation sweeps used (InitialOverlap::relax).
  std::size_t initial_overlaps() const noexcept { return initial_overlaps_; }
  int relax_sweeps() const noexcept { return relax_sweeps_; }
  const neighbor::NeighborList& neighbor_list() const noexcept { return list_; }
  const ContactHistory<D, T>& history() const noexcept { return hist_; }
  /// Gravity part of the force on grain i (the force split of the paper's Figs. 8-10).
  VecT gravity_force(Index i) const noexcept { return s_.template get<field::Mass>()[std::size_t(i)] * p_.gravity; }

  /// Kinetic energy of the free grains, translational + rotational.
  T kinetic_energy() const noexcept {
    const auto& v = s_.template get<field::Velocity>();
    const auto& m = s_.template get<field::Mass>();
    const auto& fx = s_.template get<field::Fixed>();
    T e = 0;
    for (std::size_t i = 0; i < s_.size(); ++i) {
      if (fx[i]) continue;
      e += T(0.5) * m[i] * v[i].squaredNorm();
      if constexpr (rotates) {
        const auto& w = s_.template get<field::AngularVelocity>();
        const T I = inertia(m[i], s_.template get<field::Radius>()[i]);
        if constexpr (D == 2)
          e += T(0.5) * I * w[i] * w[i];
        else
          e += T(0.5) * I * w[i].squaredNorm();
      }
    }
    return e;
  }

  // ------------------------------------------------------------ checkpoints
  /// The solver type as a checkpoint records it: dimension, scalar, contact law, fields (which carry the
  /// rotation and external-force policies).
  std::string checkpoint_signature() const {
    return fmt::format("demps::dem::Grains<{}, {}> law={} fields={}", D, scalar_name<T>(), law_name(), field_names(s_));
  }

  /// The complete state the coming steps depend on: grains in their current order (with the last contact
  /// forces, the a^n of velocity Verlet), planes, the contact history aligned with the Verlet list and the
  /// positions that list was built from (rebuilt from them on load, bit for bit), time step, counters.
  void save_state(ArchiveWriter& out) const {
    out.tag("dem::Grains");
    out.text(checkpoint_signature());
    save_box(out, box_);
    out.put(std::uint64_t(planes_.size()));
    for (const auto& pl : planes_) {
      out.put(pl.point);
      out.put(pl.normal);
    }
    save_storage(out, s_);
    out.put(std::uint8_t(ready_));
    for (T v : {dt_, tc_, skin_, search_cutoff_}) out.put(v);
    out.put(time_);
    for (std::int64_t v : {std::int64_t(steps_), std::int64_t(rebuilds_), collisions_, next_id_,
                           std::int64_t(contacts_), std::int64_t(wall_contacts_), std::int64_t(initial_overlaps_),
                           std::int64_t(relax_sweeps_)})
      out.put(v);
    out.put_vector(ids_at_build_);
    out.put_vector(x_at_build_);
    for (const auto* states : {&hist_.pairs, &hist_.walls}) {
      out.put(std::uint64_t(states->size()));
      for (const auto& st : *states) {
        out.put(st.spring);
        out.put(st.overlap);
      }
    }
  }

  /// Replaces the state with a saved one; the solver must have the same type and box (ArchiveError
  /// otherwise), its parameters are this run's. Nothing changes unless the whole block reads correctly.
  void load_state(ArchiveReader& in) {
    in.expect("dem::Grains");
    check_signature(in, checkpoint_signature());
    check_box(in, box_);
    const auto np = in.get<std::uint64_t>();
    if (np > in.remaining()) throw ArchiveError(fmt::format("checkpoint claims {} planes", np));
    std::vector<Plane<D, T>> planes(static_cast<std::size_t>(np));
    for (auto& pl : planes) {
      in.get_into(pl.point);
      in.get_into(pl.normal);
    }
    storage_type s;
    load_storage(in, s);
    const bool ready = in.get<std::uint8_t>() != 0;
    T reals[4];
    for (T& v : reals) v = in.get<T>();
    const double time = in.get<double>();
    std::int64_t counts[8];
    for (auto& v : counts) v = in.get<std::int64_t>();
    std::vector<std::int64_t> ids_at_build;
    std::vector<VecT> x_at_build;
    in.get_vector(ids_at_build, "grain ids at the last list build");
    in.get_vector(x_at_build, "grain positions at the last list build");
    ContactHistory<D, T> hist;
    for (auto* states : {&hist.pairs, &hist.walls}) {
      const auto n = in.get<std::uint64_t>();
      if (n > in.remaining()) throw ArchiveError(fmt::format("checkpoint claims {} contact states", n));
      states->resize(std::size_t(n));
      for (auto& st : *states) {
        in.get_into(st.spring);
        st.overlap = in.get<T>();
      }
    }
    neighbor::NeighborList list;
    std::optional<detail::search_t<D, T>> search;
    if (ready) {
      if (x_at_build.size() != s.size() || ids_at_build.size() != s.size() || hist.walls.size() != s.size() * planes.size())
        throw ArchiveError(fmt::format("inconsistent grain state: {} grains, {} list positions, {} ids, {} wall states",
                                       s.size(), x_at_build.size(), ids_at_build.size(), hist.walls.size()));
      search.emplace(box_, reals[3]);
      search->build(std::span<const VecT>(x_at_build), neighbor::HalfList{}, list);
      if (list.pairs() != hist.pairs.size())
        throw ArchiveError(fmt::format("the rebuilt Verlet list has {} pairs, the saved contact history {}",
                                       list.pairs(), hist.pairs.size()));
    }
    planes_ = std::move(planes);
    s_ = std::move(s);
    ready_ = ready;
    dt_ = reals[0];
    tc_ = reals[1];
    skin_ = reals[2];
    search_cutoff_ = reals[3];
    time_ = time;
    steps_ = long(counts[0]);
    rebuilds_ = long(counts[1]);
    collisions_ = counts[2];
    next_id_ = counts[3];
    contacts_ = std::size_t(counts[4]);
    wall_contacts_ = std::size_t(counts[5]);
    initial_overlaps_ = std::size_t(counts[6]);
    relax_sweeps_ = int(counts[7]);
    ids_at_build_ = std::move(ids_at_build);
    x_at_build_ = std::move(x_at_build);
    hist_.pairs = std::move(hist.pairs);
    hist_.walls = std::move(hist.walls);
    list_ = std::move(list);
    old_list_ = neighbor::NeighborList{};
    search_ = std::move(search);
  }

  // -------------------------------------------------------------- stepping
  /// One velocity-Verlet step of dt().
  void step() { step_with(ensure_ready()); }

  /// Advance by dt_outer (e.g. one fluid step) in n equal sub-steps, n = ceil(dt_outer / dt()); returns n.
  int advance(T dt_outer) {
    check::positive("dt_outer", dt_outer);
    const T dt = ensure_ready();
    const double n = std::ceil(double(dt_outer) / double(dt) * (1 - 1e-12));
    if (!(n < double(std::numeric_limits<int>::max())))
      throw InvalidParameter("dt_outer", fmt::format("{}", dt_outer), "fewer than 2^31 sub-steps");
    const int steps = std::max(1, int(n));
    const T h = dt_outer / T(steps);
    for (int k = 0; k < steps; ++k) step_with(h);
    return steps;
  }

private:
  static std::string_view law_name() {
    if constexpr (requires { law_type::name; }) return law_type::name;
    else if constexpr (requires { Law::name; }) return Law::name;
    else return "unnamed";
  }

  T ensure_ready() {
    if (!ready_) setup();
    return dt_;
  }

  void compute_time_step() {
    const auto& m = s_.template get<field::Mass>();
    const auto& r = s_.template get<field::Radius>();
    const auto& fx = s_.template get<field::Fixed>();
    T mmin = std::numeric_limits<T>::max(), rmin = mmin;
    bool any_fixed = false;
    for (std::size_t i = 0; i < s_.size(); ++i) {
      mmin = std::min(mmin, m[i]);
      rmin = std::min(rmin, r[i]);
      any_fixed = any_fixed || fx[i];
    }
    tc_ = law_.collision_time(mmin / 2, rmin / 2, false);
    if (!planes_.empty()) tc_ = std::min(tc_, law_.collision_time(mmin, rmin, true));
    if (any_fixed) tc_ = std::min(tc_, law_.collision_time(mmin, rmin / 2, false));
    if (p_.dt == T(0)) {
      dt_ = tc_ / p_.dt_ratio;
    } else {
      dt_ = p_.dt;
      if (tc_ / dt_ < p_.min_dt_ratio)
        throw InvalidParameter("dt", fmt::format("{}", dt_),
                               fmt::format("<= t_c / min_dt_ratio = {} (collision time t_c = {}, t_c / dt = {:.3g})",
                                           tc_ / p_.min_dt_ratio, tc_, tc_ / dt_));
    }
  }

  // ---------------------------------------------------------------- lists
  T max_radius() const noexcept {
    T rmax = 0;
    for (T r : s_.template get<field::Radius>()) rmax = std::max(rmax, r);
    return rmax;
  }

  void rebuild() {
    ScopedTimer timer(timings_.neighbor);
    auto& x = s_.template get<field::Position>();
    for (auto& xi : x) xi = box_.wrap(xi);
    const T rmax = max_radius();
    skin_ = p_.skin > T(0) ? p_.skin : T(0.4) * rmax;
    const T cutoff = T(2) * rmax + skin_;
    if (!search_ || search_cutoff_ != cutoff) {
      search_.emplace(box_, cutoff);
      search_cutoff_ = cutoff;
    }
    // re-sort by cell now and then: neighbours close in memory (the history follows by id)
    with_step_context([&] {
      if (p_.sort_every > 0 && rebuilds_ % p_.sort_every == 0 && s_.size() > 1) {
        if (auto perm = detail::sort_order(*search_, std::span<const VecT>(x)); !perm.empty()) s_.permute(perm);
      }
      std::swap(list_, old_list_);
      search_->build(std::span<const VecT>(s_.template get<field::Position>()), neighbor::HalfList{}, list_);
    });
    const auto& ids = s_.template get<field::Id>();
    hist_.remap(old_list_, ids_at_build_, list_, ids, planes_.size());
    ids_at_build_.assign(ids.begin(), ids.end());
    x_at_build_.assign(x.begin(), x.end());
    ++rebuilds_;
  }

  /// The neighbour search reports a bad position by index without knowing the step; add step, time and id.
  template <class F>
  void with_step_context(F&& f) {
    demps::with_step_context(f, steps_, time_, s_.template get<field::Id>());
  }

  // ------------------------------------------------------- initial overlaps
  void handle_initial_overlaps() {
    initial_overlaps_ = count_overlaps(true);
    if (initial_overlaps_ == 0) return;
    if (p_.initial_overlap == InitialOverlap::refuse) {
      throw InvalidParameter("initial overlap", worst_overlap_,
                             fmt::format("at most overlap_tolerance = {} of the smaller radius ({} pairs/walls "
                                         "above it; set initial_overlap = relax to push them apart)",
                                         p_.overlap_tolerance, initial_overlaps_));
    }
    for (relax_sweeps_ = 1; relax_sweeps_ <= 10000; ++relax_sweeps_) {
      relax_sweep();
      if (count_overlaps(false) == 0) break;
    }
    if (count_overlaps(false) != 0)
      throw NumericalFailure(fmt::format("initial overlaps not relaxed after 10000 sweeps: {}", worst_overlap_), 0,
                             0.0);
    rebuild();
  }

  /// Number of grain pairs and grain-wall contacts with overlap above the tolerance; remembers the worst.
  std::size_t count_overlaps(bool describe) {
    const auto& x = s_.template get<field::Position>();
    const auto& r = s_.template get<field::Radius>();
    const auto& id = s_.template get<field::Id>();
    const auto& fx = s_.template get<field::Fixed>();
    std::size_t n = 0;
    T worst = 0;
    for (std::size_t i = 0; i < s_.size(); ++i) {
      for (Index k = list_.offsets[i]; k < list_.offsets[i + 1]; ++k) {
        const auto j = std::size_t(list_.indices[std::size_t(k)]);
        if (fx[i] && fx[j]) continue;
        const T ov = r[i] + r[j] - box_.minimum_image(VecT(x[j] - x[i])).norm();
        const T rel = ov / std::min(r[i], r[j]);
        if (rel > p_.overlap_tolerance) {
          ++n;
          if (rel > worst && describe) {
            worst = rel;
            worst_overlap_ = fmt::format("{:.4g} x radius between grains id {} and id {}", rel, id[i], id[j]);
          }
        }
      }
      if (fx[i]) continue;
      for (std::size_t p = 0; p < planes_.size(); ++p) {
        const T rel = (r[i] - planes_[p].distance(x[i])) / r[i];
        if (rel > p_.overlap_tolerance) {
          ++n;
          if (rel > worst && describe) {
            worst = rel;
            worst_overlap_ = fmt::format("{:.4g} x radius between grain id {} and plane {}", rel, id[i], p);
          }
        }
      }
    }
    return n;
  }

  /// One Jacobi sweep: every overlapping pair is pushed apart along its normal to half the tolerance.
  void relax_sweep() {
    auto& x = s_.template get<field::Position>();
    const auto& r = s_.template get<field::Radius>();
    const auto& fx = s_.template get<field::Fixed>();
    std::vector<VecT> dx(s_.size(), VecT::Zero());
    const T keep = T(0.5) * p_.overlap_tolerance;
    for (std::size_t i = 0; i < s_.size(); ++i) {
      for (Index k = list_.offsets[i]; k < list_.offsets[i + 1]; ++k) {
        const auto j = std::size_t(list_.indices[std::size_t(k)]);
        if (fx[i] && fx[j]) continue;
        const VecT d = box_.minimum_image(VecT(x[j] - x[i]));
        const T dist = d.norm();
        const T ov = r[i] + r[j] - dist - keep * std::min(r[i], r[j]);
        if (ov <= T(0)) continue;
        const VecT n = dist > T(0) ? VecT(d / dist) : VecT(VecT::Unit(D - 1));
        const T wi = fx[i] ? T(0) : (fx[j] ? T(1) : T(0.5)), wj = fx[j] ? T(0) : (fx[i] ? T(1) : T(0.5));
        dx[i] -= wi * ov * n;
        dx[j] += wj * ov * n;
      }
      if (fx[i]) continue;
      for (const auto& pl : planes_) {
        const T ov = r[i] - pl.distance(x[i]) - keep * r[i];
        if (ov > T(0)) dx[i] += ov * pl.normal;
      }
    }
    for (std::size_t i = 0; i < s_.size(); ++i) x[i] = box_.wrap(VecT(x[i] + dx[i]));
    // the list stays valid while no grain has moved more than skin / 2
    T m2 = 0;
    for (std::size_t i = 0; i < s_.size(); ++i) m2 = std::max(m2, box_.minimum_image(VecT(x[i] - x_at_build_[i])).squaredNorm());
    if (T(4) * m2 > skin_ * skin_) rebuild();
  }

  // --------------------------------------------------------------- forces
  /// A pair's reaction on grain j of another thread's block (compute_forces); torque unused without rotation.
  struct Spill {
    Index j;
    VecT force;
    Ang torque;
  };
  struct alignas(64) SpillList {  // a cache line each: every push_back writes the vector's end pointer
    std::vector<Spill> items;
  };
  /// The grains [lo, hi) whose forces a thread writes directly, and where the rest goes.
  struct Block {
    std::size_t lo, hi;
    std::vector<Spill>* spill;
  };

  void compute_forces() {
    ScopedTimer timer(timings_.contact);
    const std::size_t n = s_.size();
    const auto ni = static_cast<std::ptrdiff_t>(n);
    const int nt = ni >= parallel_threshold ? parallel::max_threads() : 1;
    auto& fc = s_.template get<field::ContactForce>();
    Ang* Q = nullptr;
    if constexpr (rotates) Q = s_.template get<field::Torque>().data();
    // Each thread owns the contiguous block of grains whose rows it computes and writes their forces
    // directly; a pair's reaction on a grain of another block goes to the thread's spill list. Grains are
    // sorted by cell (rebuild), so few pairs cross blocks: no per-thread copy of the force field to clear and
    // sum.
    spills_.resize(std::size_t(nt));
    std::int64_t fresh = 0;
    std::size_t touching = 0, wall_touching = 0;
    long bad = -1;
    auto& f = s_.template get<field::Force>();
    const auto& m = s_.template get<field::Mass>();
#if defined(_OPENMP)
#pragma omp parallel num_threads(nt) reduction(+ : fresh, touching, wall_touching) reduction(max : bad) if (nt > 1)
#endif
    {
      const int t = parallel::thread_id(), team = parallel::team_size();
      const auto [lo, hi] = parallel::block_of(ni, t, team);
      auto& spill = spills_[std::size_t(t)].items;
      spill.clear();
      const Block own{std::size_t(lo), std::size_t(hi), &spill};
      std::fill(fc.begin() + lo, fc.begin() + hi, VecT::Zero());
      if constexpr (rotates) std::fill(Q + lo, Q + hi, zero_ang());
      for (std::ptrdiff_t i = lo; i < hi; ++i) pair_row(std::size_t(i), fc.data(), Q, own, fresh, touching, wall_touching, bad);
#if defined(_OPENMP)
#pragma omp barrier
#endif
      // the other blocks' reactions on this block's grains, in thread order: the same result for a given
      // thread count
      for (int u = 0; u < team; ++u)
        for (const Spill& e : spills_[std::size_t(u)].items) {
          const auto j = std::size_t(e.j);
          if (j < std::size_t(lo) || j >= std::size_t(hi)) continue;
          fc[j] += e.force;
          if constexpr (rotates) Q[j] += e.torque;
        }
      // total force = contact + gravity (+ external), for output and diagnostics
      for (std::ptrdiff_t ii = lo; ii < hi; ++ii) {
        const auto i = std::size_t(ii);
        f[i] = fc[i] + m[i] * p_.gravity;
        if constexpr (has_external) f[i] += s_.template get<field::ExternalForce>()[i];
      }
    }
    collisions_ += fresh;
    contacts_ = touching;
    wall_contacts_ = wall_touching;
    if (bad >= 0)
      throw NumericalFailure(fmt::format("grain overlap above max_overlap = {} of the radius (dt = {}, t_c/dt = {:.3g})",
                                         p_.max_overlap, dt_, tc_ / dt_),
                             steps_, time_, long(s_.template get<field::Id>()[std::size_t(bad)]));
  }

  static Ang zero_ang() noexcept {
    if constexpr (D == 2)
      return T(0);
    else
      return Vec<3, T>::Zero();
  }

  /// All contacts of grain i: its half-list row, then the planes.
  DEMPS_DEM_INLINE void pair_row(std::size_t i, VecT* F, Ang* Q, const Block& own, std::int64_t& fresh, std::size_t& touching,
                                 std::size_t& wall_touching, long& bad) {
    const auto& x = s_.template get<field::Position>();
    const auto& v = s_.template get<field::Velocity>();
    const auto& r = s_.template get<field::Radius>();
    const auto& m = s_.template get<field::Mass>();
    const auto& fx = s_.template get<field::Fixed>();
    auto& coll = s_.template get<field::Collisions>();
    const VecT xi = x[i], vi = v[i];
    const T ri = r[i], mi = m[i];
    const bool fi = fx[i] != 0;
    Ang wi{};
    if constexpr (rotates) wi = s_.template get<field::AngularVelocity>()[i];
    const Index kb = list_.offsets[i], ke = list_.offsets[i + 1];
    VecT Fi = VecT::Zero();
    Ang Qi = zero_ang();
    T sqrt_half_mi = T(0);  // sqrt(m_i / 2), computed at the first equal-mass contact of the row
    // The row in chunks, two passes each. The first tests every entry with no branch on the outcome and
    // packs the touching ones; the second computes their forces in row order, so the same arithmetic in the
    // same order as one pass (bit for bit). In the settled bed of bench_dem_bed the contact phase is 10-13 %
    // faster so (benchmarks/README.md, "Session 24").
    Index hit_k[contact_chunk];
    VecT hit_d[contact_chunk];
    T hit_d2[contact_chunk];
    for (Index k0 = kb; k0 < ke; k0 += contact_chunk) {
      const Index k1 = std::min<Index>(ke, k0 + contact_chunk);
      int hits = 0;
      for (Index k = k0; k < k1; ++k) {
        const auto j = std::size_t(list_.indices[std::size_t(k)]);
        // grains are wrapped at each list build and move less than skin/2 between builds, and periods are
        // >= 2 cutoffs: Box::nearest_image's precondition holds
        const VecT d = box_.nearest_image(VecT(x[j] - xi));
        const T rsum = ri + r[j];
        const T d2 = d.squaredNorm();
        // eq. (21): j in J; written as the negated "not in J" test, so that a NaN distance counts as in J,
        // as it did in the single loop
        const bool in = !(d2 >= rsum * rsum) & !(fi & (fx[j] != 0));
        hit_k[hits] = k;
        hit_d[hits] = d;
        hit_d2[hits] = d2;
        hits += int(in);
        ContactState<D, T>& st = hist_.pairs[std::size_t(k)];
        if ((!in) & (st.overlap > T(0))) st = ContactState<D, T>{};  // a contact that has just ended
      }
      for (int h = 0; h < hits; ++h) {
        const Index k = hit_k[h];
        const auto j = std::size_t(list_.indices[std::size_t(k)]);
        ContactState<D, T>& st = hist_.pairs[std::size_t(k)];
        const VecT d = hit_d[h];
        const T rsum = ri + r[j];
        const T dist = std::sqrt(hit_d2[h]);
        ContactInput<D, T> c;
        c.overlap = rsum - dist;
        c.normal = d * (T(1) / dist);
        c.vrel = v[j] - vi;
        if constexpr (rotates) {
          const Ang& wj = s_.template get<field::AngularVelocity>()[j];
          c.vrel -= cross(Ang(ri * wi + r[j] * wj), c.normal);
        }
        const T mj = m[j];
        if (mj == mi && !fi && !fx[j]) {  // equal masses (monodisperse beds): m* = m/2, its root once per row
          if (!(sqrt_half_mi > T(0))) sqrt_half_mi = std::sqrt(T(0.5) * mi);
          c.m_eff = T(0.5) * mi;
          c.sqrt_m_eff = sqrt_half_mi;
        } else {
          c.m_eff = fi ? mj : (fx[j] ? mi : mi * mj / (mi + mj));
          c.sqrt_m_eff = std::sqrt(c.m_eff);
        }
        c.r_eff = ri * r[j] / rsum;
        c.mu = law_.mu(VecT(xi + ri * c.normal));
        c.wall = false;
        if (!(st.overlap > T(0))) {  // a new contact: one collision for each grain
          ++fresh;
#if defined(_OPENMP)
#pragma omp atomic
#endif
          ++coll[i];
#if defined(_OPENMP)
#pragma omp atomic
#endif
          ++coll[j];
        }
        if (c.overlap > p_.max_overlap * std::min(ri, r[j])) bad = std::max(bad, long(i));
        ++touching;
        const ContactResult<D, T> res = law_.force(c, st, dt_);
        Fi += res.force;
        Ang tj = zero_ang();  // the reaction torque on j (stays zero without rotation)
        if constexpr (rotates) {
          const Ang tq = torque_of(c.normal, res.force);  // lever +r_i n on i, -r_j n with -F on j
          Qi += ri * tq;
          tj = r[j] * tq;
        }
        if (j >= own.lo && j < own.hi) {
          F[j] -= res.force;
          if constexpr (rotates) Q[j] += tj;
        } else {
          own.spill->push_back(Spill{Index(j), VecT(-res.force), tj});
        }
      }
    }
    if (!fi) {
      for (std::size_t p = 0; p < planes_.size(); ++p) {
        ContactState<D, T>& st = hist_.walls[i * planes_.size() + p];
        const T dist = planes_[p].distance(xi);
        if (dist >= ri) {
          if (st.overlap > T(0)) st = ContactState<D, T>{};
          continue;
        }
        ContactInput<D, T> c;
        c.overlap = ri - dist;
        c.normal = -planes_[p].normal;
        c.vrel = -vi;
        if constexpr (rotates) c.vrel -= cross(Ang(ri * wi), c.normal);
        c.m_eff = mi;
        c.sqrt_m_eff = std::sqrt(mi);
        c.r_eff = ri;
        c.mu = law_.mu(VecT(xi + ri * c.normal));
        c.wall = true;
        if (!(st.overlap > T(0))) {
          ++fresh;
#if defined(_OPENMP)
#pragma omp atomic
#endif
          ++coll[i];
        }
        if (c.overlap > p_.max_overlap * ri) bad = std::max(bad, long(i));
        ++wall_touching;
        const ContactResult<D, T> res = law_.force(c, st, dt_);
        Fi += res.force;
        if constexpr (rotates) Qi += ri * torque_of(c.normal, res.force);
      }
    }
    F[i] += Fi;
    if constexpr (rotates) Q[i] += Qi;
  }

  // ------------------------------------------------------------ integrate
  // Velocity Verlet with a predicted velocity for the dashpots: before the force evaluation the velocities
  // get the full step of the old acceleration, v* = v^n + h a^n, and the forces (which depend on velocity
  // through the dashpots and the tangential increment) are evaluated with (x^{n+1}, v*); afterwards
  // v^{n+1} = v* + h/2 (a^{n+1} - a^n) = v^n + h/2 (a^n + a^{n+1}). For velocity-independent forces this is
  // exactly velocity Verlet (symplectic); for the dashpot it keeps the damping second-order accurate
  // (using v^{n+1/2} would lag by half a step and bias the restitution by a few per cent at t_c/50).

  /// v += h/2 a; x += h v; v += h/2 a (a from the last force evaluation, the current external force);
  /// returns the largest squared displacement since the last list build.
  T drift_and_predict(T h) {
    auto& x = s_.template get<field::Position>();
    auto& v = s_.template get<field::Velocity>();
    const auto& fc = s_.template get<field::ContactForce>();
    const auto& m = s_.template get<field::Mass>();
    const auto& fx = s_.template get<field::Fixed>();
    const auto ni = static_cast<std::ptrdiff_t>(s_.size());
    T m2 = 0;
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) reduction(max : m2) if (ni >= parallel_threshold)
#endif
    for (std::ptrdiff_t ii = 0; ii < ni; ++ii) {
      const auto i = std::size_t(ii);
      if (fx[i]) continue;
      VecT a = fc[i] + m[i] * p_.gravity;
      if constexpr (has_external) a += s_.template get<field::ExternalForce>()[i];
      a *= h / (T(2) * m[i]);
      v[i] += a;
      x[i] += h * v[i];
      v[i] += a;
      if constexpr (rotates) {
        Ang tq = s_.template get<field::Torque>()[i];
        if constexpr (has_external) tq += s_.template get<field::ExternalTorque>()[i];
        // eq. (7) of the paper, I from eq. (8)
        s_.template get<field::AngularVelocity>()[i] += (h / inertia(m[i], s_.template get<field::Radius>()[i])) * tq;
      }
      const VecT d = x[i] - x_at_build_[i];  // positions are wrapped only at rebuilds
      const T d2 = d.squaredNorm();
      if (!(d2 <= m2)) m2 = std::isnan(d2) ? std::numeric_limits<T>::infinity() : std::max(m2, d2);
    }
    return m2;
  }

  /// v += h/2 (a^{n+1} - a^n): only the contact part changed within the step.
  void correct(T h) {
    auto& v = s_.template get<field::Velocity>();
    const auto& fc = s_.template get<field::ContactForce>();
    const auto& m = s_.template get<field::Mass>();
    const auto& fx = s_.template get<field::Fixed>();
    const auto ni = static_cast<std::ptrdiff_t>(s_.size());
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) if (ni >= parallel_threshold)
#endif
    for (std::ptrdiff_t ii = 0; ii < ni; ++ii) {
      const auto i = std::size_t(ii);
      if (fx[i]) continue;
      v[i] += (h / (T(2) * m[i])) * (fc[i] - fc_old_[i]);
      if constexpr (rotates) {
        const T I = inertia(m[i], s_.template get<field::Radius>()[i]);
        s_.template get<field::AngularVelocity>()[i] +=
            (h / (T(2) * I)) * Ang(s_.template get<field::Torque>()[i] - tq_old_[i]);
      }
    }
  }

  void step_with(T h) {
    T m2;
    {
      ScopedTimer timer(timings_.integrate);
      m2 = drift_and_predict(h);
    }
    if (!std::isfinite(m2)) throw_non_finite();
    if (T(4) * m2 > skin_ * skin_) rebuild();
    // keep a^n: the force evaluation writes a fresh contact force (and torque)
    fc_old_.swap(s_.template get<field::ContactForce>());
    if constexpr (rotates) tq_old_.swap(s_.template get<field::Torque>());
    resize_like(s_.template get<field::ContactForce>(), fc_old_);
    if constexpr (rotates) resize_like(s_.template get<field::Torque>(), tq_old_);
    const T saved = dt_;
    dt_ = h;  // the tangential spring increment uses the step actually taken
    compute_forces();
    dt_ = saved;
    {
      ScopedTimer timer(timings_.integrate);
      correct(h);
    }
    time_ += double(h);
    ++steps_;
  }

  template <class V>
  static void resize_like(V& target, const V& model) {
    if (target.size() != model.size()) target.resize(model.size());
  }

  [[noreturn]] void throw_non_finite() const {
    const auto& x = s_.template get<field::Position>();
    for (std::size_t i = 0; i < s_.size(); ++i)
      if (!x[i].allFinite())
        throw NumericalFailure("grain position not finite", steps_, time_, long(s_.template get<field::Id>()[i]));
    throw NumericalFailure("grain displacement not finite", steps_, time_);
  }

  Box<D, T> box_;
  Parameters p_;
  law_type law_;
  storage_type s_;
  std::vector<Plane<D, T>> planes_;
  ContactHistory<D, T> hist_;
  neighbor::NeighborList list_, old_list_;
  std::optional<detail::search_t<D, T>> search_;
  T search_cutoff_ = 0;
  std::vector<std::int64_t> ids_at_build_;
  std::vector<VecT> x_at_build_;
  std::vector<VecT> fc_old_;
  std::vector<Ang> tq_old_;
  std::vector<SpillList> spills_;
  T dt_ = 0, tc_ = 0, skin_ = 0;
  double time_ = 0;
  long steps_ = 0, rebuilds_ = 0;
  std::int64_t collisions_ = 0, next_id_ = 0;
  std::size_t contacts_ = 0, wall_contacts_ = 0, initial_overlaps_ = 0;
  int relax_sweeps_ = 0;
  std::string worst_overlap_;
  GrainTimings timings_;
  bool ready_ = false;
  // The policies are empty types; [[no_unique_address]] keeps them free (LockedRotation, NoExternalForce
  // also add no fields to the storage).
  [[no_unique_address]] Rotation rotation_{};
  [[no_unique_address]] External external_{};
};

}  // namespace demps::dem
