/* ----------------------------------------------------------------------
   Poses of multisphere bodies for `shape template` (fix lbm_couple): where
   each body's voxel template lies and how it is rotated, computed on the
   body's owner, the only rank with its centre of mass and quaternion.

   Sphere k of the clump file is the atom with tag (smallest tag of the
   body) + k: LIGGGHTS creates a body's atoms in the template's order with
   consecutive tags (checked: the fit below fails for any other order).
   LIGGGHTS' quaternion q rotates its own body frame (principal axes, not
   the clump's frame) to the lab, so the rotation C from the clump frame to
   that body frame and its offset c are fitted to the atoms' positions in
   it, y_k = R(q)^T (x_k - x_cm) (core/rigid_fit.h; minimum image), and the
   template's pose is R = R(q) C, X = x_cm + R(q) c. For clumps whose
   centres fix the rotation (3 or more, not on a line) the result does not
   depend on q; for a one-sphere or a collinear clump q carries the spin
   about the clump's axis that its centres cannot show (the starting angle
   about it is then that of LIGGGHTS' body frame). Checked on this build:
   C stays constant to 1e-15 while q turns (R(q) is body -> lab).

   Several templates: a body is seen as the template whose clump file has
   as many spheres, of the same radii in the same order, and fits its
   atoms (the smallest misfit); templates whose clumps would fit the same
   body are refused when they are loaded.

   Per atom (owned or ghost) of each owned body a row of kValues: [0] 1
   (set), [1..3] X [m] (the body's image nearest its x_cm on the owner),
   [4..7] the quaternion of R, [8] the template's index. The rows are set
   on the body's owner for its local atoms, sent from ghosts to the owned
   atoms (reverse) and from those to all their ghosts (forward), so the
   messages grow with the atoms near a rank boundary.
------------------------------------------------------------------------- */

#ifndef LMP_LBM_TEMPLATE_POSES_H
#define LMP_LBM_TEMPLATE_POSES_H

#include <vector>

#include "pointers.h"

#include "lbm/coupling/particle_coupling.h"
#include "lbm/geometry/template_shape.h"
#include "lbm/core/units.h"

#include "core/clump_file.h"
#include "core/coupling_config.h"

namespace LAMMPS_NS {
class Fix;
}

namespace liggghts_coupling {

class MultisphereBodies;

class TemplatePoses : protected LAMMPS_NS::Pointers {
 public:
  static constexpr int kValues = 9;  // per-atom row

  // owner: the fix whose forward and reverse communication moves the rows (its pack/unpack calls the ones below).
  TemplatePoses(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::Fix *owner);
  ~TemplatePoses() override;

  // Per template of c the clump file (sphere centres, where their frame lies in the voxel grid) and the voxels;
  // clumps that one body could fit are refused. Throws CouplingError.
  void load(const CouplingConfig &c);
  bool active() const { return !shapes_.empty(); }
  const std::vector<lbm::TemplateShape> &shapes() const { return shapes_; }
  // How far the farthest template reaches beyond its nearest sphere centre [m] (for the ghost cut-off).
  double reach() const { return reach_; }
  // init(): templates need fix multisphere, and must reach less than half the periodic box. Throws CouplingError.
  void check(const MultisphereBodies &bodies) const;

  // The rows of every local atom of a body, computed on the owners and communicated. Collective; throws
  // CouplingError (on every rank) when a body fits no clump.
  void share(const MultisphereBodies &bodies);
  // The template pose of pose row `row` (row(i): atom i's body's now; after a restart the last mapping's) in
  // lattice units on p, with the template frame's origin moved to the periodic image of the atom at x [m] (the
  // owner's X lies within the template's reach of the atom, less than half the box). Returns whether the
  // template's bounding sphere reaches this rank's cells or its halo.
  bool set_pose(const double *row, const double *x, lbm::Particle &p, const lbm::Units &u,
                const lbm::LocalGrid &g) const;
  const double *row(int i) const { return pose_[i]; }

  // The per-atom rows (the fix's grow_arrays) and their communication: true while share() runs its reverse
  // communication, which the fix's pack/unpack_reverse_comm then pass here. Values per atom, as LIGGGHTS 3.8's
  // Comm sizes its messages.
  void grow(int nmax);
  bool communicating() const { return communicating_; }
  int pack_reverse(int n, int first, double *buf) const;
  void unpack_reverse(int n, const int *list, const double *buf);
  int pack_forward(int n, const int *list, double *buf) const;
  void unpack_forward(int n, int first, const double *buf);
  double memory_usage() const;  // [bytes]

 private:
  LAMMPS_NS::Fix *owner_;
  std::vector<ClumpFile> clumps_;
  std::vector<lbm::TemplateShape> shapes_;
  double reach_ = 0;
  double dx_ = 0;      // lattice spacing [m]
  double misfit_ = 0;  // the largest rms distance [m] of a body's atoms from a fitted clump
  double **pose_ = nullptr;
  bool communicating_ = false;
};

}  // namespace liggghts_coupling

#endif
