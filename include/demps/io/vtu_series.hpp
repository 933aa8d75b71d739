#pragma once
// The usual way a run writes particles: <dir>/<name>_000000.vtu, <dir>/<name>_000001.vtu, ... and
// <dir>/<name>.pvd listing them with their times. Open the .pvd in ParaView.
#include "demps/core/errors.hpp"
#include "demps/io/io_error.hpp"
#include "demps/io/pvd_writer.hpp"
#include "demps/io/vtu_writer.hpp"

#include <filesystem>
#include <string>
#include <system_error>
#include <utility>

namespace demps::io {

class VtuSeries {
public:
  /// Creates dir (and parents) if needed. name must be a plain file stem (no '/').
  VtuSeries(std::filesystem::path dir, std::string name, Durability durability = Durability::process_crash)
      : dir_(std::move(dir)), name_(std::move(name)), durability_(durability),
        pvd_(dir_ / fmt::format("{}.pvd", name_), durability) {
    if (name_.empty() || name_.find_first_of("/\\") != std::string::npos || !xml_printable(name_))
      throw InvalidParameter("vtu series name", fmt::format("'{}'", name_), "a non-empty file stem without '/'");
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec) throw IoError(dir_, fmt::format("cannot create directory: {}", ec.message()));
  }

  /// Write frame as the next file of the series at simulated time t and list it in the .pvd.
  /// Returns the path of the .vtu written.
  template <int D, Scalar T>
  std::filesystem::path write(const VtuFrame<D, T>& frame, double t) {
    VtuFrame<D, T> stamped = frame;  // copies views only
    stamped.set_time(t);
    std::filesystem::path file = dir_ / fmt::format("{}_{:06d}.vtu", name_, pvd_.entries().size());
    stamped.write(file, durability_);
    pvd_.add(t, file);
    return file;
  }

  /// After a restart at time t: keep the frames listed at or before t, number the next one after them.
  void resume_before(double t) { pvd_.resume_before(t); }

  std::size_t frames() const noexcept { return pvd_.entries().size(); }
  const PvdWriter& collection() const noexcept { return pvd_; }
  const std::filesystem::path& directory() const noexcept { return dir_; }

private:
  std::filesystem::path dir_;
  std::string name_;
  Durability durability_;
  PvdWriter pvd_;
};

}  // namespace demps::io
