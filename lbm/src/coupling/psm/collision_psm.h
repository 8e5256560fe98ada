#pragma once
// Partially saturated cells (Noble & Torczynski 1998) as a policy around any fluid collision operator:
//
//   f*_i = f_i + (1 - B) Omega^f_i + sum_n B_n Omega^s_{n,i},    B = sum_n B_n        (thesis eq 3-57)
//
// Omega^f is the fluid operator (BGK/TRT/MRT with its forcing and LES) applied to the block as usual; in cells that a
// particle covers it is blended with the solid operator of each particle n (lbm/coupling/psm/psm_coupling.h lists the
// variants and the weightings; B_n comes precomputed from PsmCoupling::map). Blocks without a covered cell run
// the plain fluid operator: one load of 16 slot indices is the whole cost there.
//
// Hydrodynamic force on particle n, from the momentum its solid operator puts into the fluid during this
// collision (thesis eq 3-60, in lattice units; the 3D conversion to SI is Units::force_to_si, rho0 dx^4/dt^2):
//   F_n = - sum_cells B_n sum_i Omega^s_{n,i} c_i,      T_n = sum_cells (x_cell - x_n) x F_n,cell      (eq 3-61)
// The sign: Omega^s puts rho (u_s - u) into the fluid, so a particle moving faster than the fluid is slowed.
//
// AA pattern: the sweep hands the collision the pre-collision populations in natural order (b[i] = f_i) in both
// the even and the odd sweep, so this operator, the force it extracts and the cell's B and u_s do not depend on
// the parity of the step.
#include <cstdint>

#include "kernels/collision.h"
#include "lbm/coupling/psm/psm_coupling.h"

namespace lbm::kernel {

template <class Fluid, PsmSolidOperator Op>
struct Psm {
  Fluid fluid;
  double omega;          // 1/tau of the fluid, for the superposition operator
  // The step's mapping (read) and force/torque output (written), refreshed by PsmCoupling before each sweep: the
  // sweep itself stays const.
  const PsmView* view;

  void operator()(Block& f, int n, std::size_t k0) const {
    const std::int32_t* slot = view->slot + k0;
    bool any = false;
    for (int j = 0; j < n; ++j) any |= slot[j] >= 0;
    if (!any) {
      fluid(f, n, k0);
      return;
    }
    alignas(64) Block f0;
    LBM_UNROLL for (int i = 0; i < Q; ++i)
      for (int j = 0; j < n; ++j) f0[i][j] = f[i][j];
    fluid(f, n, k0);
    for (int j = 0; j < n; ++j)
      if (slot[j] >= 0) solid_cell(f, f0, j, view->coverage[slot[j]]);
  }

 private:
  using Force = decltype(Fluid::force);

  static double feq(int i, double rho, const double* u) {
    const double cu = cx[i] * u[0] + cy[i] * u[1] + cz[i] * u[2];
    const double usq = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    return w[i] * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - 1.5 * usq);
  }

  void solid_cell(Block& f, const Block& f0, int j, const CellCoverage& cc) const {
    double rho = 0, j0[3] = {0, 0, 0};
    LBM_UNROLL for (int i = 0; i < Q; ++i) {  // zero components of c_i skipped, as in block_moments
      rho += f0[i][j];
      if (cx[i] != 0) j0[0] += cx[i] * f0[i][j];
      if (cy[i] != 0) j0[1] += cy[i] * f0[i][j];
      if (cz[i] != 0) j0[2] += cz[i] * f0[i][j];
    }
    double Btot = 0;
    for (int m = 0; m < cc.count; ++m) Btot += cc.B[m];
    double u[3] = {j0[0], j0[1], j0[2]};
    if constexpr (Force::enabled) {
      // The body force acts on the fluid part of the cell only: the fluid operator (forcing term included) enters
      // with weight 1 - B (eq 3-57), so the force applied in this cell is (1 - B) F and the Guo velocity is
      // (j + (1 - B) F / 2) / rho. With the full F / 2 a covered cell (B = 1) ended each collision at
      // rho u_s + F / 2: the body force leaked through the solid (packed beds 1.6x too permeable at d = 8).
      const double half = 0.5 * (1.0 - Btot);
      u[0] += half * fluid.force.fx;
      u[1] += half * fluid.force.fy;
      u[2] += half * fluid.force.fz;
    }
    for (double& c : u) c /= rho;
    const double usq = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    double out[Q];
    if constexpr (Op == PsmSolidOperator::BounceBack) {
      // Only the odd part of the fluid collision (momentum and the odd non-equilibria, forcing included) is
      // blended with 1 - B; its even part (the viscous stress) relaxes in full in a partly covered cell. Blended
      // too, the stress would relax at (1 - B) / tau: a partly covered cell would have the viscosity
      // (tau / (1 - B) - 1/2) / 3, and the permeability would depend on tau (4.8-6.1 % from tau 0.6 to 1.0 on
      // simple cubic arrays at d = 8; < 1 % without). A fully covered cell (B = 1) bounces back what arrives and
      // nothing else: the halfway wall of method mem.
      const double even = Btot < 1.0 ? 1.0 : 0.0;
      out[0] = f0[0][j] + even * (f[0][j] - f0[0][j]);
      LBM_UNROLL for (int i = 1; i < Q; i += 2) {
        const double a = f[i][j] - f0[i][j], b = f[i + 1][j] - f0[i + 1][j];  // inv(i) = i + 1
        const double ev = 0.5 * (a + b), od = 0.5 * (a - b);
        out[i] = f0[i][j] + even * ev + (1.0 - Btot) * od;
        out[i + 1] = f0[i + 1][j] + even * ev - (1.0 - Btot) * od;
      }
    } else {
      LBM_UNROLL for (int i = 0; i < Q; ++i) out[i] = f0[i][j] + (1.0 - Btot) * (f[i][j] - f0[i][j]);  // eq 3-57
    }
    [[maybe_unused]] double feq_u[Q];  // superposition only
    if constexpr (Op == PsmSolidOperator::Superposition)
      LBM_UNROLL for (int i = 0; i < Q; ++i) feq_u[i] = feq(i, rho, u);
    double* ft = view->force_torque;
    for (int m = 0; m < cc.count; ++m) {
      const Particle& p = view->particles[cc.particle[m]];
      const double r[3] = {cc.centre[0] - p.x[0], cc.centre[1] - p.x[1], cc.centre[2] - p.x[2]};
      // Solid velocity at the cell centre: u_s = v + omega x (x - x_c).
      const double us[3] = {p.v[0] + p.omega[1] * r[2] - p.omega[2] * r[1],
                            p.v[1] + p.omega[2] * r[0] - p.omega[0] * r[2],
                            p.v[2] + p.omega[0] * r[1] - p.omega[1] * r[0]};
      const double B = cc.B[m];
      double mom[3] = {0, 0, 0};
      if constexpr (Op == PsmSolidOperator::Noble) {
        // Noble & Torczynski 1998: Omega^s_i = f_inv(i) - f_i + feq_i(rho, u_s) - feq_inv(i)(rho, u), taken a pair
        // (i, inv(i)) at a time (c_inv = -c_i, same weight): with d = f_inv(i) - f_i,
        //   Omega^s_i = d + w_i rho (a + b),  Omega^s_inv(i) = -d + w_i rho (b - a),
        //   a = 3 c_i.(u_s + u),  b = 4.5 ((c_i.u_s)^2 - (c_i.u)^2) - 1.5 (u_s^2 - u^2).
        // Its momentum in closed form, from the moments of the equilibria: sum_i c_i Omega^s_i = rho (u_s + u) - 2 j0.
        const double b0 = -1.5 * (us[0] * us[0] + us[1] * us[1] + us[2] * us[2] - usq);
        out[0] += B * w[0] * rho * b0;
        LBM_UNROLL for (int i = 1; i < Q; i += 2) {
          const double cs = c_dot(i, us[0], us[1], us[2]);
          const double cf = c_dot(i, u[0], u[1], u[2]);
          const double a = 3.0 * (cs + cf), b = 4.5 * (cs * cs - cf * cf) + b0;
          const double d = f0[i + 1][j] - f0[i][j];  // inv(i) = i + 1 (lbm/core/d3q19.h asserts the pairing)
          out[i] += B * (d + w[i] * rho * (a + b));
          out[i + 1] += B * (-d + w[i] * rho * (b - a));
        }
        for (int k = 0; k < 3; ++k) mom[k] = rho * (us[k] + u[k]) - 2.0 * j0[k];
      } else if constexpr (Op == PsmSolidOperator::BounceBack) {
        LBM_UNROLL for (int i = 1; i < Q; i += 2) {
          const double cs = c_dot(i, us[0], us[1], us[2]);
          const double o = f0[i + 1][j] - f0[i][j] + 6.0 * w[i] * rho * cs;
          out[i] += B * o;
          out[i + 1] -= B * o;
        }
        for (int k = 0; k < 3; ++k) mom[k] = 2.0 * (rho * us[k] - j0[k]);
      } else {  // superposition (Holdych 2003; Owen et al. 2011): equilibrium at u_s plus BGK-relaxed non-eq. part
        LBM_UNROLL for (int i = 0; i < Q; ++i) {
          const double os = feq(i, rho, us) - f0[i][j] + (1.0 - omega) * (f0[i][j] - feq_u[i]);
          out[i] += B * os;
          mom[0] += cx[i] * os;
          mom[1] += cy[i] * os;
          mom[2] += cz[i] * os;
        }
      }
      double* fp = ft + 6 * cc.particle[m];
      const double F[3] = {-B * mom[0], -B * mom[1], -B * mom[2]};  // thesis eq 3-60, sign: force on the particle
      fp[0] += F[0];
      fp[1] += F[1];
      fp[2] += F[2];
      fp[3] += r[1] * F[2] - r[2] * F[1];  // thesis eq 3-61
      fp[4] += r[2] * F[0] - r[0] * F[2];
      fp[5] += r[0] * F[1] - r[1] * F[0];
    }
    LBM_UNROLL for (int i = 0; i < Q; ++i) f[i][j] = out[i];
  }
};

}  // namespace lbm::kernel
