/* ----------------------------------------------------------------------
   The keyword balance applied to LIGGGHTS: the split fractions of its
   processor grid along one axis (comm->uniform off), its subdomains set
   again and the atoms moved to their new owners, before the first run's
   exchange of atoms. The lattice blocks follow LIGGGHTS' subdomains
   (host_decomposition), so the fluid is cut at the same planes.
------------------------------------------------------------------------- */

#ifndef LMP_LBM_SUBDOMAIN_CUTS_H
#define LMP_LBM_SUBDOMAIN_CUTS_H

#include <array>
#include <optional>

#include "core/coupling_config.h"
#include "core/lattice_decomposition.h"

namespace LAMMPS_NS {
class LAMMPS;
}  // namespace LAMMPS_NS

namespace liggghts_coupling {

// Sets the cuts of `balance` as LIGGGHTS' split fractions cut / planes (auto: from the covered cells per plane of
// the atoms of groupbit). Returns the estimated cost of the most loaded rank over the mean (load_balance.h) with
// even cuts and with the cuts set, for the summary; empty with one processor along the axis (nothing is cut).
// Collective. Throws CouplingError for fractions that do not fit the processor grid or the lattice.
std::optional<std::array<double, 2>> apply_balance(LAMMPS_NS::LAMMPS *lmp, int groupbit, const CouplingConfig &c,
                                                   const Int3 &cells);

}  // namespace liggghts_coupling

#endif
