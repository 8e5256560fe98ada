#include "lbm/core/solver.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

#include "boundary/boundary_links.h"
#include "core/population_storage.h"
#include "kernels/cell_moments.h"
#include "kernels/make_sweeps.h"
#include "lbm/core/d3q19.h"
#include "lbm/coupling/particle_coupling.h"
#include "parallel/halo_exchange.h"

namespace lbm {

using namespace d3q19;

namespace {
// Which condition acts on a link that leaves through an edge of two faces. A velocity inlet wins, so that it
// injects exactly rho0 u A whatever its neighbours; then walls (no slip at the corners of a lid or an outlet).
int edge_precedence(FaceType t) {
  switch (t) {
    case FaceType::Velocity: return 5;
    case FaceType::Wall: return 4;
    case FaceType::MovingWall: return 3;
    case FaceType::Pressure: return 2;
    case FaceType::Outflow: return 1;
    case FaceType::Periodic: return 0;
  }
  return 0;
}
}  // namespace

struct Solver::Impl {
  kernel::Sweeps sweeps;
  kernel::SweepArgs args;
  std::vector<kernel::Interval> intervals;
  std::unique_ptr<HaloExchange> halo;
  std::unique_ptr<BoundaryLinks> links;
  std::function<bool(int, int, int)> is_solid;   // global indices, wrapped on periodic axes
  std::function<void()> refresh_ghosts;          // forward halo exchange and boundary-link fill
  const std::int32_t* coupling_solid = nullptr;  // the coupling's solid_cells() at its last mapping
};

Solver::Solver(MPI_Comm comm, const Decomposition& dec, const FluidConfig& cfg)
    : comm_(comm), dec_(dec), cfg_(cfg), impl_(std::make_unique<Impl>()) {
  cfg_.validate();
  int nranks = 0;
  MPI_Comm_size(comm, &nranks);
  MPI_Comm_rank(comm, &rank_);
  dec_.validate(nranks);
  for (int axis = 0; axis < 3; ++axis)
    if (dec_.periodic[axis] != (cfg_.faces[2 * axis].type == FaceType::Periodic))
      throw Error(std::string("axis ") + "xyz"[axis] + ": the decomposition says " +
                  (dec_.periodic[axis] ? "periodic" : "not periodic") + " but face " + face_name(2 * axis) +
                  " is " + to_string(cfg_.faces[2 * axis].type));
  pos_ = dec_.position_of(rank_);
  grid_ = dec_.local_grid(comm, pos_);
  if (cfg_.precision == Precision::Float) f_.emplace<AlignedVector<float>>(Q * grid_.stride(), 0.0f);
  else f_.emplace<AlignedVector<double>>(Q * grid_.stride(), 0.0);
  solid_.assign(grid_.padded_cells(), 0);
  impl_->sweeps = kernel::make_sweeps(cfg_);
  impl_->halo = std::make_unique<HaloExchange>(dec_, pos_, grid_);
  const std::ptrdiff_t px = static_cast<std::ptrdiff_t>(grid_.px()), pxy = px * static_cast<std::ptrdiff_t>(grid_.py());
  for (int i = 0; i < Q; ++i) impl_->args.offset[i] = cx[i] + cy[i] * px + cz[i] * pxy;
  impl_->args.stride = grid_.stride();
  impl_->args.intervals = &impl_->intervals;
  impl_->is_solid = [](int, int, int) { return false; };
  impl_->refresh_ghosts = [this] {
    std::visit([&](auto& f) {
      impl_->halo->forward(f.data());
      impl_->links->fill(f.data());
    }, f_);
  };
  rebuild_links();
  initialise_uniform(1.0, {0, 0, 0});
}

Solver::~Solver() = default;

const std::string& Solver::sweep_name() const { return impl_->sweeps.name; }

void Solver::set_solid(const std::function<bool(int, int, int)>& is_solid) {
  impl_->is_solid = is_solid;
  rebuild_links();
}

void Solver::rebuild_links() {
  const Int3 n = grid_.size, off = grid_.offset, g = grid_.global;
  // Classify every padded cell: outside a non-periodic face, or (wrapped) solid or fluid.
  auto classify = [&](int x, int y, int z) {
    Int3 c{x + off[0], y + off[1], z + off[2]};
    int face = -1;
    for (int axis = 2; axis >= 0; --axis) {  // at an edge of two faces the lower axis wins
      if (c[axis] >= 0 && c[axis] < g[axis]) continue;
      if (dec_.periodic[axis]) c[axis] = (c[axis] + g[axis]) % g[axis];
      else face = 2 * axis + (c[axis] < 0 ? 0 : 1);
    }
    if (face >= 0) {
      // At an edge between two faces the one with the higher precedence acts (see edge_precedence).
      for (int axis = 0; axis < 3; ++axis) {
        const int cc = c[axis];
        if (!dec_.periodic[axis] && (cc < 0 || cc >= g[axis])) {
          const int f = 2 * axis + (cc < 0 ? 0 : 1);
          if (edge_precedence(cfg_.faces[f].type) > edge_precedence(cfg_.faces[face].type)) face = f;
        }
      }
      return static_cast<CellKind>(static_cast<int>(CellKind::Face0) + face);
    }
    return impl_->is_solid(c[0], c[1], c[2]) ? CellKind::Solid : CellKind::Fluid;
  };
  for (int z = -1; z <= n[2]; ++z)
    for (int y = -1; y <= n[1]; ++y)
      for (int x = -1; x <= n[0]; ++x) solid_[grid_.index(x, y, z)] = classify(x, y, z) != CellKind::Fluid;
  impl_->links = std::make_unique<BoundaryLinks>(grid_, cfg_.faces, classify);
  // Runs of consecutive fluid cells along x: the sweeps visit only these.
  impl_->intervals.clear();
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0];) {
        if (solid_[grid_.index(x, y, z)]) {
          ++x;
          continue;
        }
        int len = 0;
        while (x + len < n[0] && !solid_[grid_.index(x + len, y, z)]) ++len;
        impl_->intervals.push_back({grid_.index(x, y, z), len});
        x += len;
      }
}

void Solver::initialise(const std::function<void(int, int, int, double&, std::array<double, 3>&)>& field) {
  const Int3 n = grid_.size, off = grid_.offset;
  const std::size_t s = grid_.stride();
  std::visit([&](auto& f) {
    using Real = typename std::decay_t<decltype(f)>::value_type;
    for (int z = -1; z <= n[2]; ++z)
      for (int y = -1; y <= n[1]; ++y)
        for (int x = -1; x <= n[0]; ++x) {
          double rho = 1.0;
          std::array<double, 3> u{0, 0, 0};
          const std::size_t k = grid_.index(x, y, z);
          const bool inside = x >= 0 && y >= 0 && z >= 0 && x < n[0] && y < n[1] && z < n[2];
          if (inside && !solid_[k]) field(x + off[0], y + off[1], z + off[2], rho, u);
          // Stored populations are those of u - F/(2 rho), so that the measured velocity is u.
          for (int a = 0; a < 3; ++a) u[a] -= 0.5 * cfg_.body_force[a] / rho;
          const double usq = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
          for (int i = 0; i < Q; ++i) {
            const double cu = cx[i] * u[0] + cy[i] * u[1] + cz[i] * u[2];
            f[i * s + k] = store<Real>(w[i] * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - 1.5 * usq), i);
          }
        }
  }, f_);
  time_ = 0;
}

void Solver::initialise_uniform(double rho, const std::array<double, 3>& u) {
  initialise([&](int, int, int, double& r, std::array<double, 3>& v) {
    r = rho;
    v = u;
  });
}

void Solver::step() {
  double* const f64 = cfg_.precision == Precision::Double ? populations() : nullptr;
  const CouplingStep cs{grid_, cfg_, solid_.data(), f64, parity() == 1, impl_->refresh_ghosts};
  if (coupling_) {
    coupling_->before_sweep(cs);
    impl_->coupling_solid = coupling_->solid_cells();
  }
  std::visit([&](auto& f) {
    impl_->args.f = f.data();
    if (parity() == 0) {
      impl_->sweeps.even(impl_->args);
      impl_->halo->forward(f.data());
      impl_->links->fill(f.data());
    } else {
      impl_->sweeps.odd(impl_->args);
      impl_->halo->reverse(f.data());
      impl_->links->finish(f.data());
    }
  }, f_);
  if (coupling_) coupling_->after_sweep(cs);
  ++time_;
  if (cfg_.diagnostics_every > 0 && time_ % cfg_.diagnostics_every == 0) last_diagnostics_ = check_stability();
}

void Solver::run(long steps) {
  for (long s = 0; s < steps; ++s) step();
}

namespace {
// The data of the alternative of f that holds Real, or an error naming the precision it holds.
template <class Real, class Storage>
auto* stored(Storage& f, Precision p) {
  if (auto* v = std::get_if<AlignedVector<Real>>(&f)) return v->data();
  throw Error(std::string("the populations are stored in ") + to_string(p) + " precision, not in " +
              to_string(precision_of<Real>()));
}
}  // namespace

double* Solver::populations() { return stored<double>(f_, cfg_.precision); }
const double* Solver::populations() const { return stored<double>(f_, cfg_.precision); }
float* Solver::populations_float() { return stored<float>(f_, cfg_.precision); }
const float* Solver::populations_float() const { return stored<float>(f_, cfg_.precision); }

void Solver::restore(long time) {
  time_ = time;
  // The odd sweep needs the neighbours' post-collision values and the boundary fill.
  if (parity() == 1) impl_->refresh_ghosts();
}

void Solver::moments(int x, int y, int z, double& rho, std::array<double, 3>& u) const {
  // Natural state: slot i holds f_i. Swapped state (after an even sweep): slot i holds f*_inv(i), whose
  // momentum is that of f plus the force F; both give rho u = sum f c + F/2.
  const bool natural = parity() == 0;
  std::array<double, 3> j;
  const std::size_t k = grid_.index(x, y, z);
  std::visit([&](const auto& f) { cell_moments(f.data(), grid_.stride(), k, natural ? 1.0 : -1.0, rho, j); }, f_);
  const double shift = natural ? 0.5 : -0.5;
  for (int a = 0; a < 3; ++a) u[a] = (j[a] + shift * cfg_.body_force[a]) / rho;
}

void Solver::macroscopic(std::vector<double>& rho, std::vector<double>& u) const {
  const Int3 n = grid_.size;
  rho.assign(grid_.interior_cells(), 1.0);
  u.assign(3 * grid_.interior_cells(), 0.0);
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x) {
        if (is_solid(x, y, z)) continue;
        const std::size_t m = grid_.interior_index(x, y, z);
        std::array<double, 3> v;
        moments(x, y, z, rho[m], v);
        for (int a = 0; a < 3; ++a) u[3 * m + a] = v[a];
      }
}

std::vector<std::uint8_t> Solver::solid_mask() const {
  const Int3 n = grid_.size;
  std::vector<std::uint8_t> mask(grid_.interior_cells());
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x) mask[grid_.interior_index(x, y, z)] = is_solid(x, y, z) ? 1 : 0;
  return mask;
}

Diagnostics Solver::diagnostics() const {
  Diagnostics d;
  const Int3 n = grid_.size, off = grid_.offset;
  long bad = -1, fastest = -1;  // global linear index of the first non-finite / the fastest cell
  double max_u2 = 0;
  auto global_index = [&](int x, int y, int z) {
    return (long(z + off[2]) * grid_.global[1] + (y + off[1])) * grid_.global[0] + (x + off[0]);
  };
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x) {
        if (is_solid(x, y, z)) continue;
        double rho;
        std::array<double, 3> u;
        moments(x, y, z, rho, u);
        const double u2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
        if (!std::isfinite(rho) || !std::isfinite(u2) || rho <= 0) {
          if (bad < 0) bad = global_index(x, y, z);
          continue;
        }
        ++d.fluid_cells;
        d.mass += rho;
        for (int a = 0; a < 3; ++a) d.momentum[a] += rho * u[a];
        if (u2 > max_u2 || fastest < 0) {
          max_u2 = u2;
          fastest = global_index(x, y, z);
        }
      }
  double sums[4] = {d.mass, d.momentum[0], d.momentum[1], d.momentum[2]};
  MPI_Allreduce(MPI_IN_PLACE, sums, 4, MPI_DOUBLE, MPI_SUM, comm_);
  MPI_Allreduce(MPI_IN_PLACE, &d.fluid_cells, 1, MPI_LONG, MPI_SUM, comm_);
  // The first bad cell by global index (any rank), else the fastest cell (ties: lowest index).
  long first_bad = bad < 0 ? -1 : bad;
  long bad_key = first_bad < 0 ? std::numeric_limits<long>::max() : first_bad;
  MPI_Allreduce(MPI_IN_PLACE, &bad_key, 1, MPI_LONG, MPI_MIN, comm_);
  struct {
    double v;
    int r;
  } fast{max_u2, rank_};
  MPI_Allreduce(MPI_IN_PLACE, &fast, 1, MPI_DOUBLE_INT, MPI_MAXLOC, comm_);
  MPI_Bcast(&fastest, 1, MPI_LONG, fast.r, comm_);
  d.mass = sums[0];
  d.momentum = {sums[1], sums[2], sums[3]};
  d.max_speed = std::sqrt(fast.v);
  d.max_mach = d.max_speed / std::sqrt(cs2);
  d.finite = bad_key == std::numeric_limits<long>::max();
  const long where = d.finite ? fastest : bad_key;
  const long gx = grid_.global[0], gy = grid_.global[1];
  d.worst_cell = {static_cast<int>(where % gx), static_cast<int>((where / gx) % gy),
                  static_cast<int>(where / (gx * gy))};
  return d;
}

Diagnostics Solver::check_stability() const {
  const Diagnostics d = diagnostics();
  if (d.finite && d.max_mach <= cfg_.mach_limit) return d;
  std::ostringstream msg;
  msg << "fluid unstable at step " << time_ << ": cell (" << d.worst_cell[0] << ", " << d.worst_cell[1] << ", "
      << d.worst_cell[2] << ") ";
  if (!d.finite) msg << "has a non-finite or negative density/velocity (NaN/Inf)";
  else msg << "reached Mach " << d.max_mach << " > limit " << cfg_.mach_limit;
  msg << ". Likely cause: ";
  if (cfg_.tau < 0.55 && cfg_.collision == CollisionModel::BGK)
    msg << "BGK with tau = " << cfg_.tau << " close to 1/2; use trt or mrt, raise tau, or switch on les";
  else if (cfg_.tau < 0.55)
    msg << "tau = " << cfg_.tau << " close to 1/2 with velocities too high for the resolution; "
        << "raise tau, refine the lattice, lower the velocity (smaller dt) or switch on les";
  else
    msg << "velocity too high for the lattice (compressibility limit); lower the velocity (smaller dt) or refine";
  throw InstabilityError(msg.str(), time_, d.worst_cell);
}

// ---- Particle coupling ----

void Solver::set_coupling(ParticleCoupling* c) {
  impl_->sweeps = c ? c->make_sweeps(cfg_) : kernel::make_sweeps(cfg_);  // first: a refusal changes nothing
  coupling_ = c;
  impl_->coupling_solid = c ? c->solid_cells() : nullptr;
}

bool Solver::is_solid(int x, int y, int z) const {
  const std::size_t k = grid_.index(x, y, z);
  return solid_[k] != 0 || (impl_->coupling_solid && impl_->coupling_solid[k] >= 0);
}

// ---- Force on the solid voxels (momentum exchange, boundary/boundary_links.h) ----

std::array<double, 3> Solver::solid_force() const {
  std::array<double, 3> f = time_ > 0 ? impl_->links->solid_force() : std::array<double, 3>{0, 0, 0};
  MPI_Allreduce(MPI_IN_PLACE, f.data(), 3, MPI_DOUBLE, MPI_SUM, comm_);
  return f;
}

}  // namespace lbm
