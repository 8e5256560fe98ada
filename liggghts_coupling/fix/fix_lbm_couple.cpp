/* ----------------------------------------------------------------------
   fix lbm_couple: see fix_lbm_couple.h and README.md.

   What runs when (LIGGGHTS' order): the constructor parses the keywords;
   init() checks LIGGGHTS' state each run (newton, boundaries, box, time
   step); Comm::setup asks extend_cut_ghost() for the ghost layer; setup()
   reads the processor grid and cuts (not valid before), prints the
   summary and builds the fluid once (lbm::Solver on LIGGGHTS'
   decomposition), runs the `init` fluid-only steps, then couples as
   post_force() does. post_force(): on an LBM step (every `every` DEM
   steps, or `substeps` LBM steps per DEM step) it maps the group's owned
   and ghost spheres to the lattice, steps the fluid, deposits the
   hydrodynamic force and torque on owned and ghost atoms and sums the
   ghost deposits to their owners (reverse_comm_fix, newton off); every DEM
   step it adds the held force (and torque, buoyancy) to the owned atoms of
   the group, and with `lubrication yes` the lubrication loads of the
   near contacts (fix/lubrication_pairs.h).

   Restart: write_restart() puts the fix's global state into LIGGGHTS'
   restart file and the fluid into a checkpoint beside it; restart() and
   unpack_restart() take them back when the fix is defined again after
   read_restart, and setup() continues the fluid from the checkpoint
   instead of starting it (continue_fluid).
------------------------------------------------------------------------- */

#include "fix/fix_lbm_couple.h"
#include "fix/fix_lbm_couple_impl.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include <mpi.h>

#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "modify.h"
#include "update.h"

#include "core/boundary_resolution.h"
#include "core/coupled_fluid.h"
#include "core/coupling_config.h"
#include "core/coupling_error.h"
#include "core/coupling_restart.h"
#include "core/init_progress.h"
#include "core/fluid_diagnostics.h"
#include "core/lattice_decomposition.h"
#include "core/setup_summary.h"
#include "core/time_stepping.h"
#include "fix/atom_bridge.h"
#include "fix/bed_outputs.h"
#include "fix/coupling_timers.h"
#include "fix/host_state.h"
#include "fix/last_mapping.h"
#include "fix/lubrication_pairs.h"
#include "fix/multisphere_bodies.h"
#include "fix/particle_template_sizes.h"
#include "fix/template_poses.h"

using namespace LAMMPS_NS;
using namespace FixConst;
namespace lc = liggghts_coupling;

namespace {

// steps, max Mach, mass drift, total force xyz, total torque xyz, fluid momentum xyz, then the bed's figures
const int kVectorSize = 12 + lc::BedOutputs::kFigures;


}  // namespace


/* ---------------------------------------------------------------------- */

FixLbmCouple::FixLbmCouple(LAMMPS *lmp, int narg, char **arg) :
  Fix(lmp, narg, arg), impl_(new Impl(lmp, this))
{
  Impl &m = *impl_;
  or_fail([&] {
    m.config = lc::parse_coupling_args(narg - 3, arg + 3);
    lc::check_atom_style(lmp);
    lc::check_units(lmp);
    lc::check_comm_settings(lmp, m.config);
  });
  if (m.config.lubrication) m.lubrication.reset(new lc::LubricationPairs(lmp, groupbit, m.config, m.bodies));

  vector_flag = 1;
  size_vector = kVectorSize;
  global_freq = 1;
  extvector = -1;
  extlist = new int[kVectorSize]{0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0};
  peratom_flag = 1;
  size_peratom_cols = lc::AtomBridge::kColumns;
  peratom_freq = 1;
  create_attribute = 1;
  comm_reverse = m.config.mode == lc::Mode::none ? 0 : lc::AtomBridge::kColumns;
  if (m.config.shape_template() && m.config.mode != lc::Mode::none) {
    or_fail([&] { m.templates.load(m.config); });
    comm_forward = lc::TemplatePoses::kValues;
    comm_reverse = std::max(lc::AtomBridge::kColumns, lc::TemplatePoses::kValues);
  }
  if (m.config.method == lc::Method::mem && m.config.mode != lc::Mode::none) {
    m.last.activate(m.templates.active());
    comm_forward = std::max(comm_forward, m.last.values());
  }
  restart_global = 1;
  restart_peratom = 1;

  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

/* ---------------------------------------------------------------------- */

FixLbmCouple::~FixLbmCouple()
{
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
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
  // balance: setup_pre_exchange() cuts the subdomains (pre_exchange itself is Fix's empty one)
  return POST_FORCE | (impl_->config.balance.axis >= 0 ? PRE_EXCHANGE : 0);
}

/* ---------------------------------------------------------------------- */

void FixLbmCouple::init()
{
  Impl &m = *impl_;
  or_fail([&] {
    lc::check_host_state(lmp, this, m.config);
    m.host.faces = lc::resolve_boundaries(m.config.bc, lc::host_boundary(lmp));
    m.host.cells = lc::lattice_cells(lc::box_length(lmp), m.config.dx);
    m.host.time = lc::resolve_time_stepping(m.config, update->dt);
  });
  m.bodies.find(modify);
  m.host.gravity = lc::host_gravity(lmp);
  m.bridge.init(m.host.gravity.value_or(std::array<double, 3>{0.0, 0.0, 0.0}));
  if (m.templates.active()) or_fail([&] { m.templates.check(m.bodies); });
  if (m.restart.pending && !m.fluid && m.config.mode != lc::Mode::none) check_restart();
  if (m.lubrication) m.lubrication->init(m.host.faces);
}

/* ---------------------------------------------------------------------- */

// keyword balance, before the first run's exchange of atoms: the subdomains and the lattice blocks cut where the
// keyword says (fix/subdomain_cuts.h). Once the fluid exists its blocks are fixed, and LIGGGHTS keeps the cuts.
void FixLbmCouple::setup_pre_exchange()
{
  Impl &m = *impl_;
  if (m.fluid || m.config.balance.axis < 0) return;
  or_fail([&] { m.host.balance_load = lc::apply_balance(lmp, groupbit, m.config, m.host.cells); });
}

/* ---------------------------------------------------------------------- */

void FixLbmCouple::setup(int /*vflag*/)
{
  Impl &m = *impl_;
  or_fail([&] { m.host.lattice = lc::host_decomposition(lmp, m.host.cells); });
  if (m.config.mode != lc::Mode::none) {
    const double needed = ghost_cut_needed();
    or_fail([&] { lc::check_ghost_cut(lmp, needed); });
  }
  if (m.config.mode != lc::Mode::none && m.host.gravity)
    m.host.bed_load = m.bed.load(m.config, m.host.faces, *m.host.gravity, m.host.time.dt_lb, m.host.time.tau);
  if (!m.progress.summary_printed) print_summary();
  m.progress.summary_printed = true;
  if (m.config.mode == lc::Mode::none) return;
  double d_min = 0, d_max = 0;
  particle_sizes(d_min, d_max);
  or_fail([&] { lc::check_particles_fit(d_max, lc::box_length(lmp)); });
  if (m.host.bed_load) or_fail([&] { lc::check_bed_load(*m.host.bed_load); });
  if (!m.fluid) {
    create_fluid();
    if (m.restart.pending && m.restart.pending->fluid) {
      continue_fluid();
    } else {
      // Fluid-only steps: the particles are mapped as obstacles at their place and velocity, their forces dropped.
      gather_particles();
      lc::InitProgress progress(m.config.init_steps, MPI_Wtime());
      for (long long s = 0; s < m.config.init_steps; s++) {
        lbm_step();
        if (comm->me != 0) continue;
        if (auto line = progress.tick(s + 1, MPI_Wtime())) print(*line + "\n");
      }
      if (auto line = progress.finish(MPI_Wtime()); line && comm->me == 0) print(*line + "\n");
      m.diagnostics.update(m.fluid->solver().diagnostics(), m.fluid->units());
    }
    m.restart.pending.reset();
  }
  m.timers.start(m.fluid->coupling().map_seconds(), m.fluid->solver().time());
  post_force(0);
}

/* ---------------------------------------------------------------------- */

// The lattice blocks are LIGGGHTS' subdomains (host_decomposition), so the ranks of lbm::Solver are those of
// `world`.
void FixLbmCouple::create_fluid()
{
  Impl &m = *impl_;
  or_fail([&] {
    m.fluid.reset(new lc::CoupledFluid(world, m.config, m.host.faces, m.host.time, m.host.lattice,
                                       m.templates.shapes(), {domain->boxlo[0], domain->boxlo[1], domain->boxlo[2]}));
  });
  if (!m.fluid->block_matches(m.host.lattice))
    error->one(FLERR, "fix lbm_couple: the fluid block of this rank is not its LIGGGHTS subdomain (internal error)");
  m.diagnostics.start(m.fluid->solver().diagnostics());
  m.fluid->set_unstable_prefix(std::string("lbm_couple_") + id + "_unstable");
  m.fluid->set_restart_file(m.restart.file);
  or_fail([&] { m.bed.start(m.config, m.host.faces, *m.fluid); });
}

/* ---------------------------------------------------------------------- */

/* ---------------------------------------------------------------------- */

void FixLbmCouple::gather_particles()
{
  Impl &m = *impl_;
  const double t0 = MPI_Wtime();
  if (m.templates.active()) or_fail([&] { m.templates.share(m.bodies); });
  m.bridge.gather(*m.fluid, m.templates);
  m.last.record(m.templates);
  m.timers.gather += MPI_Wtime() - t0;
}

/* ---------------------------------------------------------------------- */

// One LBM step, then the output and the diagnostics when due. An unstable fluid (the same on every rank) writes
// its last state before the run stops, so nothing is lost.
void FixLbmCouple::lbm_step()
{
  Impl &m = *impl_;
  lc::CoupledFluid &fluid = *m.fluid;
  const double t0 = MPI_Wtime();
  or_fail([&] { fluid.step(); });
  const double t1 = MPI_Wtime();
  m.timers.step += t1 - t0;
  if (fluid.output_due()) or_fail([&] { fluid.write_output(); });
  or_fail([&] { m.bed.after_step(fluid); });
  // Max Mach and mass drift for the global vector, from the solver's own check when it just made one.
  const int diag = m.config.diagnostics_every;
  if (diag > 0 && fluid.solver().time() % diag == 0)
    m.diagnostics.update(fluid.solver().last_diagnostics(), fluid.units());
  m.timers.output += MPI_Wtime() - t1;
}

/* ---------------------------------------------------------------------- */

// One fluid update: `substeps` LBM steps (1 with `every`), the force averaged over them, deposited on owned
// and ghost atoms, ghost deposits summed to the owners.
void FixLbmCouple::couple()
{
  Impl &m = *impl_;
  double t0 = MPI_Wtime();
  m.bridge.clear_deposits();
  m.timers.deposit += MPI_Wtime() - t0;
  gather_particles();
  m.bridge.start_sums();
  const int n = m.host.time.substeps;
  for (int s = 0; s < n; s++) {
    lbm_step();
    m.bridge.add_step_forces(*m.fluid);
  }
  t0 = MPI_Wtime();
  m.bridge.deposit(*m.fluid, n);
  const double t1 = MPI_Wtime();
  m.timers.deposit += t1 - t0;
  comm->reverse_comm_fix(this);
  m.timers.reverse += MPI_Wtime() - t1;
}

/* ---------------------------------------------------------------------- */

void FixLbmCouple::post_force(int /*vflag*/)
{
  Impl &m = *impl_;
  const bigint step = update->ntimestep;
  if (m.fluid && step != m.progress.last_coupled && step % m.host.time.every == 0) {
    m.progress.last_coupled = step;
    couple();
  }
  const double t0 = MPI_Wtime();
  m.bridge.add_held_forces();
  m.timers.held += MPI_Wtime() - t0;
  if (m.lubrication) {
    const double t1 = MPI_Wtime();
    m.lubrication->apply();
    m.timers.lubrication += MPI_Wtime() - t1;
  }
}

/* ---------------------------------------------------------------------- */

void FixLbmCouple::post_run()
{
  Impl &m = *impl_;
  // At the end, not at set-up: fix insert adds its particles after the fixes' setup(). Collective count.
  if (group->count(igroup) == 0 && comm->me == 0)
    error->warning(FLERR, (std::string("fix lbm_couple (id ") + id + "): group '" + group->names[igroup] +
                           "' has no atoms at the end of this run: the fluid saw no particle of it").c_str());
  if (!m.fluid) return;
  or_fail([&] { m.fluid->check_stability(); });
  const lc::Int3 &c = m.host.lattice.cells;
  const std::string text =
      lc::timing_report(m.timers, world, id, m.fluid->coupling().map_seconds(),
                        static_cast<double>(m.fluid->coupling().covered_cells()), m.fluid->solver().time(),
                        static_cast<double>(c[0]) * c[1] * c[2]);
  if (comm->me == 0) print(text);
}

/* ---------------------------------------------------------------------- */

// [0] LBM steps done, [1] max Mach, [2] relative mass drift, [3-5] total force [N], [6-8] total torque [N m]
// on the owned atoms of the group, [9-11] total fluid momentum [kg m/s] at the last diagnostics, [12-15] the bed's
// figures (fix/bed_outputs.h). Collective (the bed's figures reduce over ranks), as LIGGGHTS calls it on all ranks.
double FixLbmCouple::compute_vector(int n)
{
  Impl &m = *impl_;
  if (n >= 12) return m.fluid ? m.bed.figure(n - 12, *m.fluid) : 0.0;
  if (n == 0) return static_cast<double>(m.fluid ? m.fluid->solver().time() : 0);
  if (n == 1) return m.diagnostics.max_mach();
  if (n == 2) return m.diagnostics.mass_drift();
  if (n >= 9) return m.diagnostics.momentum()[n - 9];
  return m.bridge.total_held(n - 3);
}

/* ---------------------------------------------------------------------- */

double FixLbmCouple::ghost_cut_needed()
{
  return lc::ghost_cut_needed(lmp, impl_->templates.reach(), impl_->config.dx);
}

// Comm::setup sets cutghost = max(neighbor cut-off, extend_cut_ghost() + skin), so the skin covers the motion
// of particles between re-neighbourings.
double FixLbmCouple::extend_cut_ghost()
{
  if (impl_->config.mode == lc::Mode::none) return 0.0;
  const double fluid = ghost_cut_needed();
  return impl_->lubrication ? std::max(fluid, impl_->lubrication->ghost_cut()) : fluid;
}

/* ---------------------------------------------------------------------- */

// Particle templates give the size of what they insert (bodies: volume-equivalent); else the atoms present.
void FixLbmCouple::particle_sizes(double &d_min, double &d_max) const
{
  if (lc::template_sizes(modify, d_min, d_max)) return;
  double maxrad, minrad;
  modify->max_min_rad(maxrad, minrad);
  if (maxrad > 0) {
    d_min = 2 * minrad;
    d_max = 2 * maxrad;
  }
}

void FixLbmCouple::print(const std::string &text) const
{
  for (FILE *out : {screen, logfile}) {
    if (!out) continue;
    fputs(text.c_str(), out);
    fflush(out);  // seen at once by a user following the output
  }
}

void FixLbmCouple::print_summary()
{
  const Impl &m = *impl_;
  lc::SetupFacts f;
  f.fix_id = id;
  f.config = m.config;
  f.time = m.host.time;
  f.dt_dem = update->dt;
  f.lattice = m.host.lattice;
  f.faces = m.host.faces;
  f.balance_load = m.host.balance_load;
  f.box_length = lc::box_length(lmp);
  particle_sizes(f.d_min, f.d_max);
  f.gravity = m.host.gravity;
  f.bed_load = m.host.bed_load;
  f.cutghost = comm->cutghost[0];
  f.cutghost_needed = m.config.mode == lc::Mode::none ? 0.0 : ghost_cut_needed();
  if (m.config.mode != lc::Mode::none) f.packing = m.bed.packing();  // collective

  if (comm->me != 0) return;
  print(lc::format_setup_summary(f));
  for (const std::string &w : lc::setup_warnings(f)) error->warning(FLERR, w.c_str());
}

/* ----------------------------------------------------------------------
   Per-atom arrays: the held deposits (AtomBridge, array_atom) and, with
   `shape template`, the template poses (TemplatePoses).
------------------------------------------------------------------------- */

void FixLbmCouple::grow_arrays(int nmax)
{
  array_atom = impl_->bridge.grow(nmax);
  impl_->templates.grow(nmax);
  impl_->last.grow(nmax);
}

void FixLbmCouple::copy_arrays(int i, int j, int /*delflag*/)
{
  impl_->bridge.copy(i, j);
  impl_->last.copy(i, j);
}

void FixLbmCouple::set_arrays(int i)
{
  impl_->bridge.clear(i);
  impl_->last.clear(i);
}

int FixLbmCouple::pack_exchange(int i, double *buf)
{
  const int n = impl_->bridge.pack_exchange(i, buf);
  return n + impl_->last.pack_exchange(i, buf + n);
}

int FixLbmCouple::unpack_exchange(int nlocal, double *buf)
{
  const int n = impl_->bridge.unpack_exchange(nlocal, buf);
  return n + impl_->last.unpack_exchange(nlocal, buf + n);
}

// For comm->reverse_comm_fix(this): the poses while TemplatePoses::share() runs, else the ghost deposits.
// LIGGGHTS 3.8's Comm::reverse_comm_fix sizes its messages as (return value) * (atom count), so the values are
// PER ATOM.
int FixLbmCouple::pack_reverse_comm(int n, int first, double *buf)
{
  if (impl_->templates.communicating()) return impl_->templates.pack_reverse(n, first, buf);
  return impl_->bridge.pack_reverse(n, first, buf);
}

void FixLbmCouple::unpack_reverse_comm(int n, int *list, double *buf)
{
  if (impl_->templates.communicating()) impl_->templates.unpack_reverse(n, list, buf);
  else impl_->bridge.unpack_reverse(n, list, buf);
}

// For comm->forward_comm_fix(this): the last mapping's rows while LastMapping::share() runs, else the poses of
// the owned atoms to their ghosts.
int FixLbmCouple::pack_comm(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  if (impl_->last.communicating()) return impl_->last.pack_forward(n, list, buf, pbc_flag, pbc);
  return impl_->templates.pack_forward(n, list, buf);
}

void FixLbmCouple::unpack_comm(int n, int first, double *buf)
{
  if (impl_->last.communicating()) impl_->last.unpack_forward(n, first, buf);
  else impl_->templates.unpack_forward(n, first, buf);
}

double FixLbmCouple::memory_usage()
{
  return impl_->bridge.memory_usage() + impl_->templates.memory_usage() + impl_->last.memory_usage();
}
