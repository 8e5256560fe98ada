#pragma once
// MRT collision in the orthogonal moment basis of d'Humieres et al. (2002), Phil. Trans. R. Soc. A 360, eq. (A1):
//   f* = f - M^-1 S M (f - f_eq) + M^-1 (I - S/2) M S_guo.
// Shear moments relax with omega = 1/tau (viscosity); the odd non-conserved moments (energy flux q, m) with the
// TRT-consistent rate omega- from Lambda, so that walls sit exactly half-way for Lambda = 3/16 as with TRT
// (Ginzburg, d'Humieres & Kuzmin 2010); the even ghost moments (e, epsilon, pi) with d'Humieres' 1.19 / 1.4 / 1.4,
// which damps them strongly and buys stability near tau = 1/2.
#include <array>
#include <type_traits>

#include "kernels/collision.h"

namespace lbm::kernel {

namespace mrt {

using Matrix = std::array<std::array<double, Q>, Q>;

constexpr double moment_polynomial(int k, int i) {
  const double x = cx[i], y = cy[i], z = cz[i], c2 = x * x + y * y + z * z;
  switch (k) {
    case 0: return 1.0;
    case 1: return 19.0 * c2 - 30.0;                          // e (energy)
    case 2: return (21.0 * c2 * c2 - 53.0 * c2 + 24.0) / 2.0;  // epsilon (energy squared)
    case 3: return x;                                          // j_x
    case 4: return (5.0 * c2 - 9.0) * x;                       // q_x (energy flux)
    case 5: return y;
    case 6: return (5.0 * c2 - 9.0) * y;
    case 7: return z;
    case 8: return (5.0 * c2 - 9.0) * z;
    case 9: return 3.0 * x * x - c2;                           // 3 p_xx
    case 10: return (3.0 * c2 - 5.0) * (3.0 * x * x - c2);     // 3 pi_xx
    case 11: return y * y - z * z;                             // p_ww
    case 12: return (3.0 * c2 - 5.0) * (y * y - z * z);        // pi_ww
    case 13: return x * y;                                     // p_xy
    case 14: return y * z;                                     // p_yz
    case 15: return x * z;                                     // p_xz
    case 16: return (y * y - z * z) * x;                       // m_x
    case 17: return (z * z - x * x) * y;                       // m_y
    default: return (x * x - y * y) * z;                       // m_z
  }
}

constexpr Matrix make_matrix() {
  Matrix m{};
  for (int k = 0; k < Q; ++k)
    for (int i = 0; i < Q; ++i) m[k][i] = moment_polynomial(k, i);
  return m;
}
inline constexpr Matrix M = make_matrix();

// Squared norms of the rows: M^-1 = M^T diag(1/norm).
constexpr std::array<double, Q> make_norms() {
  std::array<double, Q> n{};
  for (int k = 0; k < Q; ++k)
    for (int i = 0; i < Q; ++i) n[k] += M[k][i] * M[k][i];
  return n;
}
inline constexpr std::array<double, Q> norm = make_norms();

constexpr bool rows_orthogonal() {
  for (int a = 0; a < Q; ++a)
    for (int b = 0; b < a; ++b) {
      double s = 0;
      for (int i = 0; i < Q; ++i) s += M[a][i] * M[b][i];
      if (s != 0.0) return false;
    }
  return true;
}
static_assert(rows_orthogonal(), "MRT basis rows must be orthogonal (check the moment polynomials)");

enum class Rate { Conserved, Shear, Odd, Energy, EnergySquare, Pi };
constexpr Rate rate_of(int k) {
  switch (k) {
    case 0: case 3: case 5: case 7: return Rate::Conserved;
    case 9: case 11: case 13: case 14: case 15: return Rate::Shear;
    case 4: case 6: case 8: case 16: case 17: case 18: return Rate::Odd;
    case 1: return Rate::Energy;
    case 2: return Rate::EnergySquare;
    default: return Rate::Pi;
  }
}
inline constexpr double s_energy = 1.19, s_energy_square = 1.4, s_pi = 1.4;

}  // namespace mrt

// Relaxation rate of moment k, given the cell's shear rate s_plus and odd rate s_minus.
constexpr double mrt_rate(int k, double s_plus, double s_minus) {
  using namespace mrt;
  switch (rate_of(k)) {
    case Rate::Conserved: return 1.0;  // any value: m - m_eq of a conserved moment is only the Guo shift
    case Rate::Shear: return s_plus;
    case Rate::Odd: return s_minus;
    case Rate::Energy: return s_energy;
    case Rate::EnergySquare: return s_energy_square;
    case Rate::Pi: return s_pi;
  }
  return 1.0;
}

template <class Force, class Les, class T = double>
struct Mrt {
  static_assert(std::is_same_v<T, double>, "MRT computes in double (its 19 x 19 transform is not written for float)");
  static constexpr bool computes_in_float = false;
  double tau;
  double magic;
  Force force;
  Les les;

  void operator()(Block& f, int n, std::size_t /*k0*/) const {
    using namespace mrt;
    double rho[kBlock], ux[kBlock], uy[kBlock], uz[kBlock], t[kBlock], sp[kBlock], sm[kBlock];
    double g[Q][kBlock];  // f - f_eq
    double a[Q][kBlock];  // per moment: (-s m_neq + (1 - s/2) m_source) / norm
    const Force F = force;  // a local copy, as in Bgk (collision.h)
    block_moments(f, n, F, rho, ux, uy, uz);
    block_tau(f, n, tau, les, rho, ux, uy, uz, t);
    for (int j = 0; j < n; ++j) {
      sp[j] = 1.0 / t[j];
      sm[j] = 1.0 / (0.5 + magic / (t[j] - 0.5));
    }
    LBM_UNROLL for (int i = 0; i < Q; ++i) {
      for (int j = 0; j < n; ++j) {
        const double cu = cx[i] * ux[j] + cy[i] * uy[j] + cz[i] * uz[j];
        const double usq = ux[j] * ux[j] + uy[j] * uy[j] + uz[j] * uz[j];
        g[i][j] = f[i][j] - w[i] * rho[j] * (1.0 + 3.0 * cu + 4.5 * cu * cu - 1.5 * usq);
      }
    }
    [[maybe_unused]] double S[Force::enabled ? Q : 1][kBlock];  // Guo source per direction, once per cell
    if constexpr (Force::enabled) {
      LBM_UNROLL for (int i = 0; i < Q; ++i) {
        for (int j = 0; j < n; ++j) {
          double even, odd;
          guo_parts(i, F, ux[j], uy[j], uz[j], even, odd);
          S[i][j] = even + odd;
        }
      }
    }
    LBM_UNROLL for (int k = 0; k < Q; ++k) {
      for (int j = 0; j < n; ++j) {
        double m = 0, src = 0;
        LBM_UNROLL for (int i = 0; i < Q; ++i) {
          m += M[k][i] * g[i][j];
          if constexpr (Force::enabled) src += M[k][i] * S[i][j];
        }
        const double s = mrt_rate(k, sp[j], sm[j]);
        a[k][j] = (-s * m + (1.0 - 0.5 * s) * src) / norm[k];
      }
    }
    LBM_UNROLL for (int i = 0; i < Q; ++i) {
      for (int j = 0; j < n; ++j) {
        double d = 0;
        LBM_UNROLL for (int k = 0; k < Q; ++k) d += M[k][i] * a[k][j];
        f[i][j] += d;
      }
    }
  }
};

}  // namespace lbm::kernel
