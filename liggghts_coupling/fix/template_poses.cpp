/* ----------------------------------------------------------------------
   See template_poses.h.
------------------------------------------------------------------------- */

#include "fix/template_poses.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "memory.h"

#include "lbm/core/error.h"
#include "lbm/io/voxel_mask.h"

#include "core/coupling_error.h"
#include "core/number_text.h"
#include "core/rigid_fit.h"
#include "core/template_match.h"
#include "fix/multisphere_bodies.h"

namespace liggghts_coupling {

namespace {

// A clump fits a body when its spheres lie within this rms distance [cells] of the body's atoms.
const double kMisfitCells = 1e-3;

// Whether the spheres (centres y in some frame, radii r, in the clump's order) can be clump c's: the same number,
// radii within tol, and a rigid fit of c's centres onto y; the fit's rms is then in fit.
bool fits_clump(const ClumpFile &c, const std::vector<Vec3> &y, const std::vector<double> &r, double tol,
                RigidFit &fit)
{
  if (c.centres.size() != y.size()) return false;
  for (size_t k = 0; k < y.size(); k++)
    if (!(std::fabs(c.radii[k] - r[k]) <= tol)) return false;
  fit = fit_rigid(c.centres, y);
  return fit.rms <= tol;
}

std::string sphere_counts(const std::vector<ClumpFile> &clumps)
{
  std::string s;
  for (const ClumpFile &c : clumps)
    s += (s.empty() ? "" : ", ") + std::to_string(c.centres.size()) + " in " + c.path;
  return s;
}

// Fills pose[i] for the local atoms (owned and ghost) of the bodies this rank owns; other rows are left as they
// are. misfit: the largest rms distance [m] between the atoms and the fitted clump (and the largest radius
// difference) before a clump is rejected for a body. Returns an error message for a body no clump fits, or ""
// when all is well.
std::string owned_body_poses(LAMMPS_NS::LAMMPS *lmp, const MultisphereBodies &bodies,
                             const std::vector<ClumpFile> &clumps, double misfit, double **pose)
{
  LAMMPS_NS::Atom *atom = lmp->atom;
  struct Body {
    double xcm[3], quat[4];
    std::vector<int> atoms;  // local indices, owned and ghost (periodic images included)
  };
  std::map<long, Body> owned;
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) {
    const long b = bodies.body_of(i);
    if (b < 0) continue;
    auto it = owned.find(b);
    if (it == owned.end()) {
      Body body;
      if (!bodies.owned_frame(b, body.xcm, body.quat)) continue;
      it = owned.emplace(b, body).first;
    }
    it->second.atoms.push_back(i);
  }

  for (auto &entry : owned) {
    Body &b = entry.second;
    long first = atom->tag[b.atoms[0]], last = first;
    for (int i : b.atoms) {
      first = std::min<long>(first, atom->tag[i]);
      last = std::max<long>(last, atom->tag[i]);
    }
    // The atoms in the body frame, y_k = R(q)^T (x_k - x_cm), sphere k = tag - first.
    const std::array<double, 9> Q = rotation_matrix({b.quat[0], b.quat[1], b.quat[2], b.quat[3]});
    const size_t n = static_cast<size_t>(last - first + 1);
    std::vector<Vec3> y(n);
    std::vector<double> r(n);
    std::vector<bool> seen(n, false);
    for (int i : b.atoms) {
      const size_t k = static_cast<size_t>(atom->tag[i] - first);
      double d[3] = {atom->x[i][0] - b.xcm[0], atom->x[i][1] - b.xcm[1], atom->x[i][2] - b.xcm[2]};
      lmp->domain->minimum_image(d);
      for (int a = 0; a < 3; a++) y[k][a] = Q[a] * d[0] + Q[3 + a] * d[1] + Q[6 + a] * d[2];
      r[k] = atom->radius[i];
      seen[k] = true;
    }
    const std::string body = "keyword 'shape': body " + std::to_string(entry.first);
    if (std::count(seen.begin(), seen.end(), false) > 0)
      return body + " has no atom with some tag between its first " + std::to_string(first) + " and last " +
             std::to_string(last) + " on its owner: its atoms were not created together from one "
             "particletemplate/multisphere";

    int best = -1;
    RigidFit best_fit;
    for (size_t t = 0; t < clumps.size(); t++) {
      RigidFit fit;
      if (fits_clump(clumps[t], y, r, misfit, fit) && (best < 0 || fit.rms < best_fit.rms)) {
        best = static_cast<int>(t);
        best_fit = fit;
      }
    }
    if (best < 0)
      return body + " (" + std::to_string(n) + " spheres) matches no clump file of shape template (spheres: " +
             sphere_counts(clumps) + "): its spheres' radii or positions differ by more than " +
             brief(misfit) + " m; every body of the fix group must come from one of the clump files' "
             "particletemplate/multisphere";
    const Quat q = multiply({b.quat[0], b.quat[1], b.quat[2], b.quat[3]}, best_fit.q);
    double X[3];
    for (int a = 0; a < 3; a++)
      X[a] = b.xcm[a] + Q[3 * a] * best_fit.x[0] + Q[3 * a + 1] * best_fit.x[1] + Q[3 * a + 2] * best_fit.x[2];
    for (int i : b.atoms) {
      pose[i][0] = 1.0;
      for (int a = 0; a < 3; a++) pose[i][1 + a] = X[a];
      for (int a = 0; a < 4; a++) pose[i][4 + a] = q[a];
      pose[i][8] = best;
    }
  }
  return "";
}

// "" when no body could fit two of the clumps within misfit [m]; otherwise a message naming the two files.
std::string distinct_clumps(const std::vector<ClumpFile> &clumps, double misfit)
{
  for (size_t a = 0; a < clumps.size(); a++)
    for (size_t b = a + 1; b < clumps.size(); b++) {
      RigidFit fit;
      if (fits_clump(clumps[a], clumps[b].centres, clumps[b].radii, 2 * misfit, fit))
        return "keyword 'shape': the clump files " + clumps[a].path + " and " + clumps[b].path +
               " describe the same clump (spheres of the same radii, positions within " + brief(fit.rms) +
               " m after a rigid motion): a body could not tell which template it is";
    }
  return "";
}

}  // namespace

/* ---------------------------------------------------------------------- */

TemplatePoses::TemplatePoses(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::Fix *owner) : Pointers(lmp), owner_(owner) {}

TemplatePoses::~TemplatePoses()
{
  memory->destroy(pose_);
}

/* ---------------------------------------------------------------------- */

void TemplatePoses::load(const CouplingConfig &c)
{
  dx_ = c.dx;
  misfit_ = kMisfitCells * c.dx;
  for (const TemplateFiles &files : c.templates) {
    clumps_.push_back(read_clump_file(files.clump));
    const ClumpFile &clump = clumps_.back();
    try {
      const lbm::VoxelMask mask = lbm::read_voxel_mask(files.voxels);
      shapes_.emplace_back(mask, c.dx, clump.origin);
    } catch (const lbm::Error &e) {
      throw CouplingError(std::string("keyword 'shape': ") + e.what());
    }
    check_template_matches_clump(shapes_.back(), clump, c.dx, files.voxels);
    std::vector<std::array<double, 3>> centres;  // [cells]
    for (const std::array<double, 3> &x : clump.centres) centres.push_back({x[0] / c.dx, x[1] / c.dx, x[2] / c.dx});
    reach_ = std::max(reach_, shapes_.back().farthest_from(centres) * c.dx);
  }
  const std::string m = distinct_clumps(clumps_, misfit_);
  if (!m.empty()) throw CouplingError(m);
}

/* ---------------------------------------------------------------------- */

void TemplatePoses::check(const MultisphereBodies &bodies) const
{
  if (!bodies.active())
    throw CouplingError("keyword 'shape': template needs fix multisphere: the voxel template is the shape of "
                        "multisphere bodies");
  for (const lbm::TemplateShape &shape : shapes_)
    for (int d = 0; d < 3; d++)
      if (domain->periodicity[d] && 2 * shape.reach() * dx_ >= domain->prd[d])
        throw CouplingError("keyword 'shape': a voxel template reaches farther than half the periodic box from "
                            "its centre: use a larger box");
}

/* ---------------------------------------------------------------------- */

void TemplatePoses::share(const MultisphereBodies &bodies)
{
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < kValues; k++) pose_[i][k] = 0.0;
  std::string m = owned_body_poses(lmp, bodies, clumps_, misfit_, pose_);
  // A body that does not fit is seen by its owner only: its message goes to every rank.
  int bad = m.empty() ? comm->nprocs : comm->me;
  MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_INT, MPI_MIN, world);
  if (bad < comm->nprocs) {
    int n = static_cast<int>(m.size());
    MPI_Bcast(&n, 1, MPI_INT, bad, world);
    m.resize(n);
    MPI_Bcast(&m[0], n, MPI_CHAR, bad, world);
    throw CouplingError(m);
  }
  communicating_ = true;
  comm->reverse_comm_fix(owner_);
  communicating_ = false;
  comm->forward_comm_fix(owner_);
}

/* ---------------------------------------------------------------------- */

bool TemplatePoses::set_pose(const double *s, const double *x, lbm::Particle &p, const lbm::Units &u,
                             const lbm::LocalGrid &g) const
{
  if (s[0] == 0) {
    char m[200];
    snprintf(m, sizeof(m), "fix lbm_couple: shape template: atom %ld of body %ld has no pose: its body's owner "
             "does not see it (internal error)", p.id, p.body);
    error->one(FLERR, m);
  }
  p.shape = static_cast<int>(s[8]);
  const double reach = shapes_[p.shape].reach();
  p.pose.R = rotation_matrix({s[4], s[5], s[6], s[7]});
  bool overlaps = true;
  for (int d = 0; d < 3; d++) {
    double X = s[1 + d];
    if (domain->periodicity[d]) X += domain->prd[d] * std::nearbyint((x[d] - X) / domain->prd[d]);
    p.pose.x[d] = u.length_to_lattice(X - domain->boxlo[d]);
    overlaps = overlaps && p.pose.x[d] + reach > g.offset[d] - 1 && p.pose.x[d] - reach < g.offset[d] + g.size[d] + 1;
  }
  return overlaps;
}

/* ---------------------------------------------------------------------- */

void TemplatePoses::grow(int nmax)
{
  if (active()) memory->grow(pose_, nmax, kValues, "lbm_couple:pose");
}

// Reverse: a ghost's row, when its body's owner set it, is copied to the owned atom (every image carries the
// same values).
int TemplatePoses::pack_reverse(int n, int first, double *buf) const
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < kValues; k++) buf[m++] = pose_[i][k];
  return kValues;
}

void TemplatePoses::unpack_reverse(int n, const int *list, const double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++, m += kValues)
    if (buf[m] > 0)
      for (int k = 0; k < kValues; k++) pose_[list[i]][k] = buf[m + k];
}

// Forward: the rows of the owned atoms to their ghosts.
int TemplatePoses::pack_forward(int n, const int *list, double *buf) const
{
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < kValues; k++) buf[m++] = pose_[list[i]][k];
  return kValues;
}

void TemplatePoses::unpack_forward(int n, int first, const double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < kValues; k++) pose_[i][k] = buf[m++];
}

double TemplatePoses::memory_usage() const
{
  return pose_ ? static_cast<double>(atom->nmax) * kValues * sizeof(double) : 0.0;
}

}  // namespace liggghts_coupling
