#pragma once
// Collision operators as small policy classes, applied to a block of up to kBlockOf<T> consecutive cells held in a
// local array f[Q][kBlockOf<T>] (the sweep loads the block, collides it, stores it). Loops over the cells of the
// block are innermost so that the compiler vectorises them; loops over directions are unrolled, so the direction
// table becomes constants. Options that a scene does not use (forcing, LES) are template parameters: when off,
// their code is not compiled into the sweep at all.
//
// T is the arithmetic: double on f_i itself, or float on the shifted g_i = f_i - w_i that float storage holds
// (core/population_storage.h), so that a float block needs no conversion and twice the cells fit in a vector.
// In the shifted form rho = 1 + sum g, rho u = sum c g, and g_eq = w (drho + rho (3 c.u + 4.5 (c.u)^2 - 1.5 u^2))
// with drho = rho - 1; the relaxation of g is that of f, since w_i is its own equilibrium at rest.
#include <cmath>
#include <cstddef>
#include <type_traits>

#include "core/population_storage.h"
#include "lbm/core/d3q19.h"

#define LBM_UNROLL _Pragma("GCC unroll 19")

namespace lbm::kernel {

using namespace lbm::d3q19;

// Cells per block: two AVX2 vectors per direction (8 doubles, 16 floats). With 16 doubles the compiler spilled ~150
// vectors per block of the TRT sweep to the stack and the sweep ran a quarter slower (README, Performance).
template <class T>
inline constexpr int kBlockOf = 64 / static_cast<int>(sizeof(T));
inline constexpr int kBlock = kBlockOf<double>;
template <class T>
using BlockOf = T[Q][kBlockOf<T>];
using Block = BlockOf<double>;

// The arithmetic of a collision operator: its value_type, double for those that do not say.
template <class Collision, class = void>
struct arithmetic_of {
  using type = double;
};
template <class Collision>
struct arithmetic_of<Collision, std::void_t<typename Collision::value_type>> {
  using type = typename Collision::value_type;
};
template <class Collision>
using arithmetic_t = typename arithmetic_of<Collision>::type;

// ---- Forcing policies (Guo, Zheng & Shi 2002): u = (sum f c + F/2)/rho, source (1 - omega/2) S_i ----
struct NoForce {
  static constexpr bool enabled = false;
  double fx = 0, fy = 0, fz = 0;
};
struct UniformForce {
  static constexpr bool enabled = true;
  double fx = 0, fy = 0, fz = 0;  // force per cell, lattice units
};

// ---- Sub-grid models ----
struct NoLes {
  static constexpr bool enabled = false;
  double c_s = 0;
};
// Smagorinsky: total relaxation time from the local non-equilibrium stress (Hou et al. 1996, eq. 12):
// tau = (tau0 + sqrt(tau0^2 + 18 sqrt(2) C^2 |Pi_neq| / rho)) / 2, |Pi_neq| = sqrt(Pi_neq : Pi_neq).
struct Smagorinsky {
  static constexpr bool enabled = true;
  double c_s = 0.1;
};

// c_i . (x, y, z) without the products by the zero components of c_i. The compiler must keep a term 0 * x (it
// is -0 for a negative x, NaN for an infinite one); such terms were a third of the arithmetic of the moments and
// velocities. For finite values the result is the same up to the sign of a zero, which the callers cannot see.
// The Guo source keeps the full products: there, leaving them out changed how the compiler fused multiply-adds.
template <class T>
inline T c_dot(int i, T x, T y, T z) {
  T s = -0.0;  // -0 + a is a for every a, so this costs no addition
  if (cx[i] != 0) s += cx[i] * x;
  if (cy[i] != 0) s += cy[i] * y;
  if (cz[i] != 0) s += cz[i] * z;
  return s;
}

// Density and velocity of each cell of the block. From the shifted g (float) also drho = rho - 1 = sum g, kept
// as summed: 1 + drho rounded to float would keep only 2^-24 of it in absolute terms (with |drho| ~ 1e-3 the
// equilibria then lost ~6e-8 of the mass per step). With forcing, the velocity is shifted by F/(2 rho).
template <class T, class Force>
inline void block_moments(const BlockOf<T>& f, int n, const Force& force, T* rho, T* ux, T* uy, T* uz,
                          T* drho = nullptr) {
  for (int j = 0; j < n; ++j) {
    T r = 0, jx = 0, jy = 0, jz = 0;
    LBM_UNROLL for (int i = 0; i < Q; ++i) {
      r += f[i][j];
      if (cx[i] != 0) jx += cx[i] * f[i][j];  // zero components skipped, as in c_dot
      if (cy[i] != 0) jy += cy[i] * f[i][j];
      if (cz[i] != 0) jz += cz[i] * f[i][j];
    }
    if constexpr (Force::enabled) {
      jx += T(0.5) * T(force.fx);
      jy += T(0.5) * T(force.fy);
      jz += T(0.5) * T(force.fz);
    }
    if constexpr (kShifted<T>) {
      drho[j] = r;
      r += T(1);
    }
    const T inv = T(1) / r;
    rho[j] = r;
    ux[j] = jx * inv;
    uy[j] = jy * inv;
    uz[j] = jz * inv;
  }
}

// Relaxation time per cell from the Smagorinsky model; the non-equilibrium stress is taken from the moments
// directly, Pi_neq = sum c c f - rho (cs2 I + u u) (the second moment of the D3Q19 equilibrium is exact); from
// the shifted g, sum c c g = sum c c f - cs2 I, so its diagonal loses (rho - 1) cs2 instead of rho cs2.
template <class T, class Les>
inline void block_tau(const BlockOf<T>& f, int n, double tau0, const Les& les, const T* rho, const T* ux,
                      const T* uy, const T* uz, T* tau, const T* drho = nullptr) {
  if constexpr (!Les::enabled) {
    for (int j = 0; j < n; ++j) tau[j] = T(tau0);
  } else {
    const T k = T(18.0 * std::sqrt(2.0) * les.c_s * les.c_s);
    for (int j = 0; j < n; ++j) {
      T pxx = 0, pyy = 0, pzz = 0, pxy = 0, pxz = 0, pyz = 0;
      LBM_UNROLL for (int i = 1; i < Q; ++i) {
        pxx += cx[i] * cx[i] * f[i][j];
        pyy += cy[i] * cy[i] * f[i][j];
        pzz += cz[i] * cz[i] * f[i][j];
        pxy += cx[i] * cy[i] * f[i][j];
        pxz += cx[i] * cz[i] * f[i][j];
        pyz += cy[i] * cz[i] * f[i][j];
      }
      const T r = rho[j];
      if constexpr (kShifted<T>) {
        const T dr = drho[j] * T(cs2);
        pxx -= dr + r * ux[j] * ux[j];
        pyy -= dr + r * uy[j] * uy[j];
        pzz -= dr + r * uz[j] * uz[j];
      } else {
        pxx -= r * (cs2 + ux[j] * ux[j]);
        pyy -= r * (cs2 + uy[j] * uy[j]);
        pzz -= r * (cs2 + uz[j] * uz[j]);
      }
      pxy -= r * ux[j] * uy[j];
      pxz -= r * ux[j] * uz[j];
      pyz -= r * uy[j] * uz[j];
      const T pi = std::sqrt(pxx * pxx + pyy * pyy + pzz * pzz + T(2) * (pxy * pxy + pxz * pxz + pyz * pyz));
      tau[j] = T(0.5) * (T(tau0) + std::sqrt(T(tau0) * T(tau0) + k * pi / r));
    }
  }
}

// Guo source term split into its even (symmetric) and odd (antisymmetric) parts for direction i:
// S_i = w_i [3 (c_i - u) + 9 (c_i . u) c_i] . F = even + odd, odd = 3 w_i c_i.F.
template <class T, class Force>
inline void guo_parts(int i, const Force& F, T ux, T uy, T uz, T& even, T& odd) {
  const T fx = T(F.fx), fy = T(F.fy), fz = T(F.fz);
  const T cu = T(cx[i]) * ux + T(cy[i]) * uy + T(cz[i]) * uz;
  const T cf = T(cx[i]) * fx + T(cy[i]) * fy + T(cz[i]) * fz;
  const T uf = ux * fx + uy * fy + uz * fz;
  even = T(w[i]) * (T(9) * cu * cf - T(3) * uf);
  odd = T(w[i]) * T(3) * cf;
}

// ---- BGK: single relaxation time (in double here; Bgk<..., float> below computes on the shifted g) ----
template <class Force, class Les, class T = double>
struct Bgk {
  static_assert(std::is_same_v<T, double>, "BGK computes in double or, specialised below, in float");
  static constexpr bool computes_in_float = true;  // Bgk<..., float> exists (kernels/make_sweeps_impl.h)
  double tau;
  Force force;
  Les les;

  void operator()(Block& f, int n, std::size_t /*k0*/) const {
    const Force F = force;  // a local copy: the stores into f cannot alias it (else the loops are versioned)
    double rho[kBlock], ux[kBlock], uy[kBlock], uz[kBlock], t[kBlock];
    block_moments(f, n, F, rho, ux, uy, uz);
    block_tau(f, n, tau, les, rho, ux, uy, uz, t);
    LBM_UNROLL for (int i = 0; i < Q; ++i) {
      for (int j = 0; j < n; ++j) {
        const double om = 1.0 / t[j];
        const double cu = c_dot(i, ux[j], uy[j], uz[j]);
        const double usq = ux[j] * ux[j] + uy[j] * uy[j] + uz[j] * uz[j];
        const double feq = w[i] * rho[j] * (1.0 + 3.0 * cu + 4.5 * cu * cu - 1.5 * usq);
        double post = f[i][j] + om * (feq - f[i][j]);
        if constexpr (Force::enabled) {
          double even, odd;
          guo_parts(i, F, ux[j], uy[j], uz[j], even, odd);
          post += (1.0 - 0.5 * om) * (even + odd);
        }
        f[i][j] = post;
      }
    }
  }
};

// ---- The shifted form in float, in pairs (i, inv i): the even parts relax at op, the odd ones at om (TRT; BGK is
// om = op). The rest population's equilibrium and source are what the moving ones leave of drho and of 0: the
// float weights do not sum exactly (sum w_i, sum w_i c_i c_i), which otherwise gains ~rho u^2 2^-24 of mass per
// cell and step (2e-9 of a swirl's mass in 1000 steps; with it 1.9e-10, the round-off's random walk). ----
template <class Force>
inline void shifted_pair_collide(BlockOf<float>& f, int n, const Force& F, const float* rho, const float* ux,
                                 const float* uy, const float* uz, const float* dr, const float* op,
                                 const float* om) {
  using T = float;
  constexpr int kB = kBlockOf<T>;
  T moving_eq[kB], moving_src[kB];  // sums over the moving populations
  for (int j = 0; j < n; ++j) moving_eq[j] = moving_src[j] = 0;
  LBM_UNROLL for (int i = 1; i < Q; i += 2) {
    const int k = i + 1;  // inverse of i (pairs are adjacent, static_assert'ed in lbm/core/d3q19.h)
    for (int j = 0; j < n; ++j) {
      const T cu = c_dot(i, ux[j], uy[j], uz[j]);
      const T usq = ux[j] * ux[j] + uy[j] * uy[j] + uz[j] * uz[j];
      const T feq_even = T(w[i]) * (dr[j] + rho[j] * (T(4.5) * cu * cu - T(1.5) * usq));
      moving_eq[j] += feq_even;
      const T feq_odd = T(w[i]) * rho[j] * T(3) * cu;
      const T f_even = T(0.5) * (f[i][j] + f[k][j]);
      const T f_odd = T(0.5) * (f[i][j] - f[k][j]);
      T d_even = op[j] * (feq_even - f_even);
      T d_odd = om[j] * (feq_odd - f_odd);
      if constexpr (Force::enabled) {
        T even, odd;
        guo_parts(i, F, ux[j], uy[j], uz[j], even, odd);
        moving_src[j] += even;
        d_even += (T(1) - T(0.5) * op[j]) * even;
        d_odd += (T(1) - T(0.5) * om[j]) * odd;
      }
      f[i][j] += d_even + d_odd;
      f[k][j] += d_even - d_odd;
    }
  }
  for (int j = 0; j < n; ++j) {  // each pair holds its even part twice
    const T feq0 = dr[j] - T(2) * moving_eq[j];
    T post = f[0][j] + op[j] * (feq0 - f[0][j]);
    if constexpr (Force::enabled) post -= (T(1) - T(0.5) * op[j]) * T(2) * moving_src[j];
    f[0][j] = post;
  }
}

// BGK in float: the pair form with one rate for both parts.
template <class Force, class Les>
struct Bgk<Force, Les, float> {
  using value_type = float;
  static constexpr bool computes_in_float = true;
  double tau;
  Force force;
  Les les;

  void operator()(BlockOf<float>& f, int n, std::size_t /*k0*/) const {
    const Force F = force;  // a local copy, as in Bgk
    constexpr int kB = kBlockOf<float>;
    float rho[kB], ux[kB], uy[kB], uz[kB], t[kB], op[kB], dr[kB];
    block_moments(f, n, F, rho, ux, uy, uz, dr);
    block_tau(f, n, tau, les, rho, ux, uy, uz, t, dr);
    for (int j = 0; j < n; ++j) op[j] = 1.0f / t[j];
    shifted_pair_collide(f, n, F, rho, ux, uy, uz, dr, op, op);
  }
};

// ---- TRT: even and odd parts relax separately (Ginzburg 2005). omega- follows from the magic parameter
// Lambda = (tau+ - 1/2)(tau- - 1/2); with LES the even rate follows the eddy viscosity, Lambda is kept.
// In float (shifted g): shifted_pair_collide. ----
template <class Force, class Les, class T = double>
struct Trt {
  using value_type = T;
  static constexpr bool computes_in_float = true;  // Trt<..., float> exists (kernels/make_sweeps_impl.h)
  double tau;    // tau+ (shear viscosity)
  double magic;  // Lambda
  Force force;
  Les les;

  void operator()(BlockOf<T>& f, int n, std::size_t /*k0*/) const {
    const Force F = force;  // a local copy, as in Bgk
    constexpr int kB = kBlockOf<T>;
    T rho[kB], ux[kB], uy[kB], uz[kB], t[kB], op[kB], om[kB], dr[kB];
    block_moments(f, n, F, rho, ux, uy, uz, dr);
    block_tau(f, n, tau, les, rho, ux, uy, uz, t, dr);
    for (int j = 0; j < n; ++j) {
      op[j] = T(1) / t[j];
      om[j] = T(1) / (T(0.5) + T(magic) / (t[j] - T(0.5)));
    }
    if constexpr (kShifted<T>) {
      shifted_pair_collide(f, n, F, rho, ux, uy, uz, dr, op, om);
    } else {
      for (int j = 0; j < n; ++j) {
        const double usq = ux[j] * ux[j] + uy[j] * uy[j] + uz[j] * uz[j];
        const double feq0 = w[0] * rho[j] * (1.0 - 1.5 * usq);
        double post = f[0][j] + op[j] * (feq0 - f[0][j]);
        if constexpr (Force::enabled) {
          double even, odd;
          guo_parts(0, F, ux[j], uy[j], uz[j], even, odd);
          post += (1.0 - 0.5 * op[j]) * even;
        }
        f[0][j] = post;
      }
      LBM_UNROLL for (int i = 1; i < Q; i += 2) {
        const int k = i + 1;  // inverse of i (pairs are adjacent, static_assert'ed in lbm/core/d3q19.h)
        for (int j = 0; j < n; ++j) {
          const double cu = c_dot(i, ux[j], uy[j], uz[j]);
          const double usq = ux[j] * ux[j] + uy[j] * uy[j] + uz[j] * uz[j];
          const double feq_even = w[i] * rho[j] * (1.0 + 4.5 * cu * cu - 1.5 * usq);
          const double feq_odd = w[i] * rho[j] * 3.0 * cu;
          const double f_even = 0.5 * (f[i][j] + f[k][j]);
          const double f_odd = 0.5 * (f[i][j] - f[k][j]);
          double d_even = op[j] * (feq_even - f_even);
          double d_odd = om[j] * (feq_odd - f_odd);
          if constexpr (Force::enabled) {
            double even, odd;
            guo_parts(i, F, ux[j], uy[j], uz[j], even, odd);
            d_even += (1.0 - 0.5 * op[j]) * even;
            d_odd += (1.0 - 0.5 * om[j]) * odd;
          }
          f[i][j] += d_even + d_odd;
          f[k][j] += d_even - d_odd;
        }
      }
    }
  }
};

}  // namespace lbm::kernel
