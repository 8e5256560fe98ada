#pragma once
// Where the ranks' subdomains are cut along one axis (keyword balance): evenly by LIGGGHTS' default, at given
// fractions, or (auto) where the estimated cost of an LBM step is the same on each side. No LIGGGHTS type here;
// fix/subdomain_cuts.h applies the cuts to LIGGGHTS, whose subdomains the lattice blocks follow.
//
// Cost model of an LBM step (scripts/bench-couple, docs/coupling_measurements.md): every cell one plain update, a
// cell covered by a particle covered_cell_cost(method) more (the mapping, the solid operator or the bounce-back
// links, the force sums). A bed in the lower part of a column thus loads the lower ranks several times more than
// the upper ones under even cuts.
#include <array>
#include <vector>

#include "core/coupling_config.h"

namespace liggghts_coupling {

// Extra cost of a covered cell in plain cell updates, per method (psm, mem).
double covered_cell_cost(Method method);

// A sphere along the axis: its centre and radius in cells (lattice coordinates, 0 at the box's lower face).
struct SphereExtent {
  double centre, radius;
};

// The covered cells of each of `planes` lattice planes along the axis: a sphere's cross-section
// pi (r^2 - (z - c)^2) at the plane's centre z; with periodic, a sphere across a face counts on both sides.
std::vector<double> covered_per_plane(int planes, bool periodic, const std::vector<SphereExtent>& spheres);

// The parts - 1 inner cuts (plane indices, increasing, every part at least one plane) at which the cumulative
// cost of the planes first reaches k / parts of the total, k = 1 ... parts - 1.
std::vector<int> balanced_cuts(const std::vector<double>& plane_cost, int parts);

// The inner cuts round(f_k planes) of the given fractions. Throws CouplingError naming the keyword when their count
// is not parts - 1 or a part would get no plane.
std::vector<int> cuts_from_fractions(const std::vector<double>& fractions, int planes, int parts);

// The cost share of the most loaded part over the mean: 1 when even (for the set-up summary).
double imbalance(const std::vector<double>& plane_cost, const std::vector<int>& inner_cuts);

}  // namespace liggghts_coupling
