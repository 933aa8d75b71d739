#pragma once
// The fluid's projection statistics (mps/pressure_projection_stats.hpp) as summary.json metrics, shared by the MPS
// examples (mps_case.hpp) and the coupled ones (coupled_case.hpp): the PPE source and the pressure and
// stabilisation kicks, step means and per second. Runs at several time steps compared through them show
// whether the corrections shrink with dt (docs/theory/mps.md, "The HS projection is not idempotent").
#include <demps/io/summary.hpp>
#include <demps/mps/pressure_projection_stats.hpp>

namespace demps::examples {

inline void add_pressure_projection_metrics(io::RunSummary& s, const mps::PressureProjectionStats& p) {
  s.metric("ppe_source_rms", p.source_rms_mean())
      .metric("pressure_kick_rms", p.kick_rms_mean())
      .metric("pressure_kick_power", p.kick_power())
      .metric("ds_kick_rms", p.ds_rms_mean())
      .metric("ds_kick_power", p.ds_power());
}

}  // namespace demps::examples
