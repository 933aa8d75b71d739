#pragma once
// A binary archive of a solver's state: what checkpoints are made of (io/checkpoint.hpp puts one in a file).
//
// The byte stream is fully determined by the values written: numbers are copied in the machine's byte order
// (the file header records it), Eigen vectors coefficient by coefficient, structs member by member by their
// own save/load, never as raw struct bytes (padding would make two identical states differ). Each block is
// introduced by a named tag, so a reader that expects "grains" and finds "fluid" says so instead of reading
// garbage; every vector carries its length, and a read past the end is an error, never undefined behaviour.
#include "demps/core/types.hpp"

#include <fmt/format.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace demps {

/// A checkpoint that does not match what reads it: wrong solver type, wrong block, truncated, corrupt.
class ArchiveError : public std::runtime_error {
public:
  explicit ArchiveError(const std::string& what) : std::runtime_error(what) {}
};

namespace detail {
template <class V>
concept ArchiveNumber = std::is_arithmetic_v<V>;
template <class V>
concept ArchiveEigen = requires(V v) {
  { V::SizeAtCompileTime } -> std::convertible_to<int>;
  v.data();
} && (V::SizeAtCompileTime > 0);
}  // namespace detail

/// Appends values to a byte buffer.
class ArchiveWriter {
public:
  /// A named block marker; the reader checks it with expect().
  void tag(std::string_view name) { text(name); }

  void text(std::string_view s) {
    put(std::uint64_t(s.size()));
    append(s.data(), s.size());
  }

  template <class V>
    requires detail::ArchiveNumber<V> || detail::ArchiveEigen<V>
  void put(const V& v) {
    if constexpr (detail::ArchiveNumber<V>) {
      append(&v, sizeof(V));
    } else {
      using S = std::remove_cvref_t<decltype(v.data()[0])>;
      for (int k = 0; k < int(V::SizeAtCompileTime); ++k) put(S(v.data()[k]));
    }
  }

  /// Length, then the elements.
  template <class V>
  void put_vector(const std::vector<V>& v) {
    put(std::uint64_t(v.size()));
    if constexpr (detail::ArchiveNumber<V>) {
      append(v.data(), v.size() * sizeof(V));
    } else {
      for (const V& x : v) put(x);
    }
  }

  const std::vector<std::byte>& bytes() const noexcept { return buf_; }
  std::vector<std::byte>& bytes() noexcept { return buf_; }

private:
  void append(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::byte*>(p);
    buf_.insert(buf_.end(), b, b + n);
  }
  std::vector<std::byte> buf_;
};

/// Reads what an ArchiveWriter wrote, in the same order. Every mismatch is an ArchiveError naming what
/// was expected.
class ArchiveReader {
public:
  explicit ArchiveReader(std::vector<std::byte> bytes, std::size_t begin = 0, std::size_t end = std::size_t(-1))
      : buf_(std::move(bytes)), pos_(begin), end_(std::min(end, buf_.size())) {}

  /// Checks the next block marker.
  void expect(std::string_view name) {
    const std::string got = text();
    if (got != name)
      throw ArchiveError(fmt::format("checkpoint block '{}' found where '{}' was expected", got, name));
  }

  std::string text() {
    const auto n = get<std::uint64_t>();
    need(n, "text");
    std::string s(reinterpret_cast<const char*>(buf_.data() + pos_), std::size_t(n));
    pos_ += std::size_t(n);
    return s;
  }

  template <class V>
    requires detail::ArchiveNumber<V> || detail::ArchiveEigen<V>
  V get() {
    V v;
    get_into(v);
    return v;
  }

  template <class V>
    requires detail::ArchiveNumber<V> || detail::ArchiveEigen<V>
  void get_into(V& v) {
    if constexpr (detail::ArchiveNumber<V>) {
      need(sizeof(V), "number");
      std::memcpy(&v, buf_.data() + pos_, sizeof(V));
      pos_ += sizeof(V);
    } else {
      using S = std::remove_cvref_t<decltype(v.data()[0])>;
      for (int k = 0; k < int(V::SizeAtCompileTime); ++k) v.data()[k] = get<S>();
    }
  }

  /// Reads a vector; with expected_size >= 0 its length must be that.
  template <class V>
  void get_vector(std::vector<V>& v, std::string_view what, std::int64_t expected_size = -1) {
    const auto n = get<std::uint64_t>();
    if (expected_size >= 0 && n != std::uint64_t(expected_size))
      throw ArchiveError(fmt::format("checkpoint '{}' has {} entries, expected {}", what, n, expected_size));
    if (n > (end_ - pos_) / element_bytes<V>())
      throw ArchiveError(fmt::format("checkpoint '{}' claims {} entries but the file ends first", what, n));
    v.resize(std::size_t(n));
    if constexpr (detail::ArchiveNumber<V>) {
      std::memcpy(v.data(), buf_.data() + pos_, std::size_t(n) * sizeof(V));
      pos_ += std::size_t(n) * sizeof(V);
    } else {
      for (V& x : v) get_into(x);
    }
  }

  bool at_end() const noexcept { return pos_ == end_; }
  std::size_t remaining() const noexcept { return end_ - pos_; }

private:
  template <class V>
  static constexpr std::size_t element_bytes() {
    if constexpr (detail::ArchiveNumber<V>) return sizeof(V);
    else return sizeof(typename V::Scalar) * std::size_t(V::SizeAtCompileTime);
  }
  void need(std::uint64_t n, const char* what) const {
    if (n > end_ - pos_)
      throw ArchiveError(fmt::format("checkpoint truncated: {} bytes of {} needed, {} left", n, what, end_ - pos_));
  }
  std::vector<std::byte> buf_;
  std::size_t pos_, end_;
};

/// Reads a value and refuses the archive unless it equals the one of the solver it is loaded into
/// (structural settings such as the box or the particle spacing; what = its name for the message).
template <class V>
void expect_equal(ArchiveReader& in, const V& current, std::string_view what) {
  const V saved = in.template get<V>();
  bool same = false;
  if constexpr (detail::ArchiveNumber<V>) same = saved == current;
  else same = (saved.array() == current.array()).all();
  if (!same) {
    if constexpr (detail::ArchiveNumber<V>)
      throw ArchiveError(fmt::format("checkpoint {} = {} differs from this run's {}", what, saved, current));
    else
      throw ArchiveError(fmt::format("checkpoint {} = ({}) differs from this run's ({})", what,
                                     fmt::join(saved.data(), saved.data() + saved.size(), ", "),
                                     fmt::join(current.data(), current.data() + current.size(), ", ")));
  }
}

/// The bytes of a solver's state (what a checkpoint's payload holds): for comparing two states exactly.
template <class S>
std::vector<std::byte> state_bytes(const S& solver) {
  ArchiveWriter w;
  solver.save_state(w);
  return std::move(w.bytes());
}

/// The first entry of a solver's state: its type signature. A checkpoint of another solver type (other
/// dimension, scalar, policies or fields) is refused with both names.
inline void check_signature(ArchiveReader& in, std::string_view expected) {
  const std::string saved = in.text();
  if (saved != expected)
    throw ArchiveError(fmt::format("it was written by '{}', which is not this solver '{}'", saved, expected));
}

}  // namespace demps
