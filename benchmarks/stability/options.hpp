#pragma once
// The flags of stability_case: which case, and the one or two numbers a row of the table varies.
#include <string>

namespace stability {

struct Options {
  std::string kind = "dem-stiffness";  ///< dem-stiffness | overlap | density | dam-break | drop | fluid-pair
  std::string name, out = "out/stability";
  std::string variant = "enhanced";  ///< fluid scheme (fluid-pair: enhanced | standard)
  std::string mode = "refuse";       ///< overlap: refuse | relax
  double k = 1e4;             ///< grain contact stiffness [N/m]
  double s = 2.65;            ///< grain specific density
  double dt_factor = 1;       ///< fluid dt as a multiple of the automatic one (courant and dt_max scaled)
  double l0 = 0;              ///< fluid particle spacing [m]; 0 = the case's default
  double end_time = 0;        ///< simulated time [s]; 0 = the case's default
  double overlap = 0.3;       ///< overlap: initial overlap of neighbours / radius
  double sep = 1e-3;          ///< fluid-pair: separation of the extra particle / l0 (0 = coincident)
  bool coincident = false;    ///< overlap: one more grain exactly at the centre of another
  bool no_pair = false;       ///< fluid-pair: the control run without the extra particle
  bool no_grain = false;      ///< density: the same tank and time step without the grain (control)
  int grains = 256;           ///< dem-stiffness: number of grains
  std::string self_test;      ///< harness check: nan | segv | hang (tests the driver and the script, not the library)
  int dim = 3;                ///< density, drop: spatial dimension (the DEM cases are 3D, the fluid-only ones 2D)
};

}  // namespace stability
