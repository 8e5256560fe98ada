#include "collision_mrt.h"
#include "make_sweeps_psm_impl.h"

namespace lbm::kernel {
Sweeps make_sweeps_psm_mrt(const FluidConfig& cfg, ParticleCoupling* pc) {
  return psm_sweeps_with_options<Mrt>(cfg, pc, "mrt", cfg.tau, cfg.trt_magic);
}
}  // namespace lbm::kernel
