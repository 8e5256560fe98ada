// Populations stored in float as f_i - w_i (FluidConfig::precision, lbm/src/core/population_storage.h) against the
// same runs in double.
//
//   closed box with an obstacle and a swirl, 1000 steps: mass conserved to float round-off
//   closed box at rest, 1000 steps: stays at rest to double round-off
//   (the shear wave decays as in double: test_shear_wave.cpp; Poiseuille plates keep double's profile:
//   test_channel_flows.cpp)
//
// Tolerances from float's epsilon, 2^-24 = 6e-8 relative to the stored deviations g_i = f_i - w_i:
//   mass: every stored value is rounded once per step, by at most 2^-24 |g|, uniformly distributed and unbiased
//     (round to nearest). The swirl has |g| ~ 1e-3 (u <= 0.02, |rho - 1| <= 1e-3): the 3.3e7 roundings of 1728
//     cells x 19 x 1000 steps add up like a random walk, sqrt(3.3e7) x 2^-24 x 1e-3 / sqrt(3) = 2e-7 absolute,
//     1.2e-10 of the mass (mrt, which computes in double: measured 0.3-2e-11). BGK and TRT compute in float
//     (kernels/collision.h): ~5 more roundings per value, sqrt(5) x that, 3e-10 (measured 1.8e-10 / 1.9e-10).
//     Bound 1e-9;
//     the worst case, all roundings of one sign, would be 1e-6, and a missing shift anywhere loses O(w_i) = 1e-2
//     per cell. Unshifted float (f ~ w_i stored) would round ~1e-8 absolute per value instead of ~6e-11, a hundred
//     times more; so would the float TRT with drho rounded as (1 + drho) - 1 (measured 6e-8), and without its rest
//     population taking what the moving ones leave, the float weights' sums gain rho u^2 2^-24 per cell and step
//     (measured 2e-9).
//   rest: g = 0 is stored exactly; what the collision returns differs from 0 only by the round-off of sum_i w_i
//     in double, and not at all in BGK's and TRT's float (g_eq = 0 at rest): 1e-13 (measured 2e-16 / 0).
#include <gtest/gtest.h>

#include <cmath>

#include "scene.h"

using namespace lbm;

namespace {

FluidConfig with_precision(FluidConfig cfg, Precision p) {
  cfg.precision = p;
  return cfg;
}

void swirl(int x, int y, int z, double& rho, std::array<double, 3>& u) {
  rho = 1.0 + 1e-3 * std::sin(0.7 * x + 0.3 * y);
  u = {0.02 * std::sin(0.5 * y + 0.2 * z), 0.02 * std::cos(0.4 * x), 0.01 * std::sin(0.3 * (x + y + z))};
}

TEST(FloatStorage, MassConservedToFloatRoundOff) {
  for (auto model : {CollisionModel::BGK, CollisionModel::TRT, CollisionModel::MRT}) {
    FluidConfig cfg = with_precision(test::periodic_config(model, 0.7), Precision::Float);
    for (auto& f : cfg.faces) f.type = FaceType::Wall;
    auto s = test::make_solver(cfg, {12, 12, 12});
    s->set_solid([](int x, int y, int z) { return x >= 4 && x < 7 && y >= 5 && y < 9 && z >= 3 && z < 6; });
    s->initialise(swirl);
    const double m0 = s->diagnostics().mass;
    s->run(1000);
    const Diagnostics d = s->diagnostics();
    EXPECT_TRUE(d.finite);
    EXPECT_LT(std::abs(d.mass - m0) / m0, 1e-9) << to_string(model) << ": mass " << m0 << " -> " << d.mass;
    EXPECT_NE(s->sweep_name().find("+float"), std::string::npos) << s->sweep_name();
  }
}

TEST(FloatStorage, FluidAtRestStaysAtRest) {
  // g = 0 at rest is stored exactly, and the float collisions (BGK, TRT) of a resting cell return g_eq = 0: the
  // fluid stays at rest exactly (in double arithmetic it would be to the round-off of sum_i w_i).
  for (auto model : {CollisionModel::BGK, CollisionModel::TRT}) {
    FluidConfig cfg = with_precision(test::periodic_config(model, 0.7), Precision::Float);
    for (auto& f : cfg.faces) f.type = FaceType::Wall;
    auto s = test::make_solver(cfg, {8, 8, 8});
    const double m0 = s->diagnostics().mass;
    s->run(1000);
    const Diagnostics d = s->diagnostics();
    EXPECT_LT(std::abs(d.mass - m0) / m0, 1e-13) << to_string(model) << ": mass " << m0 << " -> " << d.mass;
    EXPECT_LT(d.max_speed, 1e-15) << to_string(model);
    EXPECT_NE(s->sweep_name().find("+float"), std::string::npos) << s->sweep_name();
  }
}

}  // namespace
