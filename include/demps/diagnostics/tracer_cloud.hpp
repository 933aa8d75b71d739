#pragma once
// The mean displacement of a cloud of fluid particles, followed by id through re-sorting: the fluid particles
// that started within a radius of a point. It is what a neutrally buoyant grain released at that point
// should follow: a grain that moves with it adds no force of its own, whatever the water does
// (examples/settling metric max_displacement_from_fluid_d, tests/validation/settling.test.cpp).
// Each particle's displacement is taken under the minimum-image convention from its own start, so a cloud
// that crosses a periodic boundary is followed; a displacement must stay below half a period.
#include "demps/core/box.hpp"
#include "demps/core/errors.hpp"
#include "demps/core/fields.hpp"
#include "demps/mps/particle_kind.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace demps::diagnostics {

template <int D, Scalar T>
class TracerCloud {
public:
  using VecT = Vec<D, T>;

  /// The fluid particles of `particles` (Position, Id, Kind) within `radius` of `centre` (minimum image);
  /// throws when there is none.
  template <class Storage>
  TracerCloud(const Storage& particles, const Box<D, T>& box, const VecT& centre, T radius) : box_(box) {
    check::positive("tracer_cloud.radius", radius);
    const auto& x = particles.template get<demps::field::Position>();
    const auto& id = particles.template get<demps::field::Id>();
    const auto& kind = particles.template get<mps::field::Kind>();
    std::vector<std::pair<std::int64_t, VecT>> picked;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (kind[i] == std::uint8_t(mps::ParticleKind::Fluid) && box.minimum_image(VecT(x[i] - centre)).norm() < radius)
        picked.emplace_back(std::int64_t(id[i]), x[i]);
    if (picked.empty())
      throw InvalidParameter("tracer_cloud.radius", fmt::format("{}", double(radius)),
                             "large enough to hold a fluid particle around the centre");
    std::sort(picked.begin(), picked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [i, x0] : picked) {
      ids_.push_back(i);
      start_.push_back(x0);
    }
  }

  std::size_t size() const noexcept { return ids_.size(); }

  /// The mean displacement of the cloud's particles since the start; throws when one of them is gone.
  template <class Storage>
  VecT displacement(const Storage& particles) const {
    const auto& x = particles.template get<demps::field::Position>();
    const auto& id = particles.template get<demps::field::Id>();
    VecT sum = VecT::Zero();
    std::size_t found = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto it = std::lower_bound(ids_.begin(), ids_.end(), std::int64_t(id[i]));
      if (it == ids_.end() || *it != std::int64_t(id[i])) continue;
      sum += box_.minimum_image(VecT(x[i] - start_[std::size_t(it - ids_.begin())]));
      ++found;
    }
    if (found != ids_.size())
      throw InvalidParameter("tracer_cloud", fmt::format("{} of {} particles found", found, ids_.size()),
                             "every particle of the cloud still present");
    return sum / T(found);
  }

private:
  Box<D, T> box_;
  std::vector<std::int64_t> ids_;  // sorted
  std::vector<VecT> start_;        // in the order of ids_
};

}  // namespace demps::diagnostics
