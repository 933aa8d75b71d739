#pragma once
// Checkpoint files: the complete state of a solver (anything with save_state(ArchiveWriter&) const and
// load_state(ArchiveReader&): mps::Fluid, dem::Grains, Coupled), written atomically (temporary + rename),
// so a run killed mid-write leaves the previous checkpoint intact.
//
// File layout (docs/io.md):
//   8 bytes  "DEMPSCKP"            magic
//   u32      format version         (checkpoint_format_version; other versions are refused)
//   u32      0x01020304             byte-order mark (a file from a machine of the other byte order is refused)
//   u64      payload length
//   payload  the solver's archive, which begins with its type signature (refused on mismatch)
//   u64      FNV-1a 64 of the payload (a corrupt file is refused)
// Checkpoints hold no wall-clock data: two runs that reach the same state write the same bytes.
#include "demps/core/archive.hpp"
#include "demps/io/atomic_file.hpp"

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace demps::io {

inline constexpr std::uint32_t checkpoint_format_version = 1;
inline constexpr std::array<char, 8> checkpoint_magic{'D', 'E', 'M', 'P', 'S', 'C', 'K', 'P'};

template <class S>
concept SavesState = requires(const S& s, ArchiveWriter& w) { s.save_state(w); };
template <class S>
concept LoadsState = requires(S& s, ArchiveReader& r) { s.load_state(r); };
template <class S>
concept Checkpointable = SavesState<S> && LoadsState<S>;

namespace detail {
inline std::uint64_t fnv1a(const std::byte* p, std::size_t n) noexcept {
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= std::uint64_t(p[i]);
    h *= 1099511628211ull;
  }
  return h;
}
template <class V>
void append_raw(std::vector<std::byte>& out, const V& v) {
  const auto* b = reinterpret_cast<const std::byte*>(&v);
  out.insert(out.end(), b, b + sizeof(V));
}
template <class V>
V read_raw(const std::vector<std::byte>& in, std::size_t at) {
  V v;
  std::memcpy(&v, in.data() + at, sizeof(V));
  return v;
}
constexpr std::size_t checkpoint_header_bytes = 8 + 4 + 4 + 8;
}  // namespace detail

/// The file name of a checkpoint: every '*' in pattern is replaced by the step number (a series of files,
/// as LAMMPS' write_restart does); without '*' the one file is replaced each time.
inline std::filesystem::path checkpoint_path(const std::string& pattern, long step) {
  std::string out;
  for (char c : pattern) out += c == '*' ? fmt::format("{}", step) : std::string(1, c);
  return out;
}

/// Writes solver's state to path atomically.
template <SavesState S>
void write_checkpoint(const std::filesystem::path& path, const S& solver) {
  ArchiveWriter w;
  solver.save_state(w);
  const auto& payload = w.bytes();
  std::vector<std::byte> head;
  head.reserve(detail::checkpoint_header_bytes);
  for (char c : checkpoint_magic) head.push_back(std::byte(c));
  detail::append_raw(head, checkpoint_format_version);
  detail::append_raw(head, std::uint32_t(0x01020304));
  detail::append_raw(head, std::uint64_t(payload.size()));
  std::vector<std::byte> tail;
  detail::append_raw(tail, detail::fnv1a(payload.data(), payload.size()));
  AtomicFile file(path);
  file.write(head.data(), head.size());
  file.write(payload.data(), payload.size());
  file.write(tail.data(), tail.size());
  file.commit();
}

/// An opened checkpoint: the frame (magic, version, byte order, length, checksum) checked on construction,
/// then read in one or more stages with read(fn), fn(ArchiveReader&) - e.g. a block of the caller's own
/// before the solver's state - and closed with finish(), which refuses bytes left unread (a file written by
/// something else). Every ArchiveError names the file.
class CheckpointReader {
public:
  explicit CheckpointReader(std::filesystem::path path) : path_(std::move(path)), r_(open(path_)) {}

  template <class F>
  void read(F&& fn) {
    try {
      fn(r_);
    } catch (const ArchiveError& e) {
      throw error(e.what());
    }
  }
  void finish() const {
    if (!r_.at_end()) throw error(fmt::format("{} bytes left after the state was read", r_.remaining()));
  }

private:
  ArchiveError error(const std::string& what) const { return error(path_, what); }
  static ArchiveError error(const std::filesystem::path& path, const std::string& what) {
    return ArchiveError(fmt::format("cannot restart from '{}': {}", path.string(), what));
  }

  static ArchiveReader open(const std::filesystem::path& path) {
    auto fail = [&](const std::string& what) { return error(path, what); };
    std::vector<std::byte> bytes;
    {
      std::FILE* f = std::fopen(path.c_str(), "rb");
      if (!f) throw fail("cannot open the file");
      std::array<std::byte, 1 << 16> chunk{};
      std::size_t n = 0;
      while ((n = std::fread(chunk.data(), 1, chunk.size(), f)) > 0) bytes.insert(bytes.end(), chunk.begin(), chunk.begin() + long(n));
      std::fclose(f);
    }
    if (bytes.size() < detail::checkpoint_header_bytes + 8) throw fail(fmt::format("{} bytes: too short for a checkpoint", bytes.size()));
    for (std::size_t k = 0; k < checkpoint_magic.size(); ++k)
      if (char(bytes[k]) != checkpoint_magic[k]) throw fail("not a demps checkpoint (no DEMPSCKP magic)");
    const auto version = detail::read_raw<std::uint32_t>(bytes, 8);
    if (version != checkpoint_format_version)
      throw fail(fmt::format("checkpoint format version {}, this build reads version {}", version, checkpoint_format_version));
    if (detail::read_raw<std::uint32_t>(bytes, 12) != 0x01020304u) throw fail("written on a machine of the other byte order");
    const auto length = detail::read_raw<std::uint64_t>(bytes, 16);
    if (length != bytes.size() - detail::checkpoint_header_bytes - 8)
      throw fail(fmt::format("payload length {} but the file holds {} bytes of payload (truncated or padded)", length,
                             bytes.size() - detail::checkpoint_header_bytes - 8));
    const std::size_t begin = detail::checkpoint_header_bytes, end = begin + std::size_t(length);
    if (detail::read_raw<std::uint64_t>(bytes, end) != detail::fnv1a(bytes.data() + begin, std::size_t(length)))
      throw fail("checksum mismatch (the file is corrupt)");
    return ArchiveReader(std::move(bytes), begin, end);
  }

  std::filesystem::path path_;
  ArchiveReader r_;
};

/// Reads a checkpoint into solver (which must have been built with the same type, box and spacing).
/// Throws ArchiveError, naming the file and what does not match. A Fluid or Grains that refuses a checkpoint
/// is unchanged; a Coupled solver may have taken its fluid's part already: do not step it after a refusal.
template <LoadsState S>
void read_checkpoint(const std::filesystem::path& path, S& solver) {
  CheckpointReader in(path);
  in.read([&](ArchiveReader& r) { solver.load_state(r); });
  in.finish();
}

}  // namespace demps::io
