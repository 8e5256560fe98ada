#pragma once
// Instantiates the sweeps of one collision operator for every option combination (forcing x LES x precision).
// Each operator lives in its own translation unit (make_sweeps_<op>.cpp) so that they compile in parallel.
#include "kernels/sweep_aa.h"
#include "lbm/core/config.h"

namespace lbm::kernel {

// The four option combinations of Op<Force, Les, T>.
template <class T, template <class, class, class> class Op, class... Params>
Sweeps option_sweeps(const FluidConfig& cfg, const std::string& name, Params... params) {
  const auto& f = cfg.body_force;
  const bool force = f[0] != 0 || f[1] != 0 || f[2] != 0, les = cfg.smagorinsky > 0;
  const UniformForce uf{f[0], f[1], f[2]};
  const Smagorinsky smag{cfg.smagorinsky};
  const Precision p = cfg.precision;
  if (force && les) return sweeps_for(Op<UniformForce, Smagorinsky, T>{params..., uf, smag}, name + "+guo+les", p);
  if (force) return sweeps_for(Op<UniformForce, NoLes, T>{params..., uf, NoLes{}}, name + "+guo", p);
  if (les) return sweeps_for(Op<NoForce, Smagorinsky, T>{params..., NoForce{}, smag}, name + "+les", p);
  return sweeps_for(Op<NoForce, NoLes, T>{params..., NoForce{}, NoLes{}}, name, p);
}

// With the populations stored in float, an operator that can compute in float does (twice the cells per vector,
// no conversions: README, Performance: BGK, TRT); the others compute in double on the converted values (MRT).
template <template <class, class, class> class Op, class... Params>
Sweeps sweeps_with_options(const FluidConfig& cfg, const std::string& name, Params... params) {
  if constexpr (Op<NoForce, NoLes, double>::computes_in_float)
    if (cfg.precision == Precision::Float) return option_sweeps<float, Op>(cfg, name, params...);
  return option_sweeps<double, Op>(cfg, name, params...);
}

Sweeps make_sweeps_bgk(const FluidConfig& cfg);
Sweeps make_sweeps_trt(const FluidConfig& cfg);
Sweeps make_sweeps_mrt(const FluidConfig& cfg);

}  // namespace lbm::kernel
