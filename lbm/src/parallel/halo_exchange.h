#pragma once
// Halo exchange for the AA pattern: only the 5 populations that cross a face move, in two flavours.
//   forward (after an even step): a neighbour's boundary layer -> my ghost layer, the post-collision values my
//     cells pull in the odd step: at my ghost layer on side s, the slots k with c_k[d] = s.
//   reverse (after an odd step): what my cells wrote into my ghost layer -> the neighbour's boundary layer,
//     slots k with c_k[d] = s at my ghost on side s.
// Faces are exchanged axis by axis over the full padded extent of the other axes (x, y, z forward; z, y, x
// reverse), so populations crossing an edge reach the diagonal neighbour in two hops. Every (cell, slot) pair has
// exactly one writer, so received values simply overwrite. The values travel in their stored type (Real, the
// precision of the populations): float halves the bytes exchanged. A layer is a set of equally spaced runs of
// consecutive cells (one cell per run across x, a row per run across y and z), copied run by run; an axis whose
// two faces both lead back to this rank (periodic, one rank along it) copies layer to layer, without a buffer.
#include <array>
#include <cstddef>
#include <vector>

#include "lbm/parallel/decomposition.h"

namespace lbm {

class HaloExchange {
 public:
  HaloExchange(const Decomposition& dec, Int3 position, const LocalGrid& grid);
  template <class Real>
  void forward(Real* f) { exchange(f, true); }
  template <class Real>
  void reverse(Real* f) { exchange(f, false); }

 private:
  // One layer of cells across the full padded extent of the other two axes, in z-y-x order: runs of length
  // consecutive cells, the first at padded index first, the next run_stride further on.
  struct Layer {
    std::size_t first = 0, runs = 0, run_stride = 0, length = 0;
    std::size_t cells() const { return runs * length; }
  };
  struct FaceLink {
    int neighbour = -1;    // rank across the face, -1 where the face is a domain boundary
    Layer boundary, ghost;  // the layer inside / outside the face
    std::vector<std::byte> send, recv;  // the values of the face in their stored type, sized by pack()
  };
  template <class Real>
  void exchange(Real* f, bool forward);
  template <class Real>
  void pack(const Real* f, const Layer& layer, const std::vector<int>& slots, std::vector<std::byte>& buf) const;
  template <class Real>
  void unpack(Real* f, const Layer& layer, const std::vector<int>& slots, const std::vector<std::byte>& buf) const;
  template <class Real>
  void copy(Real* f, const Layer& from, const Layer& to, const std::vector<int>& slots) const;
  Layer layer(int axis, int index) const;

  LocalGrid grid_;
  int my_rank_ = 0;
  std::array<FaceLink, 6> faces_;     // XLO, XHI, YLO, YHI, ZLO, ZHI
  std::array<std::vector<int>, 6> outgoing_;  // slots with c[d] = side, per face
  std::array<std::vector<int>, 6> incoming_;  // slots with c[d] = -side, per face
};

}  // namespace lbm
