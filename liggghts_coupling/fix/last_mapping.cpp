/* ----------------------------------------------------------------------
   See last_mapping.h.
------------------------------------------------------------------------- */

#include "fix/last_mapping.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "memory.h"

namespace liggghts_coupling {

LastMapping::LastMapping(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::Fix *owner, int groupbit) :
  Pointers(lmp), owner_(owner), groupbit_(groupbit)
{
}

LastMapping::~LastMapping()
{
  memory->destroy(rows_);
}

void LastMapping::record(const TemplatePoses &templates)
{
  if (!active_) return;
  double **xa = atom->x, **va = atom->v, **wa = atom->omega;
  for (int i = 0; i < atom->nlocal; i++) {
    double *r = rows_[i];
    r[0] = (atom->mask[i] & groupbit_) ? 1.0 : 0.0;
    for (int k = 0; k < 3; k++) {
      r[1 + k] = xa[i][k];
      r[4 + k] = va[i][k];
      r[7 + k] = wa[i][k];
    }
    if (poses_)
      for (int k = 0; k < TemplatePoses::kValues; k++) r[kMotion + k] = templates.row(i)[k];
  }
}

void LastMapping::share()
{
  if (!active_) return;
  communicating_ = true;
  comm->forward_comm_fix(owner_);
  communicating_ = false;
}

/* ---------------------------------------------------------------------- */

void LastMapping::grow(int nmax)
{
  if (active_) memory->grow(rows_, nmax, values(), "lbm_couple:last_mapping");
}

void LastMapping::copy(int i, int j)
{
  if (!active_) return;
  for (int k = 0; k < values(); k++) rows_[j][k] = rows_[i][k];
}

void LastMapping::clear(int i)
{
  if (!active_) return;
  for (int k = 0; k < values(); k++) rows_[i][k] = 0.0;
}

int LastMapping::pack_exchange(int i, double *buf) const
{
  if (!active_) return 0;
  for (int k = 0; k < values(); k++) buf[k] = rows_[i][k];
  return values();
}

int LastMapping::unpack_exchange(int nlocal, const double *buf)
{
  if (!active_) return 0;
  for (int k = 0; k < values(); k++) rows_[nlocal][k] = buf[k];
  return values();
}

int LastMapping::pack_restart(int i, double *buf) const
{
  return pack_exchange(i, buf);
}

void LastMapping::unpack_restart(int i, const double *buf)
{
  unpack_exchange(i, buf);
}

// The ghost positions as AtomVecSphere::pack_comm_vel computes them (orthogonal box).
int LastMapping::pack_forward(int n, const int *list, double *buf, int pbc_flag, const int *pbc) const
{
  const double shift[3] = {pbc_flag ? pbc[0] * domain->xprd : 0.0, pbc_flag ? pbc[1] * domain->yprd : 0.0,
                           pbc_flag ? pbc[2] * domain->zprd : 0.0};
  int m = 0;
  for (int i = 0; i < n; i++) {
    const double *r = rows_[list[i]];
    buf[m++] = r[0];
    for (int k = 0; k < 3; k++) buf[m++] = pbc_flag ? r[1 + k] + shift[k] : r[1 + k];
    for (int k = 4; k < values(); k++) buf[m++] = r[k];
  }
  return values();
}

void LastMapping::unpack_forward(int n, int first, const double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < values(); k++) rows_[i][k] = buf[m++];
}

double LastMapping::memory_usage() const
{
  return active_ ? static_cast<double>(atom->nmax) * values() * sizeof(double) : 0.0;
}

}  // namespace liggghts_coupling
