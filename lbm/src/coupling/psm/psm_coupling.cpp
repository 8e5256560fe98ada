// Mapping of particles to the cells of one rank (see lbm/coupling/psm/psm_coupling.h).
#include <algorithm>

#include <mpi.h>

#include "coupling/psm/make_sweeps_psm.h"
#include "coupling/psm/sphere_cell_cache.h"
#include "lbm/core/error.h"
#include "lbm/coupling/psm/psm_coupling.h"
#include "lbm/coupling/psm/psm_weighting.h"

namespace lbm {

namespace {
// The local indices c of a covered cell; false when it is not in the interior of grid.
bool interior_cell(const LocalGrid& grid, const CellCoverage& cc, Int3& c) {
  for (int d = 0; d < 3; ++d) {
    c[d] = static_cast<int>(cc.centre[d] - 0.5) - grid.offset[d];
    if (c[d] < 0 || c[d] >= grid.size[d]) return false;
  }
  return true;
}
}  // namespace

PsmCoupling::PsmCoupling(const PsmOptions& options) : options_(options) {
  if (options_.subcells < 0 || options_.subcells > 64)
    throw Error("PSM: subcells = " + std::to_string(options_.subcells) +
                " must be 0 (closed-form estimate) or 1..64 samples per axis");
  sphere_cells_ = std::make_unique<SphereCellCache>(options_.subcells);
}

PsmCoupling::~PsmCoupling() = default;

void PsmCoupling::map(const LocalGrid& grid, double tau) {
  const double t0 = MPI_Wtime();
  // The free spheres' cells first: when none changed, nor anything else cover_ was built from, it stands.
  bool changed = !sphere_cells_->start(grid, particles_.size());
  bool bodies = false, templates = false;
  for (std::size_t n = 0; n < particles_.size(); ++n) {
    const Particle& p = particles_[n];
    if (!(p.radius > 0) || p.body >= 0) {
      if (p.radius > 0) (p.shape >= 0 ? templates : bodies) = true;  // mapped as unions or templates below
      changed = sphere_cells_->skip(n) || changed;
      continue;
    }
    changed = sphere_cells_->update(n, p) || changed;
  }
  changed = changed || bodies || templates || mapped_bodies_ || tau != mapped_tau_ ||
            particles_.size() != mapped_particles_ || mapped_cells_ != grid.padded_cells();
  ft_.assign(6 * particles_.size(), 0.0);
  if (!changed) {
    view_ = {slot_.data(), cover_.data(), particles_.data(), ft_.data()};
    map_seconds_ += MPI_Wtime() - t0;
    return;
  }
  mapped_tau_ = tau;
  mapped_particles_ = particles_.size();
  mapped_bodies_ = bodies || templates;

  const std::size_t padded = grid.padded_cells();
  if (mapped_cells_ != padded) {
    slot_.assign(padded, -1);
    mapped_cells_ = padded;
  } else {
    for (const std::int32_t k : covered_index_) slot_[k] = -1;  // only the cells covered last time need resetting
  }
  // Entered anew; the entries of the last mapping are overwritten in place (cheaper than new ones).
  covered_ = 0;
  for (std::size_t n = 0; n < particles_.size(); ++n) {
    const Particle& p = particles_[n];
    if (!(p.radius > 0) || p.body >= 0) continue;
    sphere_cells_->for_each_covered(n, [&](int gx, int gy, int gz, double eps) {
      add_coverage(grid, gx, gy, gz, static_cast<int>(n), eps);
    });
  }
  if (bodies) map_bodies(grid);
  if (templates) map_templates(grid);
  cover_.resize(covered_);
  cover_eps_.resize(covered_);
  covered_index_.resize(covered_);

  // Weights: the total fraction is capped at 1 and weighted once, B(eps_total); each particle gets the share of
  // its own fraction, so overlapping particles split the cell's force by coverage.
  for (std::size_t s = 0; s < cover_.size(); ++s) {
    CellCoverage& cc = cover_[s];
    CellFractions& e = cover_eps_[s];
    double sum = 0;
    for (int m = 0; m < cc.count; ++m) sum += e[m];
    const double eps = std::min(1.0, sum);
    if (sum > 1.0)
      for (int m = 0; m < cc.count; ++m) e[m] /= sum;
    const double B = psm_weight(options_.weighting, eps, tau);
    for (int m = 0; m < cc.count; ++m) cc.B[m] = B * e[m] / eps;  // the e[m] now sum to eps
  }
  view_ = {slot_.data(), cover_.data(), particles_.data(), ft_.data()};
  map_seconds_ += MPI_Wtime() - t0;
}

kernel::Sweeps PsmCoupling::make_sweeps(const FluidConfig& cfg) {
  return kernel::make_sweeps_psm(cfg, options_.solid_operator, &view_);
}

void PsmCoupling::add_coverage(const LocalGrid& grid, int gx, int gy, int gz, int n, double eps) {
  const Int3 lo = grid.offset;
  const std::size_t k = grid.index(gx - lo[0], gy - lo[1], gz - lo[2]);
  std::int32_t& s = slot_[k];
  if (s < 0) {
    s = static_cast<std::int32_t>(covered_);
    if (covered_ == cover_.size()) {
      cover_.emplace_back();
      cover_eps_.emplace_back();
      covered_index_.emplace_back();
    }
    CellCoverage& fresh = cover_[covered_];
    fresh.centre = {gx + 0.5, gy + 0.5, gz + 0.5};
    fresh.count = 0;
    covered_index_[covered_] = static_cast<std::int32_t>(k);
    ++covered_;
  }
  CellCoverage& cc = cover_[s];
  CellFractions& e = cover_eps_[s];
  if (cc.count < kMaxParticlesPerCell) {
    cc.particle[cc.count] = n;
    e[cc.count] = eps;
    ++cc.count;
  } else {  // keep the largest fractions
    const int m = static_cast<int>(std::min_element(e.begin(), e.end()) - e.begin());
    if (eps > e[m]) {
      cc.particle[m] = n;
      e[m] = eps;
    }
  }
}

std::vector<double> PsmCoupling::solid_fraction(const LocalGrid& grid) const {
  std::vector<double> eps(grid.interior_cells(), 0.0);
  for (std::size_t k = 0; k < cover_.size(); ++k) {
    const CellCoverage& cc = cover_[k];
    Int3 c{};
    if (!interior_cell(grid, cc, c)) continue;
    double s = 0;
    for (int m = 0; m < cc.count; ++m) s += cover_eps_[k][m];
    eps[grid.interior_index(c[0], c[1], c[2])] = std::min(1.0, s);
  }
  return eps;
}

std::vector<double> PsmCoupling::solid_moments(const LocalGrid& grid) const {
  std::vector<double> vm(4 * particles_.size(), 0.0);
  for (std::size_t k = 0; k < cover_.size(); ++k) {
    const CellCoverage& cc = cover_[k];
    Int3 c{};
    if (!interior_cell(grid, cc, c)) continue;
    for (int m = 0; m < cc.count; ++m) {
      const int n = cc.particle[m];
      const double e = cover_eps_[k][m];
      double* out = &vm[4 * n];
      out[0] += e;
      for (int d = 0; d < 3; ++d) out[1 + d] += e * (cc.centre[d] - particles_[n].x[d]);
    }
  }
  return vm;
}

}  // namespace lbm
