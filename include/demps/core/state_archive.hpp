#pragma once
// Archive blocks shared by the solvers' checkpoints: the domain box (checked, not restored: it is part of
// how the solver was built) and a whole particle storage (every field by name, restored).
#include "demps/core/archive.hpp"
#include "demps/core/box.hpp"
#include "demps/core/particle_storage.hpp"

#include <string>
#include <string_view>

namespace demps {

/// "double", "float", "long double": the scalar type in a checkpoint signature.
template <class T>
constexpr std::string_view scalar_name() {
  if constexpr (std::is_same_v<T, double>) return "double";
  else if constexpr (std::is_same_v<T, float>) return "float";
  else return "long double";
}

/// The names of a storage's fields, comma separated: part of a solver's checkpoint signature, so that a
/// checkpoint of a scene with other fields (another policy set) is refused by name.
template <int D, class T, class List>
std::string field_names(const ParticleStorage<D, T, List>& s) {
  std::string names;
  s.for_each_field([&](auto tag, const auto&) {
    if (!names.empty()) names += ',';
    names += decltype(tag)::name;
  });
  return names;
}

template <int D, class T>
void save_box(ArchiveWriter& out, const Box<D, T>& box) {
  out.tag("box");
  out.put(box.lo());
  out.put(box.hi());
  for (int a = 0; a < D; ++a) out.put(std::uint8_t(box.periodic(a)));
}

/// Refuses a checkpoint written for another domain.
template <int D, class T>
void check_box(ArchiveReader& in, const Box<D, T>& box) {
  in.expect("box");
  expect_equal(in, box.lo(), "box lower corner");
  expect_equal(in, box.hi(), "box upper corner");
  for (int a = 0; a < D; ++a) expect_equal(in, std::uint8_t(box.periodic(a)), fmt::format("periodicity of axis {}", a));
}

template <int D, class T, class List>
void save_storage(ArchiveWriter& out, const ParticleStorage<D, T, List>& s) {
  out.tag("particles");
  out.put(std::uint64_t(s.size()));
  out.put(std::uint64_t(List::size));
  s.for_each_field([&](auto tag, const auto& column) {
    out.text(decltype(tag)::name);
    out.put_vector(column);
  });
}

/// Replaces every field of s with the archived one (same fields, same order, same length).
template <int D, class T, class List>
void load_storage(ArchiveReader& in, ParticleStorage<D, T, List>& s) {
  in.expect("particles");
  const auto n = in.get<std::uint64_t>();
  expect_equal(in, std::uint64_t(List::size), "number of particle fields");
  s.resize(std::size_t(n));
  s.for_each_field([&](auto tag, auto& column) {
    const std::string_view name = decltype(tag)::name;
    in.expect(name);
    in.get_vector(column, name, std::int64_t(n));
  });
}

}  // namespace demps
