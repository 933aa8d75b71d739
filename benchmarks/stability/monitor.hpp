#pragma once
// What every stability case shares: the energy record over time, the driver's own finiteness check (so a
// non-finite state the library did not report is caught and named "SILENT GARBAGE"), and the one result
// file (result.json) that scripts/stability_table.sh gathers into docs/results/stability.md.
#include <demps/core/errors.hpp>
#include <demps/core/types.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace stability {

/// A non-finite (or otherwise impossible) state that the library let through without an exception.
class SilentGarbage : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// One sample of the energy record [J] (2D: per metre of thickness).
struct Sample {
  double t, ke_fluid, ke_grains, energy;
};

/// The energy record of a run: every sample is kept for the extrema; the file gets at most max_rows of them
/// (evenly thinned, plus the sample of largest kinetic energy and the last one).
class EnergyRecord {
public:
  void add(double t, double ke_fluid, double ke_grains, double energy) {
    samples_.push_back({t, ke_fluid, ke_grains, energy});
  }
  bool empty() const { return samples_.empty(); }
  const std::vector<Sample>& samples() const { return samples_; }
  double ke(const Sample& s) const { return s.ke_fluid + s.ke_grains; }
  double ke_max() const {
    double m = 0;
    for (const auto& s : samples_) m = std::max(m, ke(s));
    return m;
  }
  double energy_first() const { return samples_.empty() ? 0.0 : samples_.front().energy; }
  double energy_max() const {
    double m = -std::numeric_limits<double>::infinity();
    for (const auto& s : samples_) m = std::max(m, s.energy);
    return m;
  }
  /// Time of the largest total energy.
  double energy_max_time() const {
    double m = -std::numeric_limits<double>::infinity(), t = 0;
    for (const auto& s : samples_)
      if (s.energy > m) m = s.energy, t = s.t;
    return t;
  }
  double ke_last() const { return samples_.empty() ? 0.0 : ke(samples_.back()); }

  void write(const std::filesystem::path& file, std::size_t max_rows = 600) const {
    std::FILE* f = std::fopen(file.string().c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + file.string());
    std::fprintf(f, "t,ke_fluid,ke_grains,ke,energy\n");
    const std::size_t n = samples_.size();
    const std::size_t every = n > max_rows ? (n + max_rows - 1) / max_rows : 1;
    std::size_t kmax = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (ke(samples_[i]) > ke(samples_[kmax])) kmax = i;
    for (std::size_t i = 0; i < n; ++i) {
      if (i % every != 0 && i != kmax && i + 1 != n) continue;
      const auto& s = samples_[i];
      std::fprintf(f, "%.9g,%.9g,%.9g,%.9g,%.12g\n", s.t, s.ke_fluid, s.ke_grains, ke(s), s.energy);
    }
    std::fclose(f);
  }

private:
  std::vector<Sample> samples_;
};

/// The result of one case, written as a flat JSON object.
struct Result {
  std::string name, group, dim, outcome = "unknown", diagnostic;
  std::map<std::string, double> metrics;
  std::map<std::string, std::string> info;

  Result& metric(const std::string& k, double v) {
    metrics[k] = v;
    return *this;
  }
  Result& note(const std::string& k, std::string v) {
    info[k] = std::move(v);
    return *this;
  }

  static std::string quote(const std::string& s) {
    std::string o = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') o += '\\', o += c;
      else if (c == '\n') o += "\\n";
      else if (static_cast<unsigned char>(c) < 0x20) o += ' ';
      else o += c;
    }
    return o + "\"";
  }
  static std::string number(double v) {
    if (std::isfinite(v)) return fmt::format("{:.9g}", v);
    return quote(fmt::format("{}", v));  // JSON has no nan/inf: a string says what it was
  }

  void write(const std::filesystem::path& file) const {
    std::string s = "{\n";
    s += fmt::format("  \"name\": {},\n  \"group\": {},\n  \"dim\": {},\n  \"outcome\": {},\n  \"diagnostic\": {}",
                     quote(name), quote(group), quote(dim), quote(outcome), quote(diagnostic));
    for (const auto& [k, v] : metrics) s += fmt::format(",\n  {}: {}", quote(k), number(v));
    for (const auto& [k, v] : info) s += fmt::format(",\n  {}: {}", quote(k), quote(v));
    s += "\n}\n";
    const auto tmp = file.string() + ".tmp";
    std::FILE* f = std::fopen(tmp.c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + tmp);
    std::fputs(s.c_str(), f);
    std::fclose(f);
    std::filesystem::rename(tmp, file);
  }
};

/// Throws SilentGarbage naming the first non-finite entry of v (what, index) at time t.
template <class Vecs>
void require_finite_vectors(const Vecs& v, const char* what, double t) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    bool ok;
    if constexpr (std::is_arithmetic_v<std::decay_t<decltype(v[i])>>) ok = std::isfinite(double(v[i]));
    else ok = v[i].allFinite();
    if (!ok) throw SilentGarbage(fmt::format("non-finite {} of entry {} at t = {:.6g} s", what, i, t));
  }
}

}  // namespace stability
