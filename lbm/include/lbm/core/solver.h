#pragma once
// The fluid solver: one rank's block of a D3Q19 lattice, stepped with the AA pattern, with halo exchange,
// boundary links and stability diagnostics. Lattice units throughout (see units.h for SI).
//
// A step is: sweep (collide + stream), exchange halos, apply boundary links. After an odd number of steps the
// populations sit in the "swapped" AA state; every public query below accounts for that.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "lbm/core/aligned_vector.h"
#include "lbm/core/config.h"
#include "lbm/core/error.h"
#include "lbm/core/grid.h"
#include "lbm/parallel/decomposition.h"

namespace lbm {

class ParticleCoupling;  // lbm/coupling/particle_coupling.h

// A run stopped because the fluid blew up: where, when and the likely cause are in what().
struct InstabilityError : Error {
  InstabilityError(const std::string& msg, long step, Int3 cell) : Error(msg), step(step), cell(cell) {}
  long step;
  Int3 cell;  // global cell index
};

struct Diagnostics {
  double mass = 0;                  // sum of rho over fluid cells
  std::array<double, 3> momentum{};  // sum of rho u over fluid cells (u including the half-force shift)
  double max_speed = 0;             // max |u|
  double max_mach = 0;              // max |u| / c_s
  long fluid_cells = 0;
  bool finite = true;               // no NaN/Inf anywhere
  Int3 worst_cell{};                // global index of the first non-finite cell, else of the fastest cell
};

class Solver {
 public:
  // comm: all ranks of the lattice; dec.rank_of maps grid positions to ranks of comm.
  Solver(MPI_Comm comm, const Decomposition& dec, const FluidConfig& cfg);
  ~Solver();
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  // Solid cells (global indices; called for ghost cells too, with periodic wrap). Rebuilds the boundary links.
  void set_solid(const std::function<bool(int gx, int gy, int gz)>& is_solid);
  // Equilibrium populations from density and velocity per cell (global indices). Resets the step counter.
  void initialise(const std::function<void(int gx, int gy, int gz, double& rho, std::array<double, 3>& u)>& field);
  void initialise_uniform(double rho, const std::array<double, 3>& u);

  void step();
  void run(long steps);
  long time() const { return time_; }

  const LocalGrid& grid() const { return grid_; }
  const Decomposition& decomposition() const { return dec_; }
  const FluidConfig& config() const { return cfg_; }
  Int3 position() const { return pos_; }
  int rank() const { return rank_; }
  const std::string& sweep_name() const;

  // A solid voxel, a ghost cell outside a non-periodic face, or a cell the coupling makes solid (a cell inside a
  // momentum-exchange particle).
  bool is_solid(int x, int y, int z) const;
  // Density and velocity of a local interior cell (velocity includes the Guo half-force shift).
  void moments(int x, int y, int z, double& rho, std::array<double, 3>& u) const;
  // Dense interior fields, x fastest: rho (1 value per cell) and u (3 per cell); solid cells get rho 1, u 0.
  void macroscopic(std::vector<double>& rho, std::vector<double>& u) const;
  // Dense interior mask, x fastest: 1 in the static solid cells and in those the coupling makes solid (MEM's
  // particle cells at its last mapping), else 0.
  std::vector<std::uint8_t> solid_mask() const;

  // Collective over the communicator.
  Diagnostics diagnostics() const;
  // Collective: throws InstabilityError (same message on every rank) on NaN/Inf or Mach above the limit,
  // else returns the diagnostics it computed.
  Diagnostics check_stability() const;
  // The diagnostics of the last check made by step() (every config().diagnostics_every steps).
  const Diagnostics& last_diagnostics() const { return last_diagnostics_; }

  // Raw state, for checkpoints: population i of padded cell k at populations()[i*grid().stride() + k], in the
  // stored form of config().precision: populations() with double (f_i), populations_float() with float (f_i - w_i,
  // lbm/src/core/population_storage.h). Each throws lbm::Error in the other precision.
  double* populations();
  const double* populations() const;
  float* populations_float();
  const float* populations_float() const;
  int parity() const { return static_cast<int>(time_ & 1); }
  // After populations() were overwritten (restart): set the step counter and re-establish ghost/boundary data.
  void restore(long time);

  // ---- Particle coupling (lbm/coupling/particle_coupling.h) ----
  // Attaches the particles' coupling, partially saturated cells (PsmCoupling) or momentum exchange (MemCoupling),
  // replacing any attached before; nullptr detaches it. The sweeps become the coupling's (the PSM instantiation of
  // the same fluid operator; plain for MEM), and each step() calls its hooks around the sweep: the mapping of the
  // particles before it, the coupling's part of the step after it, so that the step's hydrodynamic forces are left
  // in c. Without a coupling the plain sweeps run, unchanged. c must outlive the attachment.
  void set_coupling(ParticleCoupling* c);
  ParticleCoupling* coupling() const { return coupling_; }

  // ---- Force on the solid voxels (momentum exchange) ----
  // Collective over the communicator: the force of the fluid on all Solid voxels (set_solid; not the domain
  // faces) during the last step, summed over ranks, lattice units (momentum per step). Zero before the first step.
  // In a steady flow driven by a body force F with no other walls it equals F times the fluid cells exactly.
  std::array<double, 3> solid_force() const;

 private:
  struct Impl;
  void rebuild_links();
  MPI_Comm comm_;
  Decomposition dec_;
  FluidConfig cfg_;
  LocalGrid grid_;
  Int3 pos_{};
  int rank_ = 0;
  long time_ = 0;
  // Population i of padded cell k at f_[i * stride + k], in the precision of cfg_ (the other alternative is never
  // held); the typed code is chosen once per call by std::visit.
  std::variant<AlignedVector<double>, AlignedVector<float>> f_;
  std::vector<std::uint8_t> solid_;  // padded layout
  std::unique_ptr<Impl> impl_;
  ParticleCoupling* coupling_ = nullptr;  // set_coupling()
  Diagnostics last_diagnostics_;
};

}  // namespace lbm
