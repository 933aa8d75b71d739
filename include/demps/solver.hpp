#pragma once
// Solver composition: Coupled<Fluid, Grains, Scheme>.
#include "demps/solver/coupled.hpp"
