// Decaying shear wave in a periodic box: the measured viscosity must equal nu = (tau - 1/2)/3.
//
//   u_x(y, t) = U exp(-nu k^2 t) sin(k y),  k = 2 pi / N        periodic in x, y, z
//
// Reference: the analytic decay of the linearised Navier-Stokes equations. The amplitude is projected onto
// sin(k y) at two times after the start-up transient; nu = ln(A1/A2) / (k^2 (t2 - t1)).
// Tolerance 1 %: the O(k^2) lattice dispersion at N = 32 is ~0.1 %, so 1 % catches any wrong relaxation rate.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "scene.h"

using namespace lbm;

namespace {

double measured_viscosity(CollisionModel model, double tau, Precision precision = Precision::Double) {
  const int N = 32;
  FluidConfig cfg = test::periodic_config(model, tau);
  cfg.precision = precision;
  auto s = test::make_solver(cfg, {2, N, 2});
  const double k = 2 * M_PI / N, U = 1e-3;
  s->initialise([&](int, int y, int, double& rho, std::array<double, 3>& u) {
    rho = 1.0;
    u = {U * std::sin(k * (y + 0.5)), 0, 0};
  });
  auto amplitude = [&] {
    return test::global_sum(*s, [&](int, int y, int, double, const std::array<double, 3>& u) {
             return u[0] * std::sin(k * (y + 0.5));
           }) * 2.0 / (2 * N * 2);
  };
  const long t1 = 100, t2 = 600;
  s->run(t1);
  const double a1 = amplitude();
  s->run(t2 - t1);
  const double a2 = amplitude();
  return std::log(a1 / a2) / (k * k * (t2 - t1));
}

struct Case {
  CollisionModel model;
  double tau;
};

class ShearWave : public ::testing::TestWithParam<Case> {};

TEST_P(ShearWave, ViscosityMatchesTau) {
  const Case c = GetParam();
  const double nu_expected = (c.tau - 0.5) / 3.0;
  const double nu = measured_viscosity(c.model, c.tau);
  EXPECT_NEAR(nu / nu_expected, 1.0, 0.01) << to_string(c.model) << " tau " << c.tau << ": nu " << nu
                                           << " expected " << nu_expected;
}

INSTANTIATE_TEST_SUITE_P(AllOperators, ShearWave,
                         ::testing::Values(Case{CollisionModel::BGK, 0.6}, Case{CollisionModel::BGK, 1.2},
                                           Case{CollisionModel::TRT, 0.6}, Case{CollisionModel::TRT, 1.2},
                                           Case{CollisionModel::MRT, 0.6}, Case{CollisionModel::MRT, 1.2}));

// Populations stored in float (f_i - w_i; FluidConfig::precision): the wave decays as in double to 1e-4.
// Measured nu_float / nu_double - 1 at tau 0.6 / 0.8 / 1.2: MRT (double arithmetic on float storage) -5e-8 / -8e-9
// / +3e-8, float's 6e-8 per stored value not accumulating into the decay rate; BGK and TRT computing in float
// -3.8e-5 / -9.7e-6 / -2.7e-6 and -8.8e-6 / -7.0e-6 / -4.3e-6, a small systematic shift growing as tau -> 1/2 (not
// traced to its rounding). Bounds: 1e-4 for float arithmetic, far below the lattice's own error at any resolution
// used here; 1e-6 for double arithmetic on float storage, whose rounding does not accumulate into the decay rate.
TEST(ShearWave, FloatStorageDecaysAsDouble) {
  for (auto [model, bound] : {std::pair{CollisionModel::BGK, 1e-4}, std::pair{CollisionModel::TRT, 1e-4},
                              std::pair{CollisionModel::MRT, 1e-6}}) {
    const double nu_d = measured_viscosity(model, 0.6);
    const double nu_f = measured_viscosity(model, 0.6, Precision::Float);
    EXPECT_NEAR(nu_f / nu_d, 1.0, bound) << to_string(model) << ": double " << nu_d << ", float " << nu_f;
  }
}

}  // namespace
