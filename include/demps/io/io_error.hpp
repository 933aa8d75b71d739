#pragma once
// The one way output fails: a file that could not be written. The message always names the path, so a
// run that dies at hour ten says which file (and usually why: disk full, missing directory, permissions).
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <stdexcept>
#include <string>
#include <system_error>

namespace demps::io {

/// A file could not be created, written, flushed or renamed. path() is the file the caller asked for.
class IoError : public std::runtime_error {
public:
  IoError(const std::filesystem::path& path, const std::string& what)
      : std::runtime_error(fmt::format("cannot write '{}': {}", path.string(), what)), path_(path) {}
  const std::filesystem::path& path() const noexcept { return path_; }

private:
  std::filesystem::path path_;
};

namespace detail {
/// errno as text, captured right after the failing call.
/// (std::error_code::message rather than strerror, which is not thread-safe.)
inline std::string errno_text(int err) { return err != 0 ? std::error_code(err, std::generic_category()).message() : "unknown error"; }
}  // namespace detail

}  // namespace demps::io
