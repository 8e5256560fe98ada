#include "boundary_links.h"

#include "lbm/d3q19.h"
#include "lbm/error.h"

namespace lbm {

using namespace d3q19;

namespace {
// Equilibrium's even part 2 w_i rho (1 + 4.5 (c.u)^2 - 1.5 u^2), the anti-bounce-back source.
double pressure_source(int i, double rho, const std::array<double, 3>& u) {
  const double cu = cx[i] * u[0] + cy[i] * u[1] + cz[i] * u[2];
  const double usq = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  return 2.0 * w[i] * rho * (1.0 + 4.5 * cu * cu - 1.5 * usq);
}
}  // namespace

BoundaryLinks::BoundaryLinks(const LocalGrid& grid, const std::array<FaceCondition, 6>& faces,
                             const std::function<CellKind(int, int, int)>& kind)
    : stride_(grid.stride()) {
  const Int3 n = grid.size;
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x) {
        if (kind(x, y, z) != CellKind::Fluid) continue;
        const std::size_t kx = grid.index(x, y, z);
        for (int i = 1; i < Q; ++i) {
          const int yx = x + cx[i], yy = y + cy[i], yz = z + cz[i];
          const CellKind k = kind(yx, yy, yz);
          if (k == CellKind::Fluid) continue;
          const std::size_t ky = grid.index(yx, yy, yz);
          if (k == CellKind::Solid) {
            bounce_.push_back({kx, ky, i, 0.0});
            continue;
          }
          const int face = static_cast<int>(k) - static_cast<int>(CellKind::Face0);
          const FaceCondition& fc = faces[face];
          const int axis = face / 2;
          switch (fc.type) {
            case FaceType::Periodic:
            case FaceType::Wall:
              bounce_.push_back({kx, ky, i, 0.0});
              break;
            case FaceType::MovingWall:
            case FaceType::Velocity: {
              const double cu = cx[i] * fc.velocity[0] + cy[i] * fc.velocity[1] + cz[i] * fc.velocity[2];
              bounce_.push_back({kx, ky, i, -2.0 * inv_cs2 * w[i] * cu});
              break;
            }
            case FaceType::Pressure:
              pressure_.push_back({kx, ky, i, fc.density, {0, 0, 0}});
              break;
            case FaceType::Outflow: {
              // The cells one layer inside, against the face normal: y - n and x - n.
              Int3 yin{yx, yy, yz}, xin{x, y, z};
              const int side = face % 2 == 0 ? -1 : 1;
              yin[axis] -= side;
              xin[axis] -= side;
              if (n[axis] < 2)
                throw Error(std::string("outflow face ") + face_name(face) +
                            " needs at least 2 cells per rank along its normal");
              if (kind(yin[0], yin[1], yin[2]) != CellKind::Fluid || kind(xin[0], xin[1], xin[2]) != CellKind::Fluid) {
                bounce_.push_back({kx, ky, i, 0.0});  // an edge of the outflow face: no inside neighbour to copy
                break;
              }
              outflow_.push_back({kx, ky, grid.index(xin[0], xin[1], xin[2]), grid.index(yin[0], yin[1], yin[2]), i});
              break;
            }
          }
        }
      }
}

void BoundaryLinks::fill(double* f) {
  const std::size_t s = stride_;
  for (const Bounce& b : bounce_) f[b.i * s + b.y] = f[inv[b.i] * s + b.x] + b.shift;
  for (Pressure& p : pressure_) {
    // x is in the swapped state: slot k holds f*_inv(k), so the momentum is -sum_k c_k slot_k.
    double rho = 0, jx = 0, jy = 0, jz = 0;
    for (int k = 0; k < Q; ++k) {
      const double v = f[k * s + p.x];
      rho += v;
      jx -= cx[k] * v;
      jy -= cy[k] * v;
      jz -= cz[k] * v;
    }
    p.u = {jx / rho, jy / rho, jz / rho};
    f[p.i * s + p.y] = -f[inv[p.i] * s + p.x] + pressure_source(p.i, p.rho_out, p.u);
  }
  for (const Outflow& o : outflow_) f[o.i * s + o.y] = f[o.i * s + o.y_in];
}

void BoundaryLinks::finish(double* f) {
  const std::size_t s = stride_;
  for (const Bounce& b : bounce_) f[inv[b.i] * s + b.x] = f[b.i * s + b.y] + b.shift;
  for (const Pressure& p : pressure_)
    f[inv[p.i] * s + p.x] = -f[p.i * s + p.y] + pressure_source(p.i, p.rho_out, p.u);
  for (const Outflow& o : outflow_) f[inv[o.i] * s + o.x] = f[inv[o.i] * s + o.x_in];
}

}  // namespace lbm
