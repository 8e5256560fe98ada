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
    faces_[face].boundary = layer_cells(axis, side < 0 ? 0 : n - 1);
    faces_[face].ghost = layer_cells(axis, side < 0 ? -1 : n);
  }
}

// The cells of one layer across the full padded extent of the other two axes, z-y-x order on both sides.
std::vector<std::size_t> HaloExchange::layer_cells(int axis, int layer) const {
  const Int3 n = grid_.size;
  Int3 lo{-1, -1, -1}, hi{n[0], n[1], n[2]};
  lo[axis] = hi[axis] = layer;
  std::vector<std::size_t> cells;
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int x = lo[0]; x <= hi[0]; ++x) cells.push_back(grid_.index(x, y, z));
  return cells;
}

template <class Real>
void HaloExchange::pack(const Real* f, const std::vector<std::size_t>& cells, const std::vector<int>& slots,
                        std::vector<std::byte>& buf) const {
  const std::size_t s = grid_.stride();
  buf.resize(slots.size() * cells.size() * sizeof(Real));  // once: the size only changes with the precision
  std::byte* out = buf.data();
  for (int i : slots)
    for (std::size_t k : cells) {
      std::memcpy(out, &f[i * s + k], sizeof(Real));
      out += sizeof(Real);
    }
}

template <class Real>
void HaloExchange::unpack(Real* f, const std::vector<std::size_t>& cells, const std::vector<int>& slots,
                          const std::vector<std::byte>& buf) const {
  const std::size_t s = grid_.stride();
  const std::byte* in = buf.data();
  for (int i : slots)
    for (std::size_t k : cells) {
      std::memcpy(&f[i * s + k], in, sizeof(Real));
      in += sizeof(Real);
    }
}

template <class Real>
void HaloExchange::exchange(Real* f, bool forward) {
  for (int step = 0; step < 3; ++step) {
    const int axis = forward ? step : 2 - step;
    MPI_Request requests[4];
    int nreq = 0;
    for (int face = 2 * axis; face < 2 * axis + 2; ++face) {
      FaceLink& link = faces_[face];
      if (link.neighbour < 0) continue;
      // forward: send my boundary slots that point back at me from the neighbour's ghost (c[d] = -side);
      // reverse: send what my cells wrote into my ghost (c[d] = side).
      if (forward) pack(f, link.boundary, incoming_[face], link.send);
      else pack(f, link.ghost, outgoing_[face], link.send);
      const int opposite = face ^ 1;
      if (link.neighbour == my_rank_ && faces_[opposite].neighbour == my_rank_) continue;  // self: copy below
      const int count = static_cast<int>(link.send.size() / sizeof(Real));
      link.recv.resize(link.send.size());
      MPI_Irecv(link.recv.data(), count, mpi_type<Real>(), link.neighbour, opposite, grid_.comm, &requests[nreq++]);
      MPI_Isend(link.send.data(), count, mpi_type<Real>(), link.neighbour, face, grid_.comm, &requests[nreq++]);
    }
    if (nreq) MPI_Waitall(nreq, requests, MPI_STATUSES_IGNORE);
    for (int face = 2 * axis; face < 2 * axis + 2; ++face) {
      FaceLink& link = faces_[face];
      if (link.neighbour < 0) continue;
      const int opposite = face ^ 1;
      const std::vector<std::byte>& data =
          link.neighbour == my_rank_ && faces_[opposite].neighbour == my_rank_ ? faces_[opposite].send : link.recv;
      if (forward) unpack(f, link.ghost, outgoing_[face], data);
      else unpack(f, link.boundary, incoming_[face], data);
    }
  }
}

template void HaloExchange::exchange(double*, bool);
template void HaloExchange::exchange(float*, bool);

}  // namespace lbm
