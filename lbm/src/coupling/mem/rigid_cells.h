#pragma once
// Small helpers of the momentum exchange's mapping (mem_coupling.cpp, mem_templates.cpp).
#include <array>

#include "lbm/core/grid.h"
#include "lbm/coupling/particle_coupling.h"

namespace lbm::mem {

// Rigid-body velocity v + omega x r.
inline std::array<double, 3> rigid_velocity(const Particle& p, const std::array<double, 3>& r) {
  return {p.v[0] + p.omega[1] * r[2] - p.omega[2] * r[1], p.v[1] + p.omega[2] * r[0] - p.omega[0] * r[2],
          p.v[2] + p.omega[0] * r[1] - p.omega[1] * r[0]};
}

// Whether local cell c lies in the grid's interior (not in its ghost layer).
inline bool interior(const LocalGrid& g, const Int3& c) {
  return c[0] >= 0 && c[1] >= 0 && c[2] >= 0 && c[0] < g.size[0] && c[1] < g.size[1] && c[2] < g.size[2];
}

}  // namespace lbm::mem
