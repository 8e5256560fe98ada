#include "make_sweeps.h"

#include "collision_mrt.h"

namespace lbm::kernel {

namespace {

template <class Force, class Les>
Sweeps with_options(const FluidConfig& cfg, const Force& force, const Les& les, const std::string& suffix) {
  switch (cfg.collision) {
    case CollisionModel::BGK: return sweeps_for(Bgk<Force, Les>{cfg.tau, force, les}, "bgk" + suffix);
    case CollisionModel::TRT: return sweeps_for(Trt<Force, Les>{cfg.tau, cfg.trt_magic, force, les}, "trt" + suffix);
    case CollisionModel::MRT: return sweeps_for(Mrt<Force, Les>{cfg.tau, cfg.trt_magic, force, les}, "mrt" + suffix);
  }
  return {};
}

template <class Force>
Sweeps with_force(const FluidConfig& cfg, const Force& force, const std::string& suffix) {
  if (cfg.smagorinsky > 0) return with_options(cfg, force, Smagorinsky{cfg.smagorinsky}, suffix + "+les");
  return with_options(cfg, force, NoLes{}, suffix);
}

}  // namespace

Sweeps make_sweeps(const FluidConfig& cfg) {
  const auto& f = cfg.body_force;
  if (f[0] != 0 || f[1] != 0 || f[2] != 0) return with_force(cfg, UniformForce{f[0], f[1], f[2]}, "+guo");
  return with_force(cfg, NoForce{}, "");
}

}  // namespace lbm::kernel
