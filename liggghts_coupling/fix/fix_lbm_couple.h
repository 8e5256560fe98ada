/* ----------------------------------------------------------------------
   fix lbm_couple: resolved coupling of LIGGGHTS particles to a D3Q19
   lattice-Boltzmann fluid filling the simulation box.
   Syntax, units and defaults: liggghts_coupling/README.md.
   Registered at run time by the liggghts-lbm driver
   (driver/style_registration.h).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS

FixStyle(lbm_couple,FixLbmCouple)

#else

#ifndef LMP_FIX_LBM_COUPLE_H
#define LMP_FIX_LBM_COUPLE_H

#include <string>

#include "fix.h"

namespace LAMMPS_NS {

class FixLbmCouple : public Fix {
 public:
  FixLbmCouple(class LAMMPS *, int, char **);
  ~FixLbmCouple() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void setup_pre_exchange() override;
  void post_force(int) override;
  void post_run() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double compute_vector(int) override;
  double extend_cut_ghost() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  int pack_comm(int, int *, double *, int, int *) override;
  void unpack_comm(int, int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  double memory_usage() override;

 private:
  // The configuration, what was derived from LIGGGHTS' state, and the parts: the fluid with its particle
  // coupling (core/coupled_fluid.h), the atoms' side of it (fix/atom_bridge.h), the voxel-template poses
  // (fix/template_poses.h), the lubrication loads (fix/lubrication_pairs.h), the diagnostics and the timers.
  struct Impl;
  Impl *impl_;

  void create_fluid();
  void continue_fluid();
  void check_restart();
  void couple();
  void gather_particles();
  void lbm_step();
  void print_summary();
  void particle_sizes(double &d_min, double &d_max) const;  // [m]; 0 when there is none
  void print(const std::string &text) const;  // on rank 0: to the screen and the log file
  double ghost_cut_needed();
  void fail(const char *file, int line, const char *message);
  template <class Action> void or_fail(Action &&action);
};

}  // namespace LAMMPS_NS

#endif
#endif

/* ERROR/WARNING messages:

Every message is printed as "ERROR: Fix lbm_couple (id ID): <message>". The parser's messages
(bad value, missing value, unknown keyword, missing required keyword, duplicates) name the keyword and the
valid range: see core/coupling_config.cpp and the README. The messages about LIGGGHTS' state:

E: keyword 'shape': template needs fix multisphere: the voxel template is the shape of multisphere bodies

Add fix particletemplate/multisphere bodies and fix multisphere, or use shape union.

E: keyword 'shape': ... (clump file, voxel file, body/atom mismatch)

The message names the file or the body and what was expected; see README.md, keyword shape.

E: needs 'newton off': granular pair styles require it, and the fix sums its ghost-atom deposits itself (reverse_comm_fix); put 'newton off' before the box is created

Use `newton off` in the input script.

E: needs a 3d simulation

Remove `dimension 2`: the lattice is D3Q19.

E: needs an orthogonal box, not a triclinic one

Create the box from a block region without tilt.

E: needs atom_style granular or sphere (per-atom radius, omega and torque)

Use `atom_style granular` (or `sphere`).

E: needs ghost atom velocities for the fluid to see particles of neighbour ranks: add 'communicate single vel yes'

Add that line to the input script before the run.

E: restart: the fluid checkpoint 'FILE' was written with other settings: ...

The fluid continues from a restart file only on the same lattice (dx, box), with the same tau, collision, les
and method; give the fix another ID to start the fluid from rest instead.

E: restart: the fluid checkpoint 'FILE' is missing / cannot be read / holds LBM step ...

The checkpoint is written beside the restart file (its name + .lbm.h5); keep the two together.

E: must be defined before fix multisphere (ID), or the bodies miss the hydrodynamic force for half a step

Move the lbm_couple fix line above the multisphere fix.

E: LIGGGHTS boundary 'm' on face zhi shrink-wraps the box around the particles, but the lattice cannot follow a moving box: use 'f' (wall) or 'p' (periodic) along z in the boundary command

Use `boundary` styles p or f only.

E: face xlo has bc 'wall' but LIGGGHTS is periodic along x (boundary p): drop the bc, or use 'f' along x in the boundary command

Lattice and LIGGGHTS periodicity must agree.

E: 'bc y periodic' needs LIGGGHTS to be periodic along y, but the boundary command gives 'f f': use 'p' along y in the boundary command, or drop the bc (walls)

Lattice and LIGGGHTS periodicity must agree.

E: box length along x (L m) is not an integer multiple of dx (dx m): ...; use dx ... or ..., or a box length along x of ... or ... m

Change dx or the box to one of the suggested values.

E: dt_LB = ... must equal every * dt_DEM = ... (to 1e-09 relative): use tau ..., or every N with tau ..., or 'timestep ...' in the input script

Any of the suggested changes makes the LBM step an integer multiple (or fraction, with substeps) of the DEM step.

E: the processor grid gives P ranks along z for N lattice cells: the rank at position k would get no cell (...)

Use fewer processors along that axis or a smaller dx.

E: ghost cut-off C m is below the R m the coupling needs (largest radius + 1.5 dx)

Should not happen (the fix extends the cut-off itself); use 'communicate single cutoff R' as a workaround.

E: the bed's buoyant weight W N over the cross-section A m^2 needs P Pa, X in lattice units: the density below it rises by Y %, above the limit 0.1 (...); use tau <= T or dt <= D s (same nu and dx), or a wider box

The group's weight, less its buoyancy, is carried by the fluid as a pressure the lattice cannot hold (see README.md, output section). Use one of the suggested values.

E: keyword 'profile': cannot create the file 'FILE'

Check the path and its permissions.

W: ... the bed's buoyant weight ... in lattice units ..., above 0.01 (the column becomes compressible); use tau <= ...

As the error above, for a density rise between 3 % and 30 %.

W: the smallest particle diameter ... is ... cells, below 6 cells per diameter: ...

Use the suggested dx.

W: Mach number ... of u_max ... is above 0.1: ...

Use a smaller tau or dt.

*/
