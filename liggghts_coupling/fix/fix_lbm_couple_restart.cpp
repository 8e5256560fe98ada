/* ----------------------------------------------------------------------
   fix lbm_couple: the restart hooks (see fix_lbm_couple.cpp).
------------------------------------------------------------------------- */

#include "fix/fix_lbm_couple.h"
#include "fix/fix_lbm_couple_impl.h"

#include <cstdio>
#include <string>

#include <mpi.h>

#include "comm.h"
#include "error.h"

using namespace LAMMPS_NS;

namespace {

// Rank 0's text on every rank.
std::string text_of_rank0(MPI_Comm comm, std::string text)
{
  int n = static_cast<int>(text.size());
  MPI_Bcast(&n, 1, MPI_INT, 0, comm);
  text.resize(n);
  MPI_Bcast(&text[0], n, MPI_CHAR, 0, comm);
  return text;
}

}  // namespace

// The settings the checkpoint was written with against this run's, and the layout of the per-atom entry.
void FixLbmCouple::check_restart()
{
  Impl &m = *impl_;
  if (m.restart.pending->fluid) {
    lc::FluidFingerprint now;
    now.dx = m.config.dx;
    now.cells = m.host.cells;
    now.tau = m.host.time.tau;
    now.collision = m.config.collision;
    now.les = m.config.les.value_or(0.0);
    now.method = m.config.method;
    or_fail([&] { lc::check_same_fluid(m.restart.pending->settings, now, m.restart.pending->checkpoint); });
  }
  int differ = m.restart.columns_differ ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &differ, 1, MPI_INT, MPI_MAX, world);
  if (differ)
    fail(FLERR, "restart: the per-atom entry of this fix in the restart file has another layout (written by "
                "another version of the fix?): give the fix another ID to start the fluid from rest");
}

// The fluid of the restart file: its populations, the diagnostics, the step of the last fluid update and, for
// method mem, the mapping of that update.
void FixLbmCouple::continue_fluid()
{
  Impl &m = *impl_;
  const lc::RestartState &s = *m.restart.pending;
  or_fail([&] { m.fluid->load_checkpoint(s.checkpoint, s.lbm_steps); });
  m.diagnostics.restore(s.mass0, s.max_mach, s.mass_drift, s.momentum);
  m.progress.last_coupled = s.last_coupled;
  if (m.last.active()) {
    m.last.share();
    m.bridge.gather(*m.fluid, m.templates, &m.last);
    m.fluid->restore_last_mapping();
  }
  if (comm->me == 0)
    print(std::string("fix lbm_couple (id ") + id + "): the fluid continues from '" + s.checkpoint +
          "' at LBM step " + std::to_string(s.lbm_steps) + " (restart file '" + s.restart_file + "')\n");
}


/* ---------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Restart files. Global entry (rank 0 writes it): the state of
   core/coupling_restart.h; the fluid goes into a checkpoint named after
   the restart file (every rank writes its part). A fix read back before
   its first run writes the state it was given, with its checkpoint.
------------------------------------------------------------------------- */

void FixLbmCouple::write_restart(FILE *fp)
{
  Impl &m = *impl_;
  std::string name, error;
  if (comm->me == 0) {
    try {
      name = lc::path_of_open_file(fp);
    } catch (const lc::CouplingError &e) {
      error = e.what();
    }
  }
  error = text_of_rank0(world, error);
  if (!error.empty()) fail(FLERR, error.c_str());
  name = text_of_rank0(world, name);

  lc::RestartState s;
  if (m.restart.pending) {
    s = *m.restart.pending;
  } else {
    s.last_coupled = m.progress.last_coupled;
    s.restart_file = name;
    if (m.fluid) {
      s.fluid = true;
      s.checkpoint = lc::checkpoint_name(name);
      or_fail([&] { m.fluid->save_checkpoint(s.checkpoint); });
      s.lbm_steps = m.fluid->solver().time();
      s.mass0 = m.diagnostics.mass0();
      s.max_mach = m.diagnostics.max_mach();
      s.mass_drift = m.diagnostics.mass_drift();
      s.momentum = m.diagnostics.momentum();
      s.settings.dx = m.config.dx;
      s.settings.cells = m.host.lattice.cells;
      s.settings.tau = m.host.time.tau;
      s.settings.collision = m.config.collision;
      s.settings.les = m.config.les.value_or(0.0);
      s.settings.method = m.config.method;
      m.restart.file = name;
      m.fluid->set_restart_file(name);
    }
  }
  if (comm->me != 0) return;
  const std::vector<char> bytes = lc::pack_restart_state(s);
  const int n = static_cast<int>(bytes.size());
  fwrite(&n, sizeof(int), 1, fp);
  fwrite(bytes.data(), 1, bytes.size(), fp);
}

void FixLbmCouple::restart(char *buf)
{
  or_fail([&] { impl_->restart.pending = lc::unpack_restart_state(buf); });
  impl_->restart.file = impl_->restart.pending->restart_file;
}

// Per atom: the count (LIGGGHTS' convention), the held deposits, with method mem the last mapping's row.
int FixLbmCouple::pack_restart(int i, double *buf)
{
  const int n = maxsize_restart();
  buf[0] = n;
  impl_->bridge.pack_restart(i, buf + 1);
  impl_->last.pack_restart(i, buf + 1 + lc::AtomBridge::kColumns);
  return n;
}

void FixLbmCouple::unpack_restart(int nlocal, int nth)
{
  const double *row = atom->extra[nlocal];
  for (int k = 0; k < nth; k++) row += static_cast<int>(row[0]);
  if (static_cast<int>(row[0]) != maxsize_restart()) {
    impl_->restart.columns_differ = true;
    return;
  }
  impl_->bridge.unpack_restart(nlocal, row + 1);
  impl_->last.unpack_restart(nlocal, row + 1 + lc::AtomBridge::kColumns);
}

int FixLbmCouple::size_restart(int /*i*/)
{
  return maxsize_restart();
}

int FixLbmCouple::maxsize_restart()
{
  return 1 + lc::AtomBridge::kColumns + (impl_->last.active() ? impl_->last.values() : 0);
}

