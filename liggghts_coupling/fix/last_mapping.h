/* ----------------------------------------------------------------------
   Where and how fast each atom of the group was when the fluid last
   mapped the particles (fix lbm_couple, method mem): the momentum
   exchange keeps the solid cells of its last mapping, with their solid
   velocities, to refill the cells the particles uncover at the next. A
   LIGGGHTS restart holds the positions and velocities of the end of the
   step instead (the velocity a half step on, the position several DEM
   steps on with `every`), so these rows go into the restart file and,
   after it, rebuild that mapping (CoupledFluid::restore_last_mapping).

   Per atom a row of values(): [0] 1 if the atom was in the group at the
   last mapping, [1..3] x [m], [4..6] v [m/s], [7..9] omega [1/s], as
   the owned atom had them, and with voxel templates [10..18] its body's
   pose row then (TemplatePoses). After a restart the owned rows are sent
   to the ghosts, the positions shifted across periodic faces as LIGGGHTS
   shifts its ghost positions (x + pbc * box length), so every image is
   where it was (a pose's origin is moved to the atom's image when used).
------------------------------------------------------------------------- */

#ifndef LMP_LBM_LAST_MAPPING_H
#define LMP_LBM_LAST_MAPPING_H

#include "fix/template_poses.h"
#include "pointers.h"

namespace LAMMPS_NS {
class Fix;
}

namespace liggghts_coupling {

class LastMapping : protected LAMMPS_NS::Pointers {
 public:
  static constexpr int kMotion = 10;  // the flag, x, v, omega

  // owner: the fix whose forward communication moves the rows (its pack/unpack_comm call the ones below).
  LastMapping(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::Fix *owner, int groupbit);
  ~LastMapping() override;

  // Only method mem needs the rows; while inactive every call below does nothing and packs no value. poses: the
  // rows hold the template poses too.
  void activate(bool poses) {
    active_ = true;
    poses_ = poses;
  }
  bool active() const { return active_; }
  int values() const { return kMotion + (poses_ ? TemplatePoses::kValues : 0); }

  // At each mapping: the rows of the owned atoms (the poses from templates, shared for this mapping).
  void record(const TemplatePoses &templates);
  // After a restart: the owned rows to the ghosts. Collective.
  void share();
  bool communicating() const { return communicating_; }

  bool mapped(int i) const { return rows_[i][0] != 0.0; }
  double *x(int i) const { return rows_[i] + 1; }
  double *v(int i) const { return rows_[i] + 4; }
  double *omega(int i) const { return rows_[i] + 7; }
  const double *pose(int i) const { return rows_[i] + kMotion; }  // with poses only

  // The per-atom rows (the fix's grow_arrays ...), their moves with the atoms, the restart file and the forward
  // communication (values per atom, as LIGGGHTS 3.8's Comm sizes its messages).
  void grow(int nmax);
  void copy(int i, int j);
  void clear(int i);
  int pack_exchange(int i, double *buf) const;
  int unpack_exchange(int nlocal, const double *buf);
  int pack_restart(int i, double *buf) const;
  void unpack_restart(int i, const double *buf);
  int pack_forward(int n, const int *list, double *buf, int pbc_flag, const int *pbc) const;
  void unpack_forward(int n, int first, const double *buf);
  double memory_usage() const;  // [bytes]

 private:
  LAMMPS_NS::Fix *owner_;
  const int groupbit_;
  bool active_ = false;
  bool poses_ = false;
  bool communicating_ = false;
  double **rows_ = nullptr;
};

}  // namespace liggghts_coupling

#endif
