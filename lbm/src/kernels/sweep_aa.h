#pragma once
// Fused stream-collide with the AA pattern (Bailey et al. 2009): one population array, updated in place.
//   even step: read f_i(x) from slot i of x, collide, write f*_i to slot inv(i) of x   (no neighbour access)
//   odd step:  read f_i(x) = f*_i(x - c_i) from slot inv(i) of x - c_i, collide,
//              write f*_i to slot i of x + c_i                                           (streams twice)
// After an odd step slot i of x holds f_i(x) again ("natural" state). Each cell update reads 19 and writes 19
// stored values (Real: double, or float holding f_i - w_i, core/population_storage.h): 304 or 152 bytes per lattice
// update, with no write-allocate traffic since every store hits a line just read. The collision computes in its
// value_type (kernels/collision.h): in double, the stored values are converted to f_i and back; a float operator
// on float storage takes them as they are.
// Cells are visited in intervals of consecutive fluid cells along x, in blocks of kBlockOf<T> cells.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "core/population_storage.h"
#include "kernels/collision.h"
#include "lbm/core/config.h"
#include "lbm/core/kernel_info.h"

namespace lbm::kernel {

// A run of consecutive fluid cells along x: padded index of the first cell and the number of cells.
struct Interval {
  std::size_t begin;
  int length;
};

struct SweepArgs {
  void* f = nullptr;                            // population storage (Real), population i at f + i*stride
  std::size_t stride = 0;
  std::array<std::ptrdiff_t, Q> offset{};       // padded-index offset of c_i
  const std::vector<Interval>* intervals = nullptr;
};

// A stored value as the collision's arithmetic T takes it, and back: f_i in double, g_i itself in float.
template <class T, class Real>
inline T gather(Real v, int i) {
  static_assert(std::is_same_v<T, double> || std::is_same_v<Real, float>, "float arithmetic needs float storage");
  if constexpr (std::is_same_v<T, double>) return load(v, i);
  else return v;
}
template <class T, class Real>
inline Real scatter(T v, int i) {
  if constexpr (std::is_same_v<T, double>) return store<Real>(v, i);
  else return v;
}

// How far ahead of a full block each of its 19 streams is prefetched: two cache lines. While the core collides a
// block, no load of the sweep is in flight (a block is ~800 instructions, more than the core looks ahead), so the
// streams' next lines are requested by hand, for writing, since the sweep stores into every line it reads (the
// even step into the cell's own slots, the odd step into the slots it read from x + c_i). Measured on one core of
// an AMD EPYC (Zen 3) at 192^3, CPU time: BGK 14.7-15.5 -> 13.2-14.2, TRT 15.1-15.9 -> 13.9-15.1 ns per cell
// (README, Performance). Float storage moves half the bytes and is not prefetched: there it was 3 % slower.
inline constexpr std::size_t kPrefetchBytes = 128;
template <class Real>
inline constexpr bool kPrefetched = std::is_same_v<Real, double>;

// One block of cells starting at padded index k0: gather, collide, scatter. Full blocks (Full = true) have a
// compile-time length kBlockOf<T>, so copies become vector moves and the operator's loops have constant trip
// counts; the remainder of an interval (n < kBlockOf<T> cells) copies element-wise under a mask, never past the
// interval.
template <bool Odd, bool Full, class Real, class Collision>
inline void sweep_block(Real* f, std::size_t s, const std::array<std::ptrdiff_t, Q>& offset, std::size_t k0,
                        int n, const Collision& collide) {
  using T = arithmetic_t<Collision>;
  constexpr int kB = kBlockOf<T>;
  alignas(64) BlockOf<T> b;
  LBM_UNROLL for (int i = 0; i < Q; ++i) {
    const Real* src = Odd ? f + inv[i] * s + k0 - offset[i] : f + i * s + k0;
    if constexpr (Full) {
      // An address, not a pointer into f: past the array's end the hint is simply ignored.
      if constexpr (kPrefetched<Real>)
        __builtin_prefetch(reinterpret_cast<const void*>(reinterpret_cast<std::uintptr_t>(src) + kPrefetchBytes), 1, 3);
      for (int j = 0; j < kB; ++j) b[i][j] = gather<T>(src[j], i);
    } else {
      for (int j = 0; j < kB; ++j)
        if (j < n) b[i][j] = gather<T>(src[j], i);
    }
  }
  collide(b, Full ? kB : n, k0);  // k0 lets an operator find per-cell data (e.g. solid fractions)
  LBM_UNROLL for (int i = 0; i < Q; ++i) {
    Real* dst = Odd ? f + i * s + k0 + offset[i] : f + inv[i] * s + k0;
    if constexpr (Full) {
      for (int j = 0; j < kB; ++j) dst[j] = scatter<T, Real>(b[i][j], i);
    } else {
      for (int j = 0; j < kB; ++j)
        if (j < n) dst[j] = scatter<T, Real>(b[i][j], i);
    }
  }
}

template <bool Odd, class Real, class Collision>
void sweep(const SweepArgs& a, const Collision& collide) {
  constexpr int kB = kBlockOf<arithmetic_t<Collision>>;
  Real* const f = static_cast<Real*>(a.f);
  for (const Interval& iv : *a.intervals) {
    int x = 0;
    for (; x + kB <= iv.length; x += kB) sweep_block<Odd, true>(f, a.stride, a.offset, iv.begin + x, kB, collide);
    if (x < iv.length) sweep_block<Odd, false>(f, a.stride, a.offset, iv.begin + x, iv.length - x, collide);
  }
}

// The pair of sweeps for one collision operator, chosen once per run (make_sweeps): the operator, its options and
// the storage precision are compiled into both; calling through std::function costs one indirect call per sweep,
// not per cell.
struct Sweeps {
  std::function<void(const SweepArgs&)> even, odd;
  std::string name;  // e.g. "trt+guo", "trt+guo+float", "mrt+float-storage"; printed in summaries and by lbm-bench
};

// Float storage: "+float" where the operator computes in float too, "+float-storage" where it computes in double.
template <class Collision>
Sweeps sweeps_for(const Collision& c, std::string name, Precision precision) {
  if constexpr (std::is_same_v<arithmetic_t<Collision>, float>) {
    return {[c](const SweepArgs& a) { sweep<false, float>(a, c); },
            [c](const SweepArgs& a) { sweep<true, float>(a, c); }, std::move(name) + "+float"};
  } else {
    if (precision == Precision::Float)
      return {[c](const SweepArgs& a) { sweep<false, float>(a, c); },
              [c](const SweepArgs& a) { sweep<true, float>(a, c); }, std::move(name) + "+float-storage"};
    return {[c](const SweepArgs& a) { sweep<false, double>(a, c); },
            [c](const SweepArgs& a) { sweep<true, double>(a, c); }, std::move(name)};
  }
}

}  // namespace lbm::kernel
