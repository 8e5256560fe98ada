#include "parallel/halo_exchange.h"

#include <mpi.h>

#include <cstring>

#include "lbm/core/d3q19.h"
#include "lbm/core/error.h"

namespace lbm {

using namespace d3q19;

namespace {
int component(int i, int axis) { return axis == 0 ? cx[i] : axis == 1 ? cy[i] : cz[i]; }
int side_of(int face) { return face % 2 == 0 ? -1 : +1; }
template <class Real>
MPI_Datatype mpi_type() {
  return sizeof(Real) == sizeof(float) ? MPI_FLOAT : MPI_DOUBLE;
}
}  // namespace

HaloExchange::HaloExchange(const Decomposition& dec, Int3 pos, const LocalGrid& grid) : grid_(grid) {
  MPI_Comm_rank(grid.comm, &my_rank_);
  for (int face = 0; face < 6; ++face) {
    const int axis = face / 2, side = side_of(face);
    for (int i = 0; i < Q; ++i) {
      if (component(i, axis) == side) outgoing_[face].push_back(i);
      if (component(i, axis) == -side) incoming_[face].push_back(i);
    }
    Int3 npos = pos;
    npos[axis] += side;
    if (npos[axis] < 0 || npos[axis] >= dec.procs[axis]) {
      if (!dec.periodic[axis]) continue;  // domain boundary: handled by the boundary links
      npos[axis] = (npos[axis] + dec.procs[axis]) % dec.procs[axis];
    }
    faces_[face].neighbour = dec.rank_at(npos);
    const int n = grid.size[axis];
    faces_[face].boundary = layer(axis, side < 0 ? 0 : n - 1);
    faces_[face].ghost = layer(axis, side < 0 ? -1 : n);
  }
}

// Layer index of axis across the padded extent -1..n of the other two (x fastest: a cell per run across x, a row
// of x per run across y and z).
HaloExchange::Layer HaloExchange::layer(int axis, int index) const {
  const Int3 n = grid_.size;
  const std::size_t row = grid_.px(), plane = grid_.px() * grid_.py(), xs = static_cast<std::size_t>(n[0]) + 2;
  if (axis == 0) return {grid_.index(index, -1, -1), grid_.py() * grid_.pz(), row, 1};
  if (axis == 1) return {grid_.index(-1, index, -1), grid_.pz(), plane, xs};
  return {grid_.index(-1, -1, index), grid_.py(), row, xs};
}

namespace {
// Calls move(k, r) for each run of a layer: k = its first padded index, r = its rank in the layer.
template <class Move>
void for_each_run(std::size_t first, std::size_t runs, std::size_t stride, Move&& move) {
  for (std::size_t r = 0; r < runs; ++r) move(first + r * stride, r);
}
// The len values of one run from src to dst: a single cell (the x faces) by assignment, a row by memcpy.
template <class Real>
void move_run(Real* dst, const Real* src, std::size_t len) {
  if (len == 1) *dst = *src;
  else std::memcpy(dst, src, len * sizeof(Real));
}
}  // namespace

template <class Real>
void HaloExchange::pack(const Real* f, const Layer& layer, const std::vector<int>& slots,
                        std::vector<std::byte>& buf) const {
  const std::size_t s = grid_.stride(), len = layer.length;
  buf.resize(slots.size() * layer.cells() * sizeof(Real));  // once: the size only changes with the precision
  Real* out = reinterpret_cast<Real*>(buf.data());
  for (int i : slots) {
    const Real* src = f + i * s;
    for_each_run(layer.first, layer.runs, layer.run_stride,
                 [&](std::size_t k, std::size_t r) { move_run(out + r * len, src + k, len); });
    out += layer.cells();
  }
}

template <class Real>
void HaloExchange::unpack(Real* f, const Layer& layer, const std::vector<int>& slots,
                          const std::vector<std::byte>& buf) const {
  const std::size_t s = grid_.stride(), len = layer.length;
  const Real* in = reinterpret_cast<const Real*>(buf.data());
  for (int i : slots) {
    Real* dst = f + i * s;
    for_each_run(layer.first, layer.runs, layer.run_stride,
                 [&](std::size_t k, std::size_t r) { move_run(dst + k, in + r * len, len); });
    in += layer.cells();
  }
}

// Layer to layer on this rank (both of one axis: the same shape), what pack and unpack through a buffer give.
template <class Real>
void HaloExchange::copy(Real* f, const Layer& from, const Layer& to, const std::vector<int>& slots) const {
  const std::size_t s = grid_.stride(), len = from.length, shift = to.first - from.first;
  for (int i : slots) {
    Real* p = f + i * s;
    for_each_run(from.first, from.runs, from.run_stride,
                 [&](std::size_t k, std::size_t) { move_run(p + k + shift, p + k, len); });
  }
}

template <class Real>
void HaloExchange::exchange(Real* f, bool forward) {
  for (int step = 0; step < 3; ++step) {
    const int axis = forward ? step : 2 - step;
    FaceLink& lo = faces_[2 * axis];
    if (lo.neighbour == my_rank_ && faces_[2 * axis + 1].neighbour == my_rank_) {
      // Periodic with this rank alone along the axis. forward: my ghost on a face gets the opposite boundary's
      // slots that point into it; reverse: my boundary gets what the opposite ghost received for it.
      for (int face = 2 * axis; face < 2 * axis + 2; ++face) {
        const FaceLink &link = faces_[face], &opposite = faces_[face ^ 1];
        if (forward) copy(f, opposite.boundary, link.ghost, outgoing_[face]);
        else copy(f, opposite.ghost, link.boundary, incoming_[face]);
      }
      continue;
    }
    MPI_Request requests[4];
    int nreq = 0;
    for (int face = 2 * axis; face < 2 * axis + 2; ++face) {
      FaceLink& link = faces_[face];
      if (link.neighbour < 0) continue;
      // forward: send my boundary slots that point back at me from the neighbour's ghost (c[d] = -side);
      // reverse: send what my cells wrote into my ghost (c[d] = side).
      if (forward) pack(f, link.boundary, incoming_[face], link.send);
      else pack(f, link.ghost, outgoing_[face], link.send);
      const int count = static_cast<int>(link.send.size() / sizeof(Real));
      link.recv.resize(link.send.size());
      MPI_Irecv(link.recv.data(), count, mpi_type<Real>(), link.neighbour, face ^ 1, grid_.comm, &requests[nreq++]);
      MPI_Isend(link.send.data(), count, mpi_type<Real>(), link.neighbour, face, grid_.comm, &requests[nreq++]);
    }
    if (nreq) MPI_Waitall(nreq, requests, MPI_STATUSES_IGNORE);
    for (int face = 2 * axis; face < 2 * axis + 2; ++face) {
      FaceLink& link = faces_[face];
      if (link.neighbour < 0) continue;
      if (forward) unpack(f, link.ghost, outgoing_[face], link.recv);
      else unpack(f, link.boundary, incoming_[face], link.recv);
    }
  }
}

template void HaloExchange::exchange(double*, bool);
template void HaloExchange::exchange(float*, bool);

}  // namespace lbm
