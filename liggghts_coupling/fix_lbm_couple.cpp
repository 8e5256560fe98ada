/* ----------------------------------------------------------------------
   fix lbm_couple: see fix_lbm_couple.h and README.md.

   What runs when (LIGGGHTS' order, DESIGN.md): the constructor parses the
   keywords; init() checks LIGGGHTS' state each run (newton, boundaries,
   box, time step); Comm::setup asks extend_cut_ghost() for the ghost
   layer; setup() reads the processor grid and cuts (not valid before) and
   prints the summary once; post_force() adds the held hydrodynamic force
   and torque to the owned atoms of the group every DEM step.
------------------------------------------------------------------------- */

#include "fix_lbm_couple.h"

#include <array>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_gravity.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include "boundary_resolution.h"
#include "coupling_config.h"
#include "coupling_error.h"
#include "lattice_decomposition.h"
#include "setup_summary.h"
#include "time_stepping.h"

using namespace LAMMPS_NS;
using namespace FixConst;
namespace lc = lbm_coupling;

namespace {

const int kPerAtom = 6;     // force xyz, torque xyz
const int kVectorSize = 9;  // steps, max Mach, mass drift, total force xyz, total torque xyz
// Cells a particle may reach beyond a rank's subdomain: half a cell of rounding at the cuts plus one halo layer.
const double kGhostCells = 1.5;

const char *const kNewtonMessage =
    "needs 'newton off': granular pair styles require it, and the fix sums its ghost-atom deposits itself "
    "(reverse_comm_fix); put 'newton off' before the box is created";

}  // namespace

// Placeholder until the fluid exists: the configuration and what was derived from LIGGGHTS' state.
struct FixLbmCouple::Impl {
  lc::CouplingConfig config;
  lc::TimeStepping time;              // init()
  std::array<lc::FaceBc, 6> faces;    // init()
  lc::Int3 cells{};                   // init()
  lc::LatticeDecomposition lattice;   // setup()
  bool summary_printed = false;
  long long lbm_steps = 0;
  double max_mach = 0;
  double mass_drift = 0;
};

/* ---------------------------------------------------------------------- */

FixLbmCouple::FixLbmCouple(LAMMPS *lmp, int narg, char **arg) :
  Fix(lmp, narg, arg), impl_(new Impl), hydro_(NULL)
{
  try {
    impl_->config = lc::parse_coupling_args(narg - 3, arg + 3);
  } catch (const lc::CouplingError &e) {
    fail(FLERR, e.what());
  }
  if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag)
    fail(FLERR, "needs atom_style granular or sphere (per-atom radius, omega and torque)");
  check_comm_settings();

  vector_flag = 1;
  size_vector = kVectorSize;
  global_freq = 1;
  extvector = -1;
  extlist = new int[kVectorSize]{0, 0, 0, 1, 1, 1, 1, 1, 1};
  peratom_flag = 1;
  size_peratom_cols = kPerAtom;
  peratom_freq = 1;
  create_attribute = 1;
  comm_reverse = impl_->config.mode == lc::Mode::none ? 0 : kPerAtom;

  grow_arrays(atom->nmax);
  atom->add_callback(0);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

/* ---------------------------------------------------------------------- */

FixLbmCouple::~FixLbmCouple()
{
  atom->delete_callback(id, 0);
  memory->destroy(hydro_);
  delete [] extlist;
  delete impl_;
}

/* ---------------------------------------------------------------------- */

// error->fix_error has a barrier: every caller below sees the same global state, so all ranks call it.
void FixLbmCouple::fail(const char *file, int line, const char *message)
{
  error->fix_error(file, line, this, message);
}

/* ---------------------------------------------------------------------- */

int FixLbmCouple::setmask()
{
  if (impl_->config.mode == lc::Mode::none) return 0;  // DEM in vacuum: no per-step call at all
  return POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixLbmCouple::init()
{
  check_host_state();
}

/* ---------------------------------------------------------------------- */

// Checked in the constructor too: granular pair styles refuse these settings in their own init(), which runs
// before the fixes' init(), with a message that does not mention the coupling.
void FixLbmCouple::check_comm_settings()
{
  if (force->newton_pair) fail(FLERR, kNewtonMessage);
  if (impl_->config.mode != lc::Mode::none && !comm->ghost_velocity)
    fail(FLERR, "needs ghost atom velocities for the fluid to see particles of neighbour ranks: "
                "add 'communicate single vel yes'");
}

/* ---------------------------------------------------------------------- */

void FixLbmCouple::check_host_state()
{
  const lc::CouplingConfig &c = impl_->config;
  check_comm_settings();
  if (domain->dimension != 3) fail(FLERR, "needs a 3d simulation");
  if (domain->triclinic) fail(FLERR, "needs an orthogonal box, not a triclinic one");

  const int me = modify->my_index(this);
  for (int i = 0; i < me; i++)
    if (strncmp(modify->fix[i]->style, "multisphere", 11) == 0) {
      const std::string m = std::string("must be defined before fix multisphere (") + modify->fix[i]->id +
                            "), or the bodies miss the hydrodynamic force for half a step";
      fail(FLERR, m.c_str());
    }

  try {
    static const char kLetter[] = {'p', 'f', 's', 'm'};
    lc::HostBoundary boundary;
    for (int d = 0; d < 3; d++)
      for (int side = 0; side < 2; side++) boundary[d][side] = kLetter[domain->boundary[d][side]];
    impl_->faces = lc::resolve_boundaries(c.bc, boundary);
    impl_->cells = lc::lattice_cells({domain->prd[0], domain->prd[1], domain->prd[2]}, c.dx);
    impl_->time = lc::resolve_time_stepping(c, update->dt);
  } catch (const lc::CouplingError &e) {
    fail(FLERR, e.what());
  }
}

/* ---------------------------------------------------------------------- */

void FixLbmCouple::setup(int /*vflag*/)
{
  read_decomposition();
  if (impl_->config.mode != lc::Mode::none) {
    const double needed = ghost_cut_needed();
    for (int d = 0; d < 3; d++)
      if (comm->cutghost[d] < needed) {
        char m[160];
        snprintf(m, sizeof(m), "ghost cut-off %g m is below the %g m the coupling needs (largest radius + 1.5 dx)",
                 comm->cutghost[d], needed);
        fail(FLERR, m);
      }
  }
  if (!impl_->summary_printed) print_summary();
  impl_->summary_printed = true;
}

/* ---------------------------------------------------------------------- */

// comm->procgrid, myloc, grid2proc and the split fractions (procgrid[d]+1 values from 0 to 1) are set by
// Comm::set_proc_grid; read them in setup(), as cutghost.
void FixLbmCouple::read_decomposition()
{
  const int *p = comm->procgrid;
  std::array<std::vector<double>, 3> splits;
  const double *split[3] = {comm->xsplit, comm->ysplit, comm->zsplit};
  for (int d = 0; d < 3; d++) splits[d].assign(split[d], split[d] + p[d] + 1);
  try {
    impl_->lattice = lc::decompose_lattice(impl_->cells, splits, {comm->myloc[0], comm->myloc[1], comm->myloc[2]});
  } catch (const lc::CouplingError &e) {
    fail(FLERR, e.what());
  }
  std::vector<int> &rank_of = impl_->lattice.rank_of;
  rank_of.resize(static_cast<size_t>(p[0]) * p[1] * p[2]);
  for (int i = 0; i < p[0]; i++)
    for (int j = 0; j < p[1]; j++)
      for (int k = 0; k < p[2]; k++) rank_of[(i * p[1] + j) * p[2] + k] = comm->grid2proc[i][j][k];
}

/* ---------------------------------------------------------------------- */

// Every particle that overlaps a rank's cells (including one halo layer) must be owned or ghost there.
// Collective (max_min_rad reduces over ranks); the largest radius comes from the atoms and the particle templates.
double FixLbmCouple::ghost_cut_needed()
{
  double maxrad, minrad;
  modify->max_min_rad(maxrad, minrad);
  return maxrad + kGhostCells * impl_->config.dx;
}

/* ---------------------------------------------------------------------- */

// Comm::setup sets cutghost = max(neighbor cut-off, extend_cut_ghost() + skin), so the skin covers the motion
// of particles between re-neighbourings.
double FixLbmCouple::extend_cut_ghost()
{
  if (impl_->config.mode == lc::Mode::none) return 0.0;
  return ghost_cut_needed();
}

/* ---------------------------------------------------------------------- */

void FixLbmCouple::print_summary()
{
  lc::SetupFacts f;
  f.fix_id = id;
  f.config = impl_->config;
  f.time = impl_->time;
  f.dt_dem = update->dt;
  f.lattice = impl_->lattice;
  f.faces = impl_->faces;
  f.box_length = {domain->prd[0], domain->prd[1], domain->prd[2]};
  double maxrad, minrad;
  modify->max_min_rad(maxrad, minrad);
  if (maxrad > 0) {
    f.d_min = 2 * minrad;
    f.d_max = 2 * maxrad;
  }
  for (int i = 0; i < modify->nfix; i++)
    if (strcmp(modify->fix[i]->style, "gravity") == 0) {
      std::array<double, 3> g;
      static_cast<FixGravity *>(modify->fix[i])->get_gravity(g.data());
      f.gravity = g;
      break;
    }
  f.cutghost = comm->cutghost[0];
  f.cutghost_needed = impl_->config.mode == lc::Mode::none ? 0.0 : ghost_cut_needed();

  if (comm->me != 0) return;
  const std::string text = lc::format_setup_summary(f);
  if (screen) fputs(text.c_str(), screen);
  if (logfile) fputs(text.c_str(), logfile);
  for (const std::string &w : lc::setup_warnings(f)) error->warning(FLERR, w.c_str());
}

/* ---------------------------------------------------------------------- */

// The fluid update (every `every` DEM steps, or `substeps` LBM steps per DEM step) refreshes hydro_ here;
// until then the held values are zero.
void FixLbmCouple::post_force(int /*vflag*/)
{
  double **f = atom->f;
  double **torque = atom->torque;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const bool with_torque = impl_->config.torque;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int k = 0; k < 3; k++) f[i][k] += hydro_[i][k];
    if (with_torque)
      for (int k = 0; k < 3; k++) torque[i][k] += hydro_[i][3 + k];
  }
}

/* ---------------------------------------------------------------------- */

// [0] LBM steps done, [1] max Mach, [2] relative mass drift, [3-5] total force [N], [6-8] total torque [N m]
// on the owned atoms of the group.
double FixLbmCouple::compute_vector(int n)
{
  if (n == 0) return static_cast<double>(impl_->lbm_steps);
  if (n == 1) return impl_->max_mach;
  if (n == 2) return impl_->mass_drift;
  const int k = n - 3;
  double local = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) local += hydro_[i][k];
  double total = 0.0;
  MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, world);
  return total;
}

/* ---------------------------------------------------------------------- */

void FixLbmCouple::grow_arrays(int nmax)
{
  memory->grow(hydro_, nmax, kPerAtom, "lbm_couple:hydro");
  array_atom = hydro_;
}

/* ---------------------------------------------------------------------- */

void FixLbmCouple::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < kPerAtom; k++) hydro_[j][k] = hydro_[i][k];
}

/* ---------------------------------------------------------------------- */

void FixLbmCouple::set_arrays(int i)
{
  for (int k = 0; k < kPerAtom; k++) hydro_[i][k] = 0.0;
}

/* ---------------------------------------------------------------------- */

// The held force travels with an atom that changes rank between LBM steps.
int FixLbmCouple::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < kPerAtom; k++) buf[k] = hydro_[i][k];
  return kPerAtom;
}

/* ---------------------------------------------------------------------- */

int FixLbmCouple::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < kPerAtom; k++) hydro_[nlocal][k] = buf[k];
  return kPerAtom;
}

/* ---------------------------------------------------------------------- */

// For comm->reverse_comm_fix(this): ghost deposits are summed into their owners. LIGGGHTS 3.8's
// Comm::reverse_comm_fix sizes its messages as (return value) * (atom count), so this returns the values PER ATOM.
int FixLbmCouple::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < kPerAtom; k++) buf[m++] = hydro_[i][k];
  return kPerAtom;
}

/* ---------------------------------------------------------------------- */

void FixLbmCouple::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < kPerAtom; k++) hydro_[list[i]][k] += buf[m++];
}

/* ---------------------------------------------------------------------- */

double FixLbmCouple::memory_usage()
{
  return static_cast<double>(atom->nmax) * kPerAtom * sizeof(double);
}
