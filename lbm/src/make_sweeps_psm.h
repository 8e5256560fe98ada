#pragma once
// The PSM sweeps (collision_psm.h around the scene's fluid operator), chosen once when a ParticleCoupling is
// attached to the solver (Solver::set_particles). Scenes without particles never run these.
#include "lbm/config.h"
#include "lbm/particles.h"
#include "sweep_aa.h"

namespace lbm::kernel {
Sweeps make_sweeps_psm(const FluidConfig& cfg, ParticleCoupling* pc);
}
