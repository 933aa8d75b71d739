#pragma once
// Diagnostics of a sheetflow run: vertical bins, exact slab volumes (true concentration), side-view counting
// (eq. 24), grain and fluid profiles (Figs. 5-13, eqs. 25-26), the cross-section mean velocity and a
// steady-state test (Fig. 2), the bed concentration. See docs/theory/diagnostics.md.
#include "demps/diagnostics/bed_concentration.hpp"
#include "demps/diagnostics/cross_section.hpp"
#include "demps/diagnostics/fluid_profile.hpp"
#include "demps/diagnostics/grain_profile.hpp"
#include "demps/diagnostics/side_view.hpp"
#include "demps/diagnostics/slab_volume.hpp"
#include "demps/diagnostics/steady_state.hpp"
#include "demps/diagnostics/vertical_bins.hpp"
