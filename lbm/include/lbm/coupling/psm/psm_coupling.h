#pragma once
// Particles seen by the fluid through partially saturated cells (PSM; Noble & Torczynski 1998, Int. J. Mod. Phys.
// C 9, 1189). A cell covered by solid fraction eps relaxes towards the local solid velocity with the weight
// B(eps, tau); the momentum the solid operator puts into the fluid is the hydrodynamic force on the particle.
//
// Coordinates are lattice units in the GLOBAL lattice: global cell (i, j, k) spans [i, i+1) x [j, j+1) x [k, k+1),
// its centre at (i + 1/2, j + 1/2, k + 1/2). No periodic wrapping is done here: the caller passes every image of a
// particle that may overlap this rank's cells (the LIGGGHTS coupling passes owned and ghost atoms, whose ghost
// images already sit beyond the periodic faces).
//
// Use: PsmCoupling pc(options); solver.set_coupling(&pc); then before each solver.step() update pc.particles()
// (positions, velocities) and after it read pc.force(n), pc.torque(n): the hydrodynamic force and torque of that
// step on particle n, in lattice units (Units::force_to_si, torque_to_si convert them).
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "lbm/core/grid.h"
#include "lbm/coupling/particle_coupling.h"

namespace lbm {

class SphereCellCache;  // lbm/src/coupling/psm/sphere_cell_cache.h
struct TemplateImages;  // lbm/src/coupling/template_images.h

// Weighting B of the solid operator in a cell of solid fraction eps (Noble & Torczynski 1998; the first two forms
// compared by Rettinger & Ruede 2017, Comput. Fluids 154, sec. 2.3, and Owen, Leonardi & Feng 2011, IJNME 87;
// psm_weight in lbm/coupling/psm/psm_weighting.h):
//   B1   = eps
//   B2   = eps (tau - 1/2) / ((1 - eps) + (tau - 1/2))
//   B3   = x / (1 + x),  x = kB3 (tau - 1/2) eps / (1 - eps), for BounceBack: a cell of weight B lets through the
//          flux (1 - B) F / (2 B) of the body force F acting on it, and with B / (1 - B) proportional to
//          tau - 1/2 = 3 nu that is proportional to F / nu, as in the fluid: the bed's permeability does not
//          depend on tau (kB3 = 2.5, psm_weighting.h; docs/validation_findings.md)
//   Step = 1 where eps >= 1/2, else 0: with BounceBack the cell-centre staircase of method mem
enum class PsmWeighting { B1, B2, B3, Step };

// Solid collision operator Omega^s_i (the first two are variants of Rettinger & Ruede 2017, sec. 2.3):
//   Noble:         f_inv(i) - f_i + feq_i(rho, u_s) - feq_inv(i)(rho, u)   (Noble & Torczynski 1998; the thesis'
//                  eq 3-59 misprints the first term as f_i)
//   Superposition: feq_i(rho, u_s) - f_i + (1 - omega)(f_i - feq_i(rho, u)) (Holdych 2003, used by Owen et al. 2011)
//   BounceBack:    f_inv(i) - f_i + 6 w_i rho c_i.u_s: with B = 1 the cell reverses what arrives (full-way
//                  bounce-back with the wall velocity), in steady flow the halfway bounce-back wall of method mem
//                  on every link to the fluid, which TRT keeps where it is at any tau; with 0 < B < 1 a partial
//                  bounce-back ("grey" cell)
// Noble and Superposition put the momentum rho (u_s - u) into the fluid, BounceBack 2 (rho u_s - j); all conserve
// mass. Noble relaxes the cell to u_s with the weight B but its fully covered cells pass on the momentum of the
// fluid that streams into them (their wall slips by a tau-dependent amount): with B2 a packed bed is 2.1-3.2x too
// permeable at d = 8, tau 0.6-1.0; BounceBack with B3 +11 ... +23 % (docs/validation_findings.md).
enum class PsmSolidOperator { Noble, Superposition, BounceBack };

struct PsmOptions {
  PsmWeighting weighting = PsmWeighting::B2;
  PsmSolidOperator solid_operator = PsmSolidOperator::Noble;
  // Solid fraction of a cell cut by a sphere surface: sampled at subcells^3 points (>= 1), or, with 0, the
  // closed-form estimate eps = clamp(r + 1/2 - |x_cell - x_p|, 0, 1) (exact for a plane through the cell centre
  // normal to an axis; cheap, noisier forces). Voxel templates likewise: clamp(1/2 - s, 0, 1), s the cell
  // centre's signed distance from the template's surface (lbm/geometry/template_shape.h).
  int subcells = 8;
};

// A cell covered by particles: at most kMaxParticlesPerCell of them (the largest fractions are kept). What the
// sweep reads of it; the fractions the weights came from are kept beside it (PsmCoupling::cover_eps_), so that the
// sweep loads 80 bytes per covered cell instead of 112.
inline constexpr int kMaxParticlesPerCell = 4;
using CellFractions = std::array<double, kMaxParticlesPerCell>;  // solid fraction of each particle (total <= 1)
struct CellCoverage {
  std::array<double, 3> centre{};                 // global cell centre [cells]
  int count = 0;
  std::array<int, kMaxParticlesPerCell> particle{};  // indices into the particle list
  std::array<double, kMaxParticlesPerCell> B{};      // weight of each: B(eps_total, tau) * eps_n / eps_total
};

// What the PSM sweep (lbm/src/coupling/psm/collision_psm.h) reads and writes: the mapping of the step and the
// output of its forces, as plain pointers that PsmCoupling refreshes at each mapping.
struct PsmView {
  const std::int32_t* slot = nullptr;   // per padded cell: index into coverage, or -1 when no particle covers it
  const CellCoverage* coverage = nullptr;
  const Particle* particles = nullptr;  // centre, velocity and angular velocity of each particle
  double* force_torque = nullptr;       // 6 per particle (fx fy fz tx ty tz), summed over the cells by the sweep
};

class PsmCoupling : public ParticleCoupling {
 public:
  explicit PsmCoupling(const PsmOptions& options = {});
  ~PsmCoupling() override;
  const PsmOptions& options() const { return options_; }

  std::vector<double> solid_fraction(const LocalGrid& grid) const override;
  std::vector<double> solid_moments(const LocalGrid& grid) const override;
  std::size_t covered_cells() const override { return cover_.size(); }

  // Maps the particles to the interior cells of grid (coverage, B) and zeroes the forces: what the solver does
  // before each sweep (before_sweep). A free sphere's cells are kept from the last mapping and sampled again only
  // where its move can change a fraction (lbm/src/coupling/psm/sphere_cell_cache.h); when no fraction changed
  // the coverage of the last mapping is kept whole. Either way the coverage is the same as mapped afresh, bit for
  // bit.
  void map(const LocalGrid& grid, double tau);

  // The voxel templates that Particle::shape refers to (lbm/geometry/template_shape.h). They are sampled at
  // options().subcells^3 points per cut cell, or with subcells 0 read from their signed distance fields (built
  // here when missing).
  void set_templates(std::vector<TemplateShape> shapes);

  // The solver's hooks: the PSM instantiation of the scene's fluid sweeps, reading view_; the mapping before each
  // sweep; nothing after it; no cell made solid.
  kernel::Sweeps make_sweeps(const FluidConfig& cfg) override;
  void before_sweep(const CouplingStep& step) override { map(step.grid, step.config.tau); }
  void after_sweep(const CouplingStep&) override {}
  const std::int32_t* solid_cells() const override { return nullptr; }

 private:
  PsmOptions options_;
  PsmView view_;  // handed to the sweeps by make_sweeps, refreshed by map
  std::vector<std::int32_t> slot_;
  std::vector<CellCoverage> cover_;
  std::vector<CellFractions> cover_eps_;     // the fractions of each entry of cover_
  std::vector<std::int32_t> covered_index_;  // padded index of each cell in cover_
  std::size_t covered_ = 0;                  // entries of cover_ entered so far while mapping
  std::size_t mapped_cells_ = 0;  // padded size of the grid slot_ was built for
  std::unique_ptr<SphereCellCache> sphere_cells_;
  // What cover_ was built from at the last mapping, besides the free spheres' cells.
  double mapped_tau_ = 0;
  std::size_t mapped_particles_ = 0;
  bool mapped_bodies_ = true;  // bodies or templates (mapped afresh each time); true before the first mapping
  std::vector<TemplateShape> shapes_;

  // Enters fraction eps of particle n in global cell (gx, gy, gz) of the grid being mapped.
  void add_coverage(const LocalGrid& grid, int gx, int gy, int gz, int n, double eps);
  // The particles with body >= 0, as unions per body (lbm/src/coupling/psm/body_coverage.cpp).
  void map_bodies(const LocalGrid& grid);
  // The particles with shape >= 0, as posed voxel templates per body image
  // (lbm/src/coupling/psm/template_coverage.cpp).
  void map_templates(const LocalGrid& grid);
  // Enters the cells of image m of images (lbm/src/coupling/template_images.h; its spheres all have this
  // shape and pose) with fraction(cell centre).
  template <class Fraction>
  void cover_image(const LocalGrid& grid, const TemplateShape& shape, const ShapePose& pose,
                   const TemplateImages& images, std::size_t m, Fraction fraction);
};

}  // namespace lbm
