/* ----------------------------------------------------------------------
   The keyword balance applied to LIGGGHTS: the split fractions of its
   processor grid along one axis (comm->uniform off), its subdomains set
   again and the atoms moved to their new owners, before the first run's
   exchange of atoms. The lattice blocks follow LIGGGHTS' subdomains
   (host_decomposition), so the fluid is cut at the same planes.
------------------------------------------------------------------------- */

#ifndef LMP_LBM_SUBDOMAIN_CUTS_H
#define LMP_LBM_SUBDOMAIN_CUTS_H

#include <vector>

#include "core/coupling_config.h"
#include "core/lattice_decomposition.h"

namespace LAMMPS_NS {
class LAMMPS;
}  // namespace LAMMPS_NS

namespace liggghts_coupling {

struct SubdomainCuts {
  int axis = -1;            // -1: LIGGGHTS' own cuts (also with one processor along the axis)
  bool automatic = false;
  std::vector<int> cuts;    // inner cuts in lattice planes along the axis
  double imbalance_even = 1, imbalance = 1;  // estimated cost of the most loaded rank over the mean (load_balance.h)
};

// The cuts of `balance` for the atoms of groupbit (none with one processor along the axis) (auto: their covered cells per plane; the estimate is made for
// even cuts too, for the summary), set as LIGGGHTS' split fractions cut / planes. Collective. Throws
// CouplingError for fractions that do not fit the processor grid or the lattice.
SubdomainCuts apply_balance(LAMMPS_NS::LAMMPS *lmp, int groupbit, const CouplingConfig &c, const Int3 &cells);

}  // namespace liggghts_coupling

#endif
