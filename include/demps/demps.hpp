#pragma once
// Umbrella header: everything demps offers.
#include "demps/core.hpp"
#include "demps/coupling.hpp"
#include "demps/dem.hpp"
#include "demps/diagnostics.hpp"
#include "demps/io.hpp"
#include "demps/kernel.hpp"
#include "demps/mps.hpp"
#include "demps/neighbor.hpp"
#include "demps/scene.hpp"
#include "demps/solver.hpp"
#include "demps/version.hpp"
