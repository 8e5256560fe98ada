#include "lbm/parallel/neighbour_exchange.h"

#include <mpi.h>

#include <array>

namespace lbm {

namespace {
// Whether [a, a + na) widened by one cell on each side meets [b, b + nb) on a periodic axis of length n.
bool touches(int a, int na, int b, int nb, int n) {
  for (int shift : {-n, 0, n})
    if (a - 1 < b + shift + nb && b + shift < a + na + 1) return true;
  return false;
}
}  // namespace

NeighbourExchange::NeighbourExchange(const LocalGrid& grid)
    : comm_(grid.comm), offset_(grid.offset), size_(grid.size) {
  int ranks = 1;
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &ranks);
  const std::array<int, 6> mine{grid.offset[0], grid.offset[1], grid.offset[2], grid.size[0], grid.size[1],
                                grid.size[2]};
  std::vector<int> all(6 * static_cast<std::size_t>(ranks));
  MPI_Allgather(mine.data(), 6, MPI_INT, all.data(), 6, MPI_INT, comm_);
  for (int r = 0; r < ranks; ++r) {
    const int* b = &all[6 * static_cast<std::size_t>(r)];
    bool near = true;
    for (int d = 0; d < 3; ++d) near = near && touches(mine[d], mine[3 + d], b[d], b[3 + d], grid.global[d]);
    if (near) neighbours_.push_back(r);
  }
}

bool NeighbourExchange::built_for(const LocalGrid& grid) const {
  return grid.comm == comm_ && grid.offset == offset_ && grid.size == size_;
}

std::vector<double> NeighbourExchange::exchange(const std::vector<double>& mine) const {
  constexpr int kTag = 7301;
  std::vector<MPI_Request> sends;
  for (int r : neighbours_)
    if (r != rank_) {
      sends.emplace_back();
      MPI_Isend(mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, r, kTag, comm_, &sends.back());
    }
  std::vector<double> all;
  for (int r : neighbours_) {
    if (r == rank_) {
      all.insert(all.end(), mine.begin(), mine.end());
      continue;
    }
    MPI_Status status;
    MPI_Probe(r, kTag, comm_, &status);
    int count = 0;
    MPI_Get_count(&status, MPI_DOUBLE, &count);
    const std::size_t at = all.size();
    all.resize(at + static_cast<std::size_t>(count));
    MPI_Recv(all.data() + at, count, MPI_DOUBLE, r, kTag, comm_, MPI_STATUS_IGNORE);
  }
  MPI_Waitall(static_cast<int>(sends.size()), sends.data(), MPI_STATUSES_IGNORE);
  return all;
}

}  // namespace lbm
