#include "core/coupling_config.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

#include "core/coupling_error.h"

namespace liggghts_coupling {
namespace {

const char* const kKeywords =
    "dx nu rho tau dt every substeps collision precision les method mode torque buoyancy bc body_force init "
    "init_velocity output u_max diagnostics solid_operator weighting subcells mem_walls mem_cells hydrodynamic_radius shape "
    "profile pressure_drop bed_height lubrication lubrication_cutoff lubrication_min_gap balance";
bool is_keyword(const std::string& word) {
  std::istringstream names(kKeywords);
  std::string name;
  while (names >> name)
    if (name == word) return true;
  return false;
}

const char* const kBcWhere = "a face (xlo xhi ylo yhi zlo zhi) or an axis (x y z)";
const char* const kBcTypes = "wall, moving_wall, velocity, pressure, outflow or periodic";
const char* const kAxisNames = "xyz";

std::string format(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

[[noreturn]] void fail_value(const std::string& what, const std::string& expects, const char* got) {
  throw CouplingError("keyword '" + what + "' expects " + expects + ", got " +
                      (got ? "'" + std::string(got) + "'" : std::string("nothing")));
}

std::optional<double> to_double(const char* s) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s, &end);
  if (end == s || *end != '\0' || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
  return v;
}

// An integer; one beyond the range of long long reads as its nearest end (strtoll clamps), so that it is
// reported as too large or too small rather than as not an integer.
std::optional<long long> to_integer(const char* s) {
  char* end = nullptr;
  const long long v = std::strtoll(s, &end, 10);
  if (end == s || *end != '\0') return std::nullopt;
  return v;
}

// The largest count a keyword takes (int in the fix and in the library).
constexpr long long kIntMax = 2147483647;

// Reads the arguments left to right; every read checks that the argument exists before using it.
class ArgReader {
 public:
  ArgReader(int narg, const char* const* arg) : narg_(narg), arg_(arg) {}

  bool done() const { return next_ >= narg_; }
  // The next argument without consuming it; nullptr at the end.
  const char* peek() const { return done() ? nullptr : arg_[next_]; }
  const char* keyword() { return arg_[next_++]; }

  const char* word(const std::string& what, const std::string& expects) {
    if (done()) fail_value(what, expects, nullptr);
    return arg_[next_++];
  }

  template <class Ok>
  double number(const std::string& what, const std::string& expects, Ok ok) {
    const char* s = word(what, expects);
    const std::optional<double> v = to_double(s);
    if (!v || !ok(*v)) fail_value(what, expects, s);
    return *v;
  }

  long long integer(const std::string& what, const std::string& expects, long long min, long long max) {
    const char* s = word(what, expects);
    const std::optional<long long> v = to_integer(s);
    if (v && *v > max && max == kIntMax)
      throw CouplingError("keyword '" + what + "' expects " + expects + ", got '" + s + "': too large (max " +
                          std::to_string(kIntMax) + ")");
    if (!v || *v < min || *v > max) fail_value(what, expects, s);
    return *v;
  }

  std::array<double, 3> vector3(const std::string& what, const std::string& expects) {
    std::array<double, 3> v{};
    for (double& c : v) c = number(what, expects, [](double) { return true; });
    return v;
  }

  bool yes_no(const std::string& what) {
    const std::string s = word(what, "yes or no");
    if (s != "yes" && s != "no") fail_value(what, "yes or no", s.c_str());
    return s == "yes";
  }

  // One of names[0..n-1], returned as its index.
  template <size_t N>
  int choice(const std::string& what, const std::string& expects, const char* const (&names)[N]) {
    const char* s = word(what, expects);
    for (size_t i = 0; i < N; ++i)
      if (std::string(s) == names[i]) return static_cast<int>(i);
    fail_value(what, expects, s);
  }

 private:
  int narg_;
  const char* const* arg_;
  int next_ = 0;
};

const char* const kCollisionNames[] = {"bgk", "trt", "mrt"};
const char* const kPrecisionNames[] = {"double", "float"};
const char* const kMethodNames[] = {"psm", "mem"};
const char* const kModeNames[] = {"two-way", "one-way", "none"};
const char* const kBcTypeNames[] = {"wall", "moving_wall", "velocity", "pressure", "outflow", "periodic"};
const char* const kSolidOperatorNames[] = {"noble", "superposition", "bounce_back"};
const char* const kWeightingNames[] = {"B1", "B2", "B3", "step"};
const char* const kMemWallsNames[] = {"halfway", "interpolated", "central"};
const char* const kFaceNames[] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};
const char* const kWhereNames[] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi", "x", "y", "z"};

// bc FACE TYPE [values] | bc AXIS periodic
void parse_bc(ArgReader& in, CouplingConfig& c) {
  const int where = in.choice("bc", kBcWhere, kWhereNames);
  const std::string where_name = kWhereNames[where];
  const bool is_axis = where >= 6;
  const auto type = static_cast<BcType>(in.choice("bc " + where_name, kBcTypes, kBcTypeNames));
  const std::string what = "bc " + where_name + " " + to_string(type);

  if (is_axis && type != BcType::periodic)
    throw CouplingError("'" + what + "': an axis takes only 'periodic'; name a face (" + where_name + "lo or " +
                        where_name + "hi) for '" + to_string(type) + "'");
  if (!is_axis && type == BcType::periodic)
    throw CouplingError("'" + what + "': periodicity belongs to an axis, write 'bc " + where_name.substr(0, 1) +
                        " periodic'");

  FaceBc bc;
  bc.type = type;
  if (type == BcType::moving_wall || type == BcType::velocity)
    bc.velocity = in.vector3(what, "3 numbers (ux uy uz in m/s)");
  if (type == BcType::pressure)
    bc.pressure = in.number(what, "a pressure (Pa, relative to the reference)", [](double) { return true; });
  if (type == BcType::moving_wall && bc.velocity[where / 2] != 0) {
    const std::string u = std::string("u") + kAxisNames[where / 2];
    throw CouplingError("'" + what + "': the wall velocity must be tangential to the face (" + u + " = 0), got " +
                        u + " = " + format(bc.velocity[where / 2]) + " m/s");
  }

  const int first = is_axis ? 2 * (where - 6) : where;
  const int last = is_axis ? first + 1 : first;
  for (int f = first; f <= last; ++f) {
    if (c.bc[f]) throw CouplingError(std::string("bc for face '") + kFaceNames[f] + "' is given twice");
    c.bc[f] = bc;
  }
}

// profile N AXIS BINS FILE
void parse_profile(ArgReader& in, ProfileConfig& p) {
  constexpr long long kIntMax = 2147483647;
  p.every = static_cast<int>(in.integer("profile", "an integer >= 1 (LBM steps between profiles)", 1, kIntMax));
  const char* const axes[] = {"x", "y", "z"};
  p.axis = in.choice("profile", "an axis (x, y or z) after the interval", axes);
  p.bins = static_cast<int>(in.integer("profile", "an integer >= 1 (bins along the axis) after the axis", 1, kIntMax));
  p.file = in.word("profile", "a CSV file name after the bins");
}

// balance AXIS auto | f1 [f2 ...]: the fractions run up to the next keyword (their count, one less than the
// processors along the axis, is checked against LIGGGHTS' grid at the first run).
void parse_balance(ArgReader& in, BalanceConfig& b) {
  const char* const axes[] = {"x", "y", "z"};
  b.axis = in.choice("balance", "an axis (x, y or z)", axes);
  const char* expects = "auto or the inner cuts as increasing fractions of the box length in (0, 1) after the axis";
  const char* first = in.word("balance", expects);
  if (std::string(first) == "auto") {
    b.automatic = true;
    return;
  }
  double last = 0;
  for (const char* s = first;; s = in.word("balance", expects)) {
    const std::optional<double> v = to_double(s);
    if (!v || !(*v > last && *v < 1)) fail_value("balance", expects, s);
    b.fractions.push_back(last = *v);
    if (!in.peek() || is_keyword(in.peek())) break;
  }
}

void parse_keyword(const std::string& kw, ArgReader& in, CouplingConfig& c) {
  const auto positive = [](double v) { return v > 0; };

  if (kw == "dx") {
    c.dx = in.number(kw, "a length > 0 (m)", positive);
  } else if (kw == "nu") {
    c.nu = in.number(kw, "a kinematic viscosity > 0 (m^2/s)", positive);
  } else if (kw == "rho") {
    c.rho = in.number(kw, "a density > 0 (kg/m^3)", positive);
  } else if (kw == "tau") {
    c.tau = in.number(kw, "a number > 0.5", [](double v) { return v > 0.5; });
  } else if (kw == "dt") {
    c.dt = in.number(kw, "a time step > 0 (s)", positive);
  } else if (kw == "every") {
    c.every = static_cast<int>(in.integer(kw, "an integer >= 1 (DEM steps per LBM step)", 1, kIntMax));
  } else if (kw == "substeps") {
    c.substeps = static_cast<int>(in.integer(kw, "an integer >= 1 (LBM steps per DEM step)", 1, kIntMax));
  } else if (kw == "collision") {
    c.collision = static_cast<Collision>(in.choice(kw, "bgk, trt or mrt", kCollisionNames));
  } else if (kw == "precision") {
    c.precision = static_cast<Precision>(in.choice(kw, "double or float", kPrecisionNames));
  } else if (kw == "les") {
    c.les = in.number(kw, "a Smagorinsky constant > 0", positive);
  } else if (kw == "method") {
    c.method = static_cast<Method>(in.choice(kw, "psm or mem", kMethodNames));
  } else if (kw == "mode") {
    c.mode = static_cast<Mode>(in.choice(kw, "two-way, one-way or none", kModeNames));
  } else if (kw == "torque") {
    c.torque = in.yes_no(kw);
  } else if (kw == "buoyancy") {
    c.buoyancy = in.yes_no(kw);
  } else if (kw == "bc") {
    parse_bc(in, c);
  } else if (kw == "body_force") {
    c.body_force = in.vector3(kw, "3 numbers (fx fy fz in N/m^3)");
  } else if (kw == "init") {
    c.init_steps = in.integer(kw, "an integer >= 0 (fluid-only LBM steps)", 0, kIntMax);
  } else if (kw == "init_velocity") {
    c.init_velocity = in.vector3(kw, "3 numbers (ux uy uz in m/s)");
  } else if (kw == "output") {
    c.output_every = static_cast<int>(in.integer(kw, "an integer >= 1 (LBM steps between outputs)", 1, kIntMax));
    c.output_prefix = in.word("output", "a file prefix after the interval");
  } else if (kw == "u_max") {
    c.u_max = in.number(kw, "a speed > 0 (m/s)", positive);
  } else if (kw == "diagnostics") {
    c.diagnostics_every = static_cast<int>(
        in.integer(kw, "an integer >= 0 (LBM steps between diagnostics, 0 = never)", 0, kIntMax));
  } else if (kw == "solid_operator") {
    c.solid_operator = static_cast<SolidOperator>(in.choice(kw, "noble, superposition or bounce_back", kSolidOperatorNames));
  } else if (kw == "weighting") {
    c.weighting = static_cast<Weighting>(in.choice(kw, "B1, B2, B3 or step", kWeightingNames));
  } else if (kw == "subcells") {
    c.subcells = static_cast<int>(
        in.integer(kw, "an integer from 0 to 64 (samples per axis, 0 = closed-form estimate)", 0, 64));
  } else if (kw == "mem_walls") {
    c.mem_walls = static_cast<MemWalls>(in.choice(kw, "halfway, interpolated or central", kMemWallsNames));
  } else if (kw == "mem_cells") {
    c.mem_cells = in.yes_no(kw);
  } else if (kw == "hydrodynamic_radius") {
    // Up to +0.5 cells: the enlarged sphere stays within the ghost margin of 1.5 dx (ghost_cut_needed).
    const char* expects = "none, auto or a radius shift in cells from -1 to 0.5";
    const std::string v = in.word(kw, expects);
    if (v == "none") c.hydrodynamic_radius = HydroRadius::none;
    else if (v == "auto") c.hydrodynamic_radius = HydroRadius::automatic;
    else {
      const std::optional<double> shift = to_double(v.c_str());
      if (!shift || !(*shift >= -1 && *shift <= 0.5)) fail_value(kw, expects, v.c_str());
      c.hydrodynamic_radius = HydroRadius::shift;
      c.radius_shift = *shift;
    }
  } else if (kw == "shape") {
    const char* const names[] = {"union", "template"};
    if (in.choice(kw, "union or template VOXEL_FILE CLUMP_FILE [VOXEL_FILE CLUMP_FILE ...]", names) == 0) return;
    // Pairs of files up to the next keyword of the fix (or the end).
    do {
      TemplateFiles t;
      t.voxels = in.word("shape template", "a voxel file (.vox raw or .h5) and a clump file");
      const std::string expects = "a clump file (written by lbm-shapes clump) after the voxel file " + t.voxels;
      t.clump = in.word("shape template", expects);
      if (is_keyword(t.clump)) fail_value("shape template", expects, t.clump.c_str());
      c.templates.push_back(t);
    } while (in.peek() && !is_keyword(in.peek()));
  } else if (kw == "profile") {
    parse_profile(in, c.profile);
  } else if (kw == "balance") {
    parse_balance(in, c.balance);
  } else if (kw == "pressure_drop") {
    const auto any = [](double) { return true; };
    const char* expects = "2 heights along the flow axis (m above the box's lower face, lower first)";
    const double lo = in.number(kw, expects, any);
    const double hi = in.number(kw, expects, [lo](double v) { return v > lo; });
    c.pressure_drop_heights = std::array<double, 2>{lo, hi};
  } else if (kw == "bed_height") {
    c.bed_height_fraction =
        in.number(kw, "a fraction > 0 and <= 1 of the solid volume", [](double v) { return v > 0 && v <= 1; });
  } else if (kw == "lubrication") {
    c.lubrication = in.yes_no(kw);
  } else if (kw == "lubrication_cutoff") {
    // Beyond a few cells the fluid resolves the gap itself.
    const char* expects = "two gaps in cells (normal, tangential), each > 0 and at most 4";
    const auto gap = [](double v) { return v > 0 && v <= 4; };
    c.lubrication_cutoff_normal = in.number(kw, expects, gap);
    c.lubrication_cutoff_tangential = in.number(kw, expects, gap);
  } else if (kw == "lubrication_min_gap") {
    c.lubrication_min_gap =
        in.number(kw, "a fraction of the radius > 0 and at most 0.1", [](double v) { return v > 0 && v <= 0.1; });
  } else {
    throw CouplingError("unknown keyword '" + kw + "'; valid keywords: " + kKeywords);
  }
}

}  // namespace

CouplingConfig parse_coupling_args(int narg, const char* const* arg) {
  CouplingConfig c;
  ArgReader in(narg, arg);
  std::set<std::string> seen;
  while (!in.done()) {
    const std::string kw = in.keyword();
    if (kw != "bc" && !seen.insert(kw).second) throw CouplingError("keyword '" + kw + "' is given twice");
    parse_keyword(kw, in, c);
  }

  if (!seen.count("dx")) throw CouplingError("missing required keyword 'dx' (lattice spacing, m)");
  if (!seen.count("nu")) throw CouplingError("missing required keyword 'nu' (kinematic viscosity, m^2/s)");
  if (!seen.count("rho")) throw CouplingError("missing required keyword 'rho' (fluid density, kg/m^3)");
  if (c.tau && c.dt) throw CouplingError("give either 'tau' or 'dt', not both");
  if (!c.tau && !c.dt)
    throw CouplingError("missing keyword 'tau' (relaxation time) or 'dt' (LBM time step, s): give exactly one");
  if (c.precision == Precision::float_ && c.method == Method::mem)
    throw CouplingError("keyword 'precision': float is available with method psm only (method mem needs precision "
                        "double)");
  if (seen.count("mem_walls") && c.method != Method::mem)
    throw CouplingError("keyword 'mem_walls' needs method mem (method psm sets its spheres with solid_operator "
                        "and weighting)");
  if (seen.count("mem_cells") && c.method != Method::mem)
    throw CouplingError("keyword 'mem_cells' needs method mem");
  if (seen.count("every") && seen.count("substeps")) throw CouplingError("give either 'every' or 'substeps', not both");
  for (const char* kw : {"lubrication_cutoff", "lubrication_min_gap"})
    if (seen.count(kw) && !c.lubrication)
      throw CouplingError(std::string("keyword '") + kw + "' needs 'lubrication yes'");
  if (c.balance.axis >= 0 && c.mode == Mode::none)
    throw CouplingError("keyword 'balance': needs the fluid (mode two-way or one-way), not mode none");
  if (c.lubrication && c.mode == Mode::none)
    throw CouplingError("keyword 'lubrication': needs the fluid (mode two-way or one-way), not mode none");
  return c;
}

const char* to_string(Collision c) { return kCollisionNames[static_cast<int>(c)]; }
const char* to_string(Precision p) { return kPrecisionNames[static_cast<int>(p)]; }
const char* to_string(Method m) { return kMethodNames[static_cast<int>(m)]; }
const char* to_string(Mode m) { return kModeNames[static_cast<int>(m)]; }
const char* to_string(BcType t) { return kBcTypeNames[static_cast<int>(t)]; }
const char* to_string(SolidOperator o) { return kSolidOperatorNames[static_cast<int>(o)]; }
const char* to_string(Weighting w) { return kWeightingNames[static_cast<int>(w)]; }
const char* to_string(MemWalls m) { return kMemWallsNames[static_cast<int>(m)]; }
const char* face_name(int face) { return kFaceNames[face]; }

}  // namespace liggghts_coupling
