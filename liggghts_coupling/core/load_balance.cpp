#include "core/load_balance.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "core/coupling_error.h"

namespace liggghts_coupling {

// Per covered cell and LBM step on top of the plain update (scripts/bench-couple --scene suspension bed small
// --method psm mem, 1 rank, idle machine, 2026-12-24 16:14 UTC; the plain update 28-37 ns): psm's mapping and
// solid cells 136-242 ns, 3.7-6.5 plain updates (the bed's spheres at rest reuse the cell cache: the low end);
// mem's mapping and links per cell a sphere holds 206-409 ns, 7.1-14.0 plain updates.
double covered_cell_cost(Method method) { return method == Method::mem ? 10.0 : 5.0; }

std::vector<double> covered_per_plane(int planes, bool periodic, const std::vector<SphereExtent>& spheres) {
  constexpr double kPi = 3.14159265358979323846;
  std::vector<double> covered(planes, 0.0);
  for (const SphereExtent& s : spheres) {
    const int lo = static_cast<int>(std::floor(s.centre - s.radius));
    const int hi = static_cast<int>(std::ceil(s.centre + s.radius));
    for (int k = lo; k <= hi; ++k) {
      const double dz = k + 0.5 - s.centre, area = kPi * (s.radius * s.radius - dz * dz);
      if (area <= 0) continue;
      const int plane = periodic ? ((k % planes) + planes) % planes : k;
      if (plane >= 0 && plane < planes) covered[plane] += area;
    }
  }
  return covered;
}

std::vector<int> balanced_cuts(const std::vector<double>& plane_cost, int parts) {
  const int planes = static_cast<int>(plane_cost.size());
  std::vector<double> cumulative(planes + 1, 0.0);
  std::partial_sum(plane_cost.begin(), plane_cost.end(), cumulative.begin() + 1);
  std::vector<int> cuts;
  for (int k = 1; k < parts; ++k) {
    const double target = cumulative.back() * k / parts;
    // the plane boundary nearest the target, between the previous cut + 1 and the planes the parts after it need
    int c = static_cast<int>(std::lower_bound(cumulative.begin(), cumulative.end(), target) - cumulative.begin());
    if (c > 0 && target - cumulative[c - 1] < cumulative[c] - target) --c;
    const int first = cuts.empty() ? 1 : cuts.back() + 1;
    cuts.push_back(std::clamp(c, first, planes - (parts - k)));
  }
  return cuts;
}

std::vector<int> cuts_from_fractions(const std::vector<double>& fractions, int planes, int parts) {
  if (static_cast<int>(fractions.size()) != parts - 1)
    throw CouplingError("keyword 'balance': " + std::to_string(fractions.size()) + " fraction(s) given for " +
                        std::to_string(parts) + " processors along the axis; give " + std::to_string(parts - 1) +
                        " (or auto)");
  std::vector<int> cuts;
  int previous = 0;
  for (double f : fractions) {
    const int c = static_cast<int>(std::lround(f * planes));
    if (c <= previous || c >= planes)
      throw CouplingError("keyword 'balance': the cut at fraction " + std::to_string(f) + " leaves a processor no " +
                          "lattice plane of the " + std::to_string(planes) + " along the axis");
    cuts.push_back(previous = c);
  }
  return cuts;
}

double imbalance(const std::vector<double>& plane_cost, const std::vector<int>& inner_cuts) {
  std::vector<int> edges{0};
  edges.insert(edges.end(), inner_cuts.begin(), inner_cuts.end());
  edges.push_back(static_cast<int>(plane_cost.size()));
  double worst = 0, total = 0;
  for (std::size_t k = 0; k + 1 < edges.size(); ++k) {
    const double part = std::accumulate(plane_cost.begin() + edges[k], plane_cost.begin() + edges[k + 1], 0.0);
    worst = std::max(worst, part);
    total += part;
  }
  return total > 0 ? worst * (edges.size() - 1) / total : 1.0;
}

}  // namespace liggghts_coupling
