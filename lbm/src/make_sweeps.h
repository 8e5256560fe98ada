#pragma once
// Picks the sweep instantiation that matches a scene: collision operator x forcing on/off x LES on/off.
#include "lbm/config.h"
#include "sweep_aa.h"

namespace lbm::kernel {
Sweeps make_sweeps(const FluidConfig& cfg);
}
