#include "fix/subdomain_cuts.h"

#include <mpi.h>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "irregular.h"
#include "lammps.h"

#include "core/load_balance.h"

namespace liggghts_coupling {

namespace {

// Each plane's cost in plain cell updates: its cells, and the covered ones covered_cell_cost(method) more (summed
// over the ranks' atoms).
std::vector<double> plane_costs(LAMMPS_NS::LAMMPS *lmp, int groupbit, const CouplingConfig &c, const Int3 &cells,
                                int axis)
{
  const LAMMPS_NS::Atom *atom = lmp->atom;
  const LAMMPS_NS::Domain *domain = lmp->domain;
  std::vector<SphereExtent> spheres;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit)
      spheres.push_back({(atom->x[i][axis] - domain->boxlo[axis]) / c.dx, atom->radius[i] / c.dx});
  const int planes = cells[axis];
  std::vector<double> covered = covered_per_plane(planes, domain->periodicity[axis], spheres);
  MPI_Allreduce(MPI_IN_PLACE, covered.data(), planes, MPI_DOUBLE, MPI_SUM, lmp->world);
  const double plane_cells = static_cast<double>(cells[0]) * cells[1] * cells[2] / planes;
  std::vector<double> cost(planes);
  for (int k = 0; k < planes; k++) cost[k] = plane_cells + covered_cell_cost(c.method) * covered[k];
  return cost;
}

}  // namespace

std::optional<std::array<double, 2>> apply_balance(LAMMPS_NS::LAMMPS *lmp, int groupbit, const CouplingConfig &c,
                                                   const Int3 &cells)
{
  const int axis = c.balance.axis, planes = cells[axis];
  LAMMPS_NS::Comm *comm = lmp->comm;
  const int parts = comm->procgrid[axis];
  if (parts == 1) return std::nullopt;  // nothing to cut: the same script runs on one rank
  const std::vector<double> cost = plane_costs(lmp, groupbit, c, cells, axis);
  std::vector<double> even(parts - 1);
  for (int k = 1; k < parts; k++) even[k - 1] = static_cast<double>(k) / parts;
  const std::vector<int> cuts =
      c.balance.automatic ? balanced_cuts(cost, parts) : cuts_from_fractions(c.balance.fractions, planes, parts);

  double *split = axis == 0 ? comm->xsplit : axis == 1 ? comm->ysplit : comm->zsplit;
  for (int k = 1; k < parts; k++) split[k] = static_cast<double>(cuts[k - 1]) / planes;
  comm->uniform = 0;
  // as LIGGGHTS' own re-partitioning does: atoms into the box, the new subdomains, each atom to its owner (it may
  // now lie several subdomains away, beyond the reach of the run's exchange with the neighbours)
  lmp->domain->pbc();
  lmp->domain->set_local_box();
  LAMMPS_NS::Irregular irregular(lmp);
  irregular.migrate_atoms();
  return std::array<double, 2>{imbalance(cost, cuts_from_fractions(even, planes, parts)), imbalance(cost, cuts)};
}

}  // namespace liggghts_coupling
