/* ----------------------------------------------------------------------
   See atom_bridge.h.
------------------------------------------------------------------------- */

#include "fix/atom_bridge.h"

#include <cmath>

#include <mpi.h>

#include "atom.h"
#include "domain.h"
#include "memory.h"

#include "fix/last_mapping.h"
#include "fix/multisphere_bodies.h"
#include "fix/template_poses.h"

namespace liggghts_coupling {

AtomBridge::AtomBridge(LAMMPS_NS::LAMMPS *lmp, int groupbit, const CouplingConfig &c,
                       const MultisphereBodies &bodies) :
  Pointers(lmp), groupbit_(groupbit), config_(c), bodies_(bodies)
{
}

AtomBridge::~AtomBridge()
{
  memory->destroy(hydro_);
}

/* ---------------------------------------------------------------------- */

void AtomBridge::init(const std::array<double, 3> &gravity)
{
  const bool body_buoyancy = bodies_.active() && config_.mode != Mode::none && config_.buoyancy;
  columns_ = body_buoyancy ? kColumns : kHydroColumns;
  gravity_ = gravity;
}

/* ---------------------------------------------------------------------- */

void AtomBridge::gather(CoupledFluid &fluid, const TemplatePoses &templates, const LastMapping *last)
{
  const lbm::Units &u = fluid.units();
  const lbm::LocalGrid &g = fluid.solver().grid();
  std::vector<lbm::Particle> &ps = fluid.coupling().particles();
  ps.clear();
  atom_of_.clear();
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const int nall = atom->nlocal + atom->nghost;
  const bool moving = config_.mode == Mode::two_way;
  const double dt = u.dt();
  for (int i = 0; i < nall; i++) {
    if (!(mask[i] & groupbit_)) continue;
    if (last && !last->mapped(i)) continue;
    const double *xi = last ? last->x(i) : x[i], *vi = last ? last->v(i) : v[i];
    const double *wi = last ? last->omega(i) : omega[i];
    lbm::Particle p;
    p.radius = u.length_to_lattice(radius[i]) + fluid.radius_shift();
    bool overlaps = p.radius > 0;
    for (int d = 0; d < 3; d++) {
      p.x[d] = u.length_to_lattice(xi[d] - domain->boxlo[d]);
      // MEM needs the spheres reaching into the ghost layer too (they bound this rank's fluid links).
      overlaps = overlaps && p.x[d] + p.radius > g.offset[d] - 1 && p.x[d] - p.radius < g.offset[d] + g.size[d] + 1;
      p.v[d] = moving ? u.velocity_to_lattice(vi[d]) : 0.0;
      p.omega[d] = moving ? wi[d] * dt : 0.0;
    }
    p.id = atom->tag ? atom->tag[i] : i;
    p.body = bodies_.body_of(i);
    if (templates.active() && p.body >= 0)
      overlaps = p.radius > 0 && templates.set_pose(last ? last->pose(i) : templates.row(i), xi, p, u, g);
    if (!overlaps) continue;
    ps.push_back(p);
    atom_of_.push_back(i);
  }
}

/* ---------------------------------------------------------------------- */

void AtomBridge::clear_deposits()
{
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < columns_; k++) hydro_[i][k] = 0.0;
}

void AtomBridge::start_sums()
{
  sum_ft_.assign(6 * atom_of_.size(), 0.0);
}

void AtomBridge::add_step_forces(const CoupledFluid &fluid)
{
  const double *ft = fluid.coupling().force_torque();
  for (size_t k = 0; k < sum_ft_.size(); k++) sum_ft_[k] += ft[k];
}

void AtomBridge::deposit(const CoupledFluid &fluid, int substeps)
{
  const lbm::Units &u = fluid.units();
  const int n = substeps;
  for (size_t p = 0; p < atom_of_.size(); p++) {
    double *h = hydro_[atom_of_[p]];
    for (int k = 0; k < 3; k++) {
      h[k] += u.force_to_si(sum_ft_[6 * p + k] / n);
      h[3 + k] += u.torque_to_si(sum_ft_[6 * p + 3 + k] / n);
    }
  }
  if (columns_ == kColumns) deposit_body_buoyancy(fluid);
}

/* ---------------------------------------------------------------------- */

// The buoyancy of the bodies' spheres (fix multisphere), per sphere from the cells it stands for on this rank
// (the coupling's solid_moments): -rho_f g V and, about the sphere's centre, -rho_f M x g. Summed over a body's
// spheres and the ranks this is the buoyancy of the body as the fluid sees it (the union of its spheres, overlaps
// once) acting at its centroid, whatever the spheres' overlaps: sum V_i = V, sum (M_i + V_i x_i) = V x_c.
void AtomBridge::deposit_body_buoyancy(const CoupledFluid &fluid)
{
  const std::vector<double> vm = fluid.coupling().solid_moments(fluid.solver().grid());
  const std::vector<lbm::Particle> &particles = fluid.coupling().particles();
  const double dx = config_.dx, rho_f = config_.rho;
  const double dx3 = dx * dx * dx, dx4 = dx3 * dx;  // cells^3 -> m^3, cells^4 -> m^4
  const std::array<double, 3> &g = gravity_;
  for (size_t p = 0; p < particles.size(); p++) {
    if (particles[p].body < 0) continue;
    const double V = vm[4 * p] * dx3;
    const double M[3] = {vm[4 * p + 1] * dx4, vm[4 * p + 2] * dx4, vm[4 * p + 3] * dx4};
    double *h = hydro_[atom_of_[p]];
    for (int k = 0; k < 3; k++) h[kHydroColumns + k] -= rho_f * V * g[k];
    h[kHydroColumns + 3] -= rho_f * (M[1] * g[2] - M[2] * g[1]);
    h[kHydroColumns + 4] -= rho_f * (M[2] * g[0] - M[0] * g[2]);
    h[kHydroColumns + 5] -= rho_f * (M[0] * g[1] - M[1] * g[0]);
  }
}

/* ---------------------------------------------------------------------- */

// The fluid has no gravity (no hydrostatic pressure), so the buoyancy is added here: -rho_f V g for a free
// sphere, the held body-sphere share of deposit_body_buoyancy() for a sphere of a body.
void AtomBridge::add_held_forces()
{
  double **f = atom->f;
  double **torque = atom->torque;
  const int *mask = atom->mask;
  const double *radius = atom->radius;
  const int nlocal = atom->nlocal;
  const bool with_torque = config_.torque;
  const bool buoyancy = config_.buoyancy;
  const bool body_columns = columns_ == kColumns;
  const double rho_f = config_.rho;
  const std::array<double, 3> &g = gravity_;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit_)) continue;
    for (int k = 0; k < 3; k++) f[i][k] += hydro_[i][k];
    if (with_torque)
      for (int k = 0; k < 3; k++) torque[i][k] += hydro_[i][3 + k];
    if (!buoyancy) continue;
    double *b = hydro_[i] + kHydroColumns;  // buoyancy force, torque
    if (!body_columns || bodies_.body_of(i) < 0) {
      const double V = 4.0 / 3.0 * M_PI * radius[i] * radius[i] * radius[i];
      for (int k = 0; k < 3; k++) b[k] = -rho_f * V * g[k];
    }
    for (int k = 0; k < 3; k++) f[i][k] += b[k];
    if (with_torque)
      for (int k = 0; k < 3; k++) torque[i][k] += b[3 + k];
  }
}

double AtomBridge::total_held(int k) const
{
  double local = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit_) local += hydro_[i][k];
  double total = 0.0;
  MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, world);
  return total;
}

/* ---------------------------------------------------------------------- */

double **AtomBridge::grow(int nmax)
{
  memory->grow(hydro_, nmax, kColumns, "lbm_couple:hydro");
  return hydro_;
}

void AtomBridge::copy(int i, int j)
{
  for (int k = 0; k < kColumns; k++) hydro_[j][k] = hydro_[i][k];
}

void AtomBridge::clear(int i)
{
  for (int k = 0; k < kColumns; k++) hydro_[i][k] = 0.0;
}

// The held force travels with an atom that changes rank between LBM steps.
int AtomBridge::pack_exchange(int i, double *buf) const
{
  for (int k = 0; k < kColumns; k++) buf[k] = hydro_[i][k];
  return kColumns;
}

int AtomBridge::unpack_exchange(int nlocal, const double *buf)
{
  for (int k = 0; k < kColumns; k++) hydro_[nlocal][k] = buf[k];
  return kColumns;
}

int AtomBridge::pack_restart(int i, double *buf) const
{
  return pack_exchange(i, buf);
}

void AtomBridge::unpack_restart(int i, const double *buf)
{
  unpack_exchange(i, buf);
}

int AtomBridge::pack_reverse(int n, int first, double *buf) const
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < columns_; k++) buf[m++] = hydro_[i][k];
  return columns_;
}

void AtomBridge::unpack_reverse(int n, const int *list, const double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < columns_; k++) hydro_[list[i]][k] += buf[m++];
}

double AtomBridge::memory_usage() const
{
  return static_cast<double>(atom->nmax) * kColumns * sizeof(double);
}

}  // namespace liggghts_coupling
