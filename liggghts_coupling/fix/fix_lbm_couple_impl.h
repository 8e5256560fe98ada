#pragma once
// fix lbm_couple's state (FixLbmCouple::Impl), shared by fix_lbm_couple.cpp and fix_lbm_couple_restart.cpp;
// included by those two files only.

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
#include "fix/subdomain_cuts.h"
#include "fix/template_poses.h"


namespace lc = liggghts_coupling;

namespace LAMMPS_NS {

struct FixLbmCouple::Impl {
  Impl(LAMMPS *lmp, FixLbmCouple *fix) :
    templates(lmp, fix), bridge(lmp, fix->groupbit, config, bodies), last(lmp, fix, fix->groupbit),
    bed(lmp, fix->groupbit) {}

  lc::CouplingConfig config;  // the keywords (constructor)
  // What init() and setup() derive from LIGGGHTS' state.
  struct Host {
    lc::TimeStepping time;                          // init()
    std::array<lc::FaceBc, 6> faces;                // init()
    lc::Int3 cells{};                               // init()
    std::optional<std::array<double, 3>> gravity;   // init(): the sum of every fix gravity
    lc::LatticeDecomposition lattice;               // setup()
    std::optional<lc::BedLoad> bed_load;            // setup(): the group's buoyant weight against the lattice
    // setup_pre_exchange() of the first run, keyword balance: the busiest rank's estimated cost over the mean
    // with even cuts and with the cuts set
    std::optional<std::array<double, 2>> balance_load;
  } host;
  lc::MultisphereBodies bodies;                     // init(): body tag per atom, for the union of its spheres
  lc::TemplatePoses templates;                      // shape template (constructor)
  lc::AtomBridge bridge;
  lc::LastMapping last;                             // method mem: the atoms as the fluid last mapped them
  lc::BedOutputs bed;                               // profile file and the bed's global figures
  std::unique_ptr<lc::LubricationPairs> lubrication;  // lubrication yes: the pair and wall loads, every DEM step
  std::unique_ptr<lc::CoupledFluid> fluid;          // setup(), once
  lc::FluidDiagnostics diagnostics;
  lc::CouplingTimers timers;
  struct Progress {
    bool summary_printed = false;
    bigint last_coupled = -1;                       // DEM step of the last fluid update
  } progress;
  struct Restart {
    // From a restart file (restart()) until setup() continues the fluid; its per-atom entry had another layout.
    std::optional<lc::RestartState> pending;
    bool columns_differ = false;
    std::string file;                               // the last restart file written or read
  } restart;
};

// The LIGGGHTS-free parts throw CouplingError with the message; it becomes the fix's error.
template <class Action>
void FixLbmCouple::or_fail(Action &&action)
{
  try {
    action();
  } catch (const lc::CouplingError &e) {
    fail(FLERR, e.what());
  }
}

}  // namespace LAMMPS_NS
