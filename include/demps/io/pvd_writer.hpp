#pragma once
// A ParaView collection (.pvd): the time series of a run as a list of (time, .vtu file) entries. Every
// add() rewrites the whole .pvd atomically, so it is always a complete, valid file that names only frames
// already written; open it in ParaView while the run is going and press "reload" to see new frames.
#include "demps/core/errors.hpp"
#include "demps/io/atomic_file.hpp"
#include "demps/io/xml_escape.hpp"

#include <bit>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace demps::io {

class PvdWriter {
public:
  struct Entry {
    double time;
    std::string file;  ///< relative to the .pvd's directory when possible, '/' separated
  };

  explicit PvdWriter(std::filesystem::path path, Durability durability = Durability::process_crash)
      : path_(std::move(path)), durability_(durability) {}

  const std::filesystem::path& path() const noexcept { return path_; }
  const std::vector<Entry>& entries() const noexcept { return entries_; }

  /// Append a frame (written already, at the path given, absolute or relative to the working directory)
  /// and rewrite the .pvd.
  void add(double time, const std::filesystem::path& dataset) {
    check::finite("pvd time", time);
    entries_.push_back({time, relative_to_collection(dataset)});
    write();
  }

  /// Continue a collection after a restart at time t: the frames this .pvd (if it exists) lists at or
  /// before t are kept, later ones (written after the checkpoint by the run that stopped) are dropped, and
  /// the .pvd is rewritten. Reads only what write() writes.
  void resume_before(double t) {
    entries_.clear();
    std::FILE* f = std::fopen(path_.c_str(), "rb");
    if (!f) return;
    std::string text;
    char buf[4096];
    std::size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
    std::fclose(f);
    const std::string key_t = "timestep=\"", key_f = "file=\"";
    for (std::size_t at = text.find("<DataSet "); at != std::string::npos; at = text.find("<DataSet ", at + 1)) {
      const std::size_t end = text.find("/>", at), pt = text.find(key_t, at), pf = text.find(key_f, at);
      if (end == std::string::npos || pt > end || pf > end) break;
      const double time = std::strtod(text.c_str() + pt + key_t.size(), nullptr);
      const std::size_t fb = pf + key_f.size(), fe = text.find('"', fb);
      if (!(time <= t) || fe > end) break;  // frames are in time order: the rest is after the restart
      entries_.push_back({time, xml_unescape(text.substr(fb, fe - fb))});
    }
    write();
  }

  /// Rewrite the .pvd from entries() (atomically).
  void write() const {
    std::string xml;
    auto out = std::back_inserter(xml);
    fmt::format_to(out,
                   "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"{}\">\n"
                   "<Collection>\n",
                   std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian");
    // fmt's "{}" is the shortest text that reads back to the same double, so times round-trip exactly.
    for (const auto& e : entries_)
      fmt::format_to(out, "<DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", e.time, xml_escape(e.file));
    xml += "</Collection>\n</VTKFile>\n";
    write_file_atomically(path_, xml, durability_);
  }

private:
  static std::string xml_unescape(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s[i] != '&') {
        out += s[i];
        continue;
      }
      bool matched = false;
      for (const auto& [ent, ch] : {std::pair{"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}})
        if (s.compare(i, std::char_traits<char>::length(ent), ent) == 0) {
          out += ch;
          i += std::char_traits<char>::length(ent) - 1;
          matched = true;
          break;
        }
      if (!matched) out += s[i];
    }
    return out;
  }

  std::string relative_to_collection(const std::filesystem::path& dataset) const {
    namespace fs = std::filesystem;
    const fs::path base = fs::absolute(path_).lexically_normal().parent_path();
    const fs::path target = fs::absolute(dataset).lexically_normal();
    const fs::path rel = target.lexically_relative(base);
    return (rel.empty() ? target : rel).generic_string();
  }

  std::filesystem::path path_;
  Durability durability_;
  std::vector<Entry> entries_;
};

}  // namespace demps::io
