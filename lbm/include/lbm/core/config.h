#pragma once
// What a fluid scene asks for, in lattice units: the collision operator and its options, body force, and the
// condition on each of the six faces of the box. Everything switched off here costs nothing in the sweep.
#include <array>
#include <string>

namespace lbm {

enum class CollisionModel { BGK, TRT, MRT };

// How the populations are stored. Float stores f_i - w_i, the deviation from the fluid at rest
// (src/core/population_storage.h): half the memory and traffic of double; TRT and BGK then compute in float, MRT
// in double (src/kernels/collision.h).
enum class Precision { Double, Float };

enum class FaceType {
  Periodic,    // the opposite face is the neighbour
  Wall,        // halfway bounce-back, no slip
  MovingWall,  // halfway bounce-back with wall velocity (Ladd 1994): tangential velocity drives the flow
  Velocity,    // velocity inlet: bounce-back with the inflow velocity; injects exactly rho0*u per face cell and step
  Pressure,    // pressure outlet: anti-bounce-back to the density rho_out (Ginzburg 2008), velocity free
  Outflow,     // open outlet at the reference pressure (rho 1): a Pressure face whose density need not be given
};

enum Face { XLO = 0, XHI = 1, YLO = 2, YHI = 3, ZLO = 4, ZHI = 5 };

struct FaceCondition {
  FaceType type = FaceType::Wall;
  std::array<double, 3> velocity{};  // MovingWall, Velocity: lattice velocity of the wall / the inflow
  double density = 1.0;              // Pressure: lattice density rho_out = 1 + 3*(p - p0) in lattice units
};

struct FluidConfig {
  CollisionModel collision = CollisionModel::TRT;
  Precision precision = Precision::Double;  // storage of the populations
  double tau = 0.6;               // relaxation time of the shear stress, nu = (tau - 1/2)/3
  double trt_magic = 3.0 / 16.0;  // TRT/MRT Lambda: 1/4 most stable, 1/12 advection, 1/6 diffusion, 3/16 exact walls
  double smagorinsky = 0.0;       // Smagorinsky constant C_s; 0 switches LES off
  std::array<double, 3> body_force{};     // force density on the fluid (Guo forcing); all zero switches it off
  std::array<FaceCondition, 6> faces{};   // XLO, XHI, YLO, YHI, ZLO, ZHI
  int diagnostics_every = 100;    // steps between stability checks (NaN, Mach); 0 = never
  double mach_limit = 0.5;        // a run whose max |u|/c_s exceeds this is stopped as unstable

  // Throws lbm::Error naming the bad value (tau, magic, smagorinsky, periodic faces in pairs, ...).
  void validate() const;
};

const char* to_string(CollisionModel m);
const char* to_string(Precision p);
const char* to_string(FaceType t);
const char* face_name(int face);

}  // namespace lbm
