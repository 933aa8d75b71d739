#pragma once
// The last thing every example does: write <out dir>/summary.json and print the timing breakdown.
#include "demps/io/summary.hpp"
#include "demps/io/timing_report.hpp"

#include <cstdio>
#include <filesystem>

namespace demps::io {

/// Writes dir/summary.json (atomically) and prints the closing timing block to stream. Returns the path.
inline std::filesystem::path finish_run(const RunSummary& summary, const std::filesystem::path& dir,
                                        std::FILE* stream = stdout) {
  std::filesystem::path file = dir / "summary.json";
  write_summary(file, summary);
  print_timing_breakdown({summary.time_breakdown, summary.wall_seconds, summary.particles, summary.steps, summary.threads},
                         stream);
  return file;
}

}  // namespace demps::io
