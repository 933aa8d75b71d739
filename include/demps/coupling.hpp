#pragma once
// The DEM-MPS coupling module: overlap geometry, the projection of grains onto fluid particles, the coupling
// schemes (NoCoupling, VolumeFraction) and the settling-velocity reference.
#include "demps/coupling/grain_bins.hpp"
#include "demps/coupling/no_coupling.hpp"
#include "demps/coupling/overlap.hpp"
#include "demps/coupling/projection.hpp"
#include "demps/coupling/scheme_concept.hpp"
#include "demps/coupling/settling_velocity.hpp"
#include "demps/coupling/volume_fraction.hpp"
