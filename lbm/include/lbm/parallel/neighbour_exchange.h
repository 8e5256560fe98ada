#pragma once
// Small exchanges between the ranks whose blocks touch: each rank sends one buffer to every rank whose block lies
// within one cell of its own (across periodic faces too) and receives one from each; its own buffer counts as one
// of them. The cost per call is that of the (at most 26) neighbours, not of the number of ranks, as an
// allgather's would be.
#include <vector>

#include "lbm/core/grid.h"

namespace lbm {

class NeighbourExchange {
 public:
  // Collective over grid.comm (an allgather of the blocks, once).
  explicit NeighbourExchange(const LocalGrid& grid);
  // Collective over the neighbours: what every neighbour (this rank included) passed as `mine`, concatenated in
  // the order of neighbours().
  std::vector<double> exchange(const std::vector<double>& mine) const;
  // Ranks in ascending order.
  const std::vector<int>& neighbours() const { return neighbours_; }
  // Whether grid is the block this exchange was built for.
  bool built_for(const LocalGrid& grid) const;

 private:
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0;
  Int3 offset_{}, size_{};
  std::vector<int> neighbours_;
};

}  // namespace lbm
