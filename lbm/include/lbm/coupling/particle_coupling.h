#pragma once
// A particle coupling: how particles are seen by the fluid, attached to the solver with Solver::set_coupling. Two
// methods implement it, partially saturated cells (lbm/coupling/psm/psm_coupling.h) and momentum exchange with
// moving bounce-back (lbm/coupling/mem/mem_coupling.h). Towards a caller they share the particle list of the next
// step, the force and torque of the last step, and a few figures for output and profiling; towards the solver, the
// hooks it calls once per step around its sweep (below), so the solver never asks which method it was given.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "lbm/core/config.h"
#include "lbm/core/grid.h"
#include "lbm/geometry/template_shape.h"

namespace lbm {

namespace kernel {
struct Sweeps;  // the pair of sweeps of a run (lbm/src/kernels/sweep_aa.h)
}

struct Particle {
  std::array<double, 3> x{};      // centre [cells]
  std::array<double, 3> v{};      // velocity [cells/step]
  std::array<double, 3> omega{};  // angular velocity [1/step]
  double radius = 0;              // [cells]
  long id = 0;                    // the caller's tag; among the spheres of one body it breaks ties (below)
  // Rigid body the sphere is part of, or -1 for a free sphere. The fluid sees the UNION of a body's spheres: a cell's
  // fraction from the body is that of its sample points inside any of them (overlaps counted once), and the cell goes
  // whole to one of them (the one whose surface is farthest out from the cell centre, r - |c - x|; equal: the smaller
  // id), its solid velocity v + omega x (c - x) and its force and torque about x taken with that sphere. For a rigid
  // body (v, omega of each sphere = the body's rigid motion) that is the rigid velocity, and the sums over the
  // spheres of F and of (x - x_cm) x F + T give the body's force and torque about x_cm. (PSM:
  // lbm/src/coupling/psm/body_coverage.cpp. MEM needs no union: a cell is solid when its centre is inside any
  // sphere.)
  long body = -1;
  // Voxel template the body is seen as instead of its union (index into the coupling's set_templates), or -1, and
  // its pose (lbm/geometry/template_shape.h): the same for all spheres of one image of the body, so spheres with the
  // same body and the same pose.x are one image. The cells the posed template covers go to the nearest of the body's
  // spheres in the list (equal: the smaller id), with its rigid velocity and torque arm as above
  // (lbm/src/coupling/psm/template_coverage.cpp, lbm/src/coupling/mem/mem_templates.cpp).
  int shape = -1;
  ShapePose pose{};
};

// What a coupling sees of the solver around the sweep of one step (Solver::step hands it to the hooks below).
struct CouplingStep {
  const LocalGrid& grid;
  const FluidConfig& config;
  const std::uint8_t* wall;  // per padded cell: != 0 a solid voxel or a ghost cell outside a non-periodic face
  double* f;                 // populations: population i of padded cell k at f[i * grid.stride() + k]; nullptr
                             // with precision float (the PSM reads none, MEM refuses float)
  bool odd;                  // the odd sweep of the AA pair runs (before it the populations are in the swapped state)
  // Before an odd sweep: the forward halo exchange and the boundary-link fill again (both idempotent), for
  // populations a hook changed in the cells the odd sweep pulls from.
  const std::function<void()>& refresh_ghosts;
};

class ParticleCoupling {
 public:
  virtual ~ParticleCoupling() = default;

  // The particles of the next step; change them freely between steps.
  std::vector<Particle>& particles() { return particles_; }
  const std::vector<Particle>& particles() const { return particles_; }

  // Hydrodynamic force [lattice] and torque about the centre [lattice] of the last step on particle n.
  std::array<double, 3> force(std::size_t n) const { return {ft_[6 * n], ft_[6 * n + 1], ft_[6 * n + 2]}; }
  std::array<double, 3> torque(std::size_t n) const { return {ft_[6 * n + 3], ft_[6 * n + 4], ft_[6 * n + 5]}; }
  double* force_torque() { return ft_.data(); }  // 6 per particle: fx fy fz tx ty tz
  const double* force_torque() const { return ft_.data(); }

  // Solid fraction of each interior cell of grid at the last mapping, dense order (LocalGrid::interior_index).
  virtual std::vector<double> solid_fraction(const LocalGrid& grid) const = 0;
  // Per particle n, 4 numbers from the interior cells of grid at the last mapping: the solid volume the particle
  // stands for, V_n = sum of its fractions eps [cells^3], and its first moment about the centre,
  // M_n = sum eps (c - x_n) [cells^4]. A body's buoyancy is -rho g V and its moment -rho M x g, summed over its
  // spheres and ranks: the volume and centroid of the body as the fluid sees it.
  virtual std::vector<double> solid_moments(const LocalGrid& grid) const = 0;
  // Wall time spent mapping particles to cells since construction [s] and the cells covered at the last
  // mapping, for profiling.
  double map_seconds() const { return map_seconds_; }
  virtual std::size_t covered_cells() const = 0;

  // ---- the solver's hooks (implemented inside the library) ----
  // The sweeps to run while this coupling is attached, chosen once by Solver::set_coupling.
  virtual kernel::Sweeps make_sweeps(const FluidConfig& cfg) = 0;
  // Before each sweep: maps the particles of this step to the cells and zeroes their force and torque.
  virtual void before_sweep(const CouplingStep& step) = 0;
  // After each sweep and the solver's halo exchange and boundary links.
  virtual void after_sweep(const CouplingStep& step) = 0;
  // Per padded cell at the last mapping: >= 0 where a particle makes the cell solid (the fluid solver then treats
  // it as such in its diagnostics and fields), < 0 elsewhere; nullptr when no cell is made solid.
  virtual const std::int32_t* solid_cells() const = 0;

 protected:
  std::vector<Particle> particles_;
  std::vector<double> ft_;
  double map_seconds_ = 0;
};

}  // namespace lbm
