// lbm-bench: throughput of the fluid sweep in a periodic N^3 box, against this machine's in-place memory
// bandwidth measured in the same run.
//
//   mpirun -np R build/bin/lbm-bench [--n 256] [--steps 20] [--collision bgk|trt|mrt] [--force] [--les C]
//                                    [--precision double|float] [--all]
//
// Prints one greppable line per configuration ("lbm-bench: ...") and, last, one JSON object for the main one.
// MLUPS = N^3 steps / wall seconds / 1e6, best of 5 repetitions. Bytes per cell update = 19 reads + 19 writes of
// the stored populations, 8 bytes in double (304 B), 4 in float (152 B) (AA pattern, no write-allocate). Bandwidth
// reference: each rank updates a double array as large as its populations in place (a[i] = s * a[i]), all ranks
// at once, best of several passes — the same traffic pattern as an in-place sweep — measured before and after
// each repetition. bw_ratio is the median over the repetitions of the sweep's bytes per second over the higher of
// its two adjacent bandwidth figures: on a machine whose bandwidth drifts (a shared VM: 50-100 GB/s within
// minutes here) a sweep is compared with the memory as it was seconds around it, not with its best moment of the
// run, and the median keeps one disturbed repetition from deciding.
#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "lbm/core/d3q19.h"
#include "lbm/core/kernel_info.h"
#include "lbm/core/solver.h"

using namespace lbm;

namespace {

struct Options {
  int n = 256;
  int steps = 20;
  std::string collision = "trt";
  bool force = false;
  double les = 0;
  bool all = false;
  Precision precision = Precision::Double;
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr, "lbm-bench: %s\nusage: lbm-bench [--n N] [--steps M] [--collision bgk|trt|mrt] [--force] "
                       "[--les C] [--precision double|float] [--all]\n", why);
  MPI_Abort(MPI_COMM_WORLD, 2);
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    auto value = [&](const char* name) {
      if (i + 1 >= argc) usage((std::string(name) + " needs a value").c_str());
      return argv[++i];
    };
    if (!std::strcmp(argv[i], "--n")) o.n = std::atoi(value("--n"));
    else if (!std::strcmp(argv[i], "--steps")) o.steps = std::atoi(value("--steps"));
    else if (!std::strcmp(argv[i], "--collision")) o.collision = value("--collision");
    else if (!std::strcmp(argv[i], "--les")) o.les = std::atof(value("--les"));
    else if (!std::strcmp(argv[i], "--precision")) {
      const std::string p = value("--precision");
      if (p != "double" && p != "float") usage("--precision must be double or float");
      o.precision = p == "float" ? Precision::Float : Precision::Double;
    } else if (!std::strcmp(argv[i], "--force")) o.force = true;
    else if (!std::strcmp(argv[i], "--all")) o.all = true;
    else usage((std::string("unknown argument ") + argv[i]).c_str());
  }
  if (o.n < 4) usage("--n must be >= 4");
  if (o.steps < 2) usage("--steps must be >= 2");
  if (o.collision != "bgk" && o.collision != "trt" && o.collision != "mrt") usage("--collision must be bgk, trt or mrt");
  o.steps += o.steps % 2;  // whole AA step pairs
  return o;
}

CollisionModel model_of(const std::string& s) {
  return s == "bgk" ? CollisionModel::BGK : s == "mrt" ? CollisionModel::MRT : CollisionModel::TRT;
}

// In-place update bandwidth in bytes/s summed over all ranks.
double inplace_bandwidth(std::size_t doubles_per_rank) {
  std::vector<double> a(doubles_per_rank, 1.0);
  double best = 1e300;
  for (int pass = 0; pass < 5; ++pass) {
    MPI_Barrier(MPI_COMM_WORLD);
    const double t0 = MPI_Wtime();
    const double s = 1.0 + 1e-9 * pass;
    double* p = a.data();
    for (std::size_t i = 0; i < a.size(); ++i) p[i] *= s;
    MPI_Barrier(MPI_COMM_WORLD);
    best = std::min(best, MPI_Wtime() - t0);
  }
  volatile double sink = a[a.size() / 2];
  (void)sink;
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  return 2.0 * sizeof(double) * doubles_per_rank * ranks / best;
}

constexpr int kRepetitions = 5;  // odd: the median is one of them

struct Result {
  double mlups;       // best of the repetitions
  std::string name;
  double ratio;       // median over the repetitions of bytes/s over the adjacent bandwidth (header)
  double bandwidth;   // the highest bandwidth figure around this kernel's repetitions [bytes/s]
  double ratio_min, ratio_max;
};

Result run(const Options& o, const std::string& collision, bool force, double les, std::size_t probe_doubles,
           double bytes) {
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  FluidConfig cfg;
  cfg.collision = model_of(collision);
  cfg.precision = o.precision;
  cfg.tau = 0.6;
  cfg.smagorinsky = les;
  if (force) cfg.body_force = {1e-7, 0, 0};
  for (auto& f : cfg.faces) f.type = FaceType::Periodic;
  cfg.diagnostics_every = 0;
  const Int3 global{o.n, o.n, o.n};
  Solver s(MPI_COMM_WORLD, Decomposition::uniform(global, Decomposition::balanced_procs(ranks, global), {true, true, true}), cfg);
  s.initialise([](int x, int y, int z, double& rho, std::array<double, 3>& u) {
    rho = 1.0;
    u = {1e-3 * ((x * 7 + y * 3 + z) % 5), 0, 0};
  });
  s.run(2);  // warm up: page in, first halo exchange
  Result r{};  // the ratios are set from the sorted repetitions below
  r.name = s.sweep_name();
  std::vector<double> ratios;
  double before = inplace_bandwidth(probe_doubles);
  for (int repeat = 0; repeat < kRepetitions; ++repeat) {
    MPI_Barrier(MPI_COMM_WORLD);
    const double t0 = MPI_Wtime();
    s.run(o.steps);
    MPI_Barrier(MPI_COMM_WORLD);
    const double mlups = double(o.n) * o.n * o.n * o.steps / (MPI_Wtime() - t0) / 1e6;
    const double after = inplace_bandwidth(probe_doubles);
    ratios.push_back(mlups * 1e6 * bytes / std::max(before, after));
    r.mlups = std::max(r.mlups, mlups);
    r.bandwidth = std::max({r.bandwidth, before, after});
    before = after;
  }
  std::sort(ratios.begin(), ratios.end());
  r.ratio = ratios[ratios.size() / 2];
  r.ratio_min = ratios.front();
  r.ratio_max = ratios.back();
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  const Options o = parse(argc, argv);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const double bytes = bytes_per_cell_update(o.precision);
  const std::size_t cells_per_rank = std::size_t(o.n) * o.n * o.n / ranks;
  const std::size_t doubles_per_rank = d3q19::Q * cells_per_rank * population_bytes(o.precision) / sizeof(double);
  auto report = [&](const Result& r) {
    if (rank == 0)
      std::printf("lbm-bench: kernel %-12s n %d ranks %d steps %d  %8.1f MLUPS  %6.1f GB/s  bw_ratio %.3f "
                  "(%.3f-%.3f, bandwidth %.1f GB/s)\n",
                  r.name.c_str(), o.n, ranks, o.steps, r.mlups, r.mlups * bytes / 1e3, r.ratio, r.ratio_min,
                  r.ratio_max, r.bandwidth / 1e9);
  };
  std::vector<Result> results;
  if (o.all) {  // every operator, and TRT with forcing / LES switched on
    for (const char* c : {"bgk", "trt", "mrt"}) results.push_back(run(o, c, false, 0, doubles_per_rank, bytes));
    results.push_back(run(o, "trt", true, 0, doubles_per_rank, bytes));
    results.push_back(run(o, "trt", false, 0.1, doubles_per_rank, bytes));
  }
  const Result main_result = run(o, o.collision, o.force, o.les, doubles_per_rank, bytes);
  results.push_back(main_result);
  for (const Result& r : results) report(r);
  if (rank == 0)
    std::printf("{\"mlups\": %.2f, \"bytes_per_cell\": %.0f, \"bandwidth_gbs\": %.2f, \"bw_ratio\": %.4f, "
                "\"bw_ratio_min\": %.4f, \"bw_ratio_max\": %.4f, "
                "\"ranks\": %d, \"n\": %d, \"steps\": %d, \"kernel\": \"%s\", \"precision\": \"%s\"}\n",
                main_result.mlups, bytes, main_result.bandwidth / 1e9, main_result.ratio, main_result.ratio_min,
                main_result.ratio_max, ranks, o.n, o.steps, main_result.name.c_str(), to_string(o.precision));
  MPI_Finalize();
  return 0;
}
