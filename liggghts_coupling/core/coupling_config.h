#pragma once
// The arguments of `fix ID group-ID lbm_couple keyword value ...`, parsed into SI values, before any check
// against LIGGGHTS' state (box, time step, boundaries: see time_stepping.h, lattice_decomposition.h,
// boundary_resolution.h). No LIGGGHTS type in here, so the parser is unit-tested on its own.
// Keywords, units and defaults are documented in liggghts_coupling/README.md.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace liggghts_coupling {

enum class Collision { bgk, trt, mrt };
enum class Precision { double_, float_ };  // storage of the populations (lbm::Precision)
enum class Method { psm, mem };
enum class Mode { two_way, one_way, none };
enum class SolidOperator { noble, superposition, bounce_back };  // PSM solid collision operator (lbm/coupling/psm/psm_coupling.h)
enum class Weighting { B1, B2, B3, step };  // PSM weighting (lbm/coupling/psm/psm_weighting.h)
enum class MemWalls { halfway, interpolated, central };  // MEM bounce-back rule (lbm/coupling/mem/mem_coupling.h)
enum class BcType { wall, moving_wall, velocity, pressure, outflow, periodic };
// Radius of the spheres as the fluid sees them: geometric; larger by the PSM calibration (lbm/coupling/psm/psm_radius.h), so
// that their hydrodynamic radius is the geometric one; geometric + a given shift in cells.
enum class HydroRadius { none, automatic, shift };

// face = 2*axis + (hi ? 1 : 0), the order of lbm::Face.
enum Face { xlo = 0, xhi, ylo, yhi, zlo, zhi };

struct FaceBc {
  BcType type = BcType::wall;
  std::array<double, 3> velocity{};  // moving_wall, velocity [m/s]
  double pressure = 0;               // pressure [Pa] relative to the reference pressure of the fluid at rest
};

struct TemplateFiles {
  std::string voxels, clump;
};

// keyword profile: plane-averaged profiles along an axis, every `every` LBM steps, to a CSV file (bed_profile.h).
struct ProfileConfig {
  int every = 0;  // 0: no profile
  int axis = 2;
  int bins = 0;
  std::string file;
};

// keyword balance: where the ranks' subdomains (LIGGGHTS' and the lattice's alike) are cut along one axis, set by
// the fix at its first run (core/load_balance.h).
struct BalanceConfig {
  int axis = -1;                   // -1: LIGGGHTS' cuts (uniform unless given otherwise)
  bool automatic = false;          // cuts that even out the estimated cost of the particles' covered cells
  std::vector<double> fractions;   // or the inner cuts as fractions of the box length, increasing, in (0, 1)
};

struct CouplingConfig {
  double dx = 0;              // lattice spacing [m]
  double nu = 0;              // kinematic viscosity [m^2/s]
  double rho = 0;             // fluid density [kg/m^3]
  std::optional<double> tau;  // relaxation time [-]; exactly one of tau, dt is set
  std::optional<double> dt;   // LBM time step [s]
  int every = 1;              // DEM steps per LBM step
  int substeps = 1;           // LBM steps per DEM step; every and substeps are never both above 1
  Collision collision = Collision::trt;
  Precision precision = Precision::double_;
  std::optional<double> les;  // Smagorinsky constant; empty: no LES
  Method method = Method::psm;
  Mode mode = Mode::two_way;
  bool torque = true;
  bool buoyancy = true;
  std::array<std::optional<FaceBc>, 6> bc;  // empty: periodic where LIGGGHTS is periodic, else wall
  std::array<double, 3> body_force{};       // force density on the fluid [N/m^3]
  long long init_steps = 0;                 // fluid-only LBM steps before the coupling starts
  std::array<double, 3> init_velocity{};    // uniform fluid velocity at the start [m/s]
  int output_every = 0;                     // LBM steps between fluid outputs; 0: no output
  std::string output_prefix;
  std::optional<double> u_max;  // largest expected fluid speed [m/s], for the Mach check
  int diagnostics_every = 100;  // LBM steps between mass/Mach/NaN checks; 0: never
  SolidOperator solid_operator = SolidOperator::noble;
  Weighting weighting = Weighting::B2;
  int subcells = 8;             // sub-cell samples per axis for the solid fraction; 0: closed-form estimate
  MemWalls mem_walls = MemWalls::halfway;
  bool mem_cells = true;        // method mem: the covered / uncovered cells' momentum exchanged with the particle
  HydroRadius hydrodynamic_radius = HydroRadius::none;
  double radius_shift = 0;      // [cells], with HydroRadius::shift
  // How the fluid sees a multisphere body: the union of its spheres (no templates), or one of its voxel templates,
  // each a voxel file and the clump file its bodies were made from (scripts/lbm-shapes clump).
  std::vector<TemplateFiles> templates;
  bool shape_template() const { return !templates.empty(); }
  ProfileConfig profile;
  // Heights along the flow axis [m above the box's lower face] between which the pressure drop is measured;
  // empty: the centres of the first and last lattice planes.
  std::optional<std::array<double, 2>> pressure_drop_heights;
  double bed_height_fraction = 0.99;  // the bed height is the height below which this share of solid volume lies
  // Lubrication correction of near contacts (core/lubrication.h): cut-offs in cells, the minimum gap as a fraction
  // of the (smaller) radius.
  bool lubrication = false;
  double lubrication_cutoff_normal = 2.0 / 3.0;
  double lubrication_cutoff_tangential = 0.5;
  double lubrication_min_gap = 1e-3;
  BalanceConfig balance;
};

// arg[0..narg-1] are the arguments after the style name. Throws CouplingError with the user-facing message.
CouplingConfig parse_coupling_args(int narg, const char* const* arg);

const char* to_string(Collision c);
const char* to_string(Precision p);
const char* to_string(Method m);
const char* to_string(Mode m);
const char* to_string(BcType t);
const char* to_string(SolidOperator o);
const char* to_string(Weighting w);
const char* to_string(MemWalls m);
const char* face_name(int face);

}  // namespace liggghts_coupling
