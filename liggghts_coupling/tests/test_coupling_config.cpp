// Parser of `fix ID group lbm_couple ...`: one test per error message, matching the exact text, then the valid
// calls pass and the defaults are those the README lists.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/coupling_config.h"
#include "core/coupling_error.h"

namespace lc = liggghts_coupling;

namespace {

const std::vector<std::string> kRequired = {"dx", "5e-4", "nu", "1e-6", "rho", "1000", "tau", "0.6"};

lc::CouplingConfig parse(const std::vector<std::string>& args) {
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  return lc::parse_coupling_args(static_cast<int>(argv.size()), argv.data());
}

// The required keywords followed by `extra`.
lc::CouplingConfig parse_with(const std::vector<std::string>& extra) {
  std::vector<std::string> args = kRequired;
  args.insert(args.end(), extra.begin(), extra.end());
  return parse(args);
}

std::string error_of(const std::vector<std::string>& args) {
  try {
    parse(args);
  } catch (const lc::CouplingError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string error_with(const std::vector<std::string>& extra) {
  std::vector<std::string> args = kRequired;
  args.insert(args.end(), extra.begin(), extra.end());
  return error_of(args);
}

}  // namespace

// --- values of the scalar keywords ---

TEST(CouplingConfig, MissingValue) {
  EXPECT_EQ(error_of({"dx"}), "keyword 'dx' expects a length > 0 (m), got nothing");
}
TEST(CouplingConfig, NegativeDx) {
  EXPECT_EQ(error_of({"dx", "-1"}), "keyword 'dx' expects a length > 0 (m), got '-1'");
}
TEST(CouplingConfig, NotANumber) {
  EXPECT_EQ(error_of({"dx", "5e-4m"}), "keyword 'dx' expects a length > 0 (m), got '5e-4m'");
}
TEST(CouplingConfig, NonFiniteNumber) {
  EXPECT_EQ(error_of({"dx", "inf"}), "keyword 'dx' expects a length > 0 (m), got 'inf'");
}
TEST(CouplingConfig, BadNu) {
  EXPECT_EQ(error_of({"nu", "0"}), "keyword 'nu' expects a kinematic viscosity > 0 (m^2/s), got '0'");
}
TEST(CouplingConfig, BadRho) {
  EXPECT_EQ(error_of({"rho", "-1000"}), "keyword 'rho' expects a density > 0 (kg/m^3), got '-1000'");
}
TEST(CouplingConfig, TauAtMostHalf) {
  EXPECT_EQ(error_of({"tau", "0.4"}), "keyword 'tau' expects a number > 0.5, got '0.4'");
  EXPECT_EQ(error_of({"tau", "0.5"}), "keyword 'tau' expects a number > 0.5, got '0.5'");
}
TEST(CouplingConfig, BadDt) {
  EXPECT_EQ(error_of({"dt", "0"}), "keyword 'dt' expects a time step > 0 (s), got '0'");
}
TEST(CouplingConfig, BadEvery) {
  EXPECT_EQ(error_with({"every", "0"}), "keyword 'every' expects an integer >= 1 (DEM steps per LBM step), got '0'");
}
TEST(CouplingConfig, TooLargeInteger) {
  EXPECT_EQ(error_with({"every", "1000000000000"}),
            "keyword 'every' expects an integer >= 1 (DEM steps per LBM step), got '1000000000000': too large (max "
            "2147483647)");
  EXPECT_EQ(error_with({"diagnostics", "99999999999999999999999"}),
            "keyword 'diagnostics' expects an integer >= 0 (LBM steps between diagnostics, 0 = never), got "
            "'99999999999999999999999': too large (max 2147483647)");
  EXPECT_EQ(error_with({"init", "-99999999999999999999999"}),
            "keyword 'init' expects an integer >= 0 (fluid-only LBM steps), got '-99999999999999999999999'");
}
TEST(CouplingConfig, NonIntegerSubsteps) {
  EXPECT_EQ(error_with({"substeps", "1.5"}),
            "keyword 'substeps' expects an integer >= 1 (LBM steps per DEM step), got '1.5'");
}
TEST(CouplingConfig, BadCollision) {
  EXPECT_EQ(error_with({"collision", "srt"}), "keyword 'collision' expects bgk, trt or mrt, got 'srt'");
}
TEST(CouplingConfig, BadLes) {
  EXPECT_EQ(error_with({"les", "-0.1"}), "keyword 'les' expects a Smagorinsky constant > 0, got '-0.1'");
}
TEST(CouplingConfig, BadPrecision) {
  EXPECT_EQ(error_with({"precision", "half"}), "keyword 'precision' expects double or float, got 'half'");
}
TEST(CouplingConfig, PrecisionFloatNeedsPsm) {
  EXPECT_EQ(parse_with({}).precision, lc::Precision::double_);
  EXPECT_EQ(parse_with({"precision", "float"}).precision, lc::Precision::float_);
  EXPECT_EQ(error_with({"method", "mem", "precision", "float"}),
            "keyword 'precision': float is available with method psm only (method mem needs precision double)");
}
TEST(CouplingConfig, BadMethod) {
  EXPECT_EQ(error_with({"method", "ibm"}), "keyword 'method' expects psm or mem, got 'ibm'");
}
TEST(CouplingConfig, BadMode) {
  EXPECT_EQ(error_with({"mode", "two_way"}), "keyword 'mode' expects two-way, one-way or none, got 'two_way'");
}
TEST(CouplingConfig, BadTorque) {
  EXPECT_EQ(error_with({"torque", "1"}), "keyword 'torque' expects yes or no, got '1'");
}
TEST(CouplingConfig, BadBuoyancy) {
  EXPECT_EQ(error_with({"buoyancy"}), "keyword 'buoyancy' expects yes or no, got nothing");
}
TEST(CouplingConfig, BadBodyForce) {
  EXPECT_EQ(error_with({"body_force", "0", "0"}),
            "keyword 'body_force' expects 3 numbers (fx fy fz in N/m^3), got nothing");
  EXPECT_EQ(error_with({"init_velocity", "0", "x", "1"}),
            "keyword 'init_velocity' expects 3 numbers (ux uy uz in m/s), got 'x'");
}
TEST(CouplingConfig, BadInit) {
  EXPECT_EQ(error_with({"init", "-1"}), "keyword 'init' expects an integer >= 0 (fluid-only LBM steps), got '-1'");
}
TEST(CouplingConfig, BadOutputInterval) {
  EXPECT_EQ(error_with({"output", "0", "out/fluid"}),
            "keyword 'output' expects an integer >= 1 (LBM steps between outputs), got '0'");
}
TEST(CouplingConfig, MissingOutputPrefix) {
  EXPECT_EQ(error_with({"output", "500"}), "keyword 'output' expects a file prefix after the interval, got nothing");
}
TEST(CouplingConfig, BadUmax) {
  EXPECT_EQ(error_with({"u_max", "0"}), "keyword 'u_max' expects a speed > 0 (m/s), got '0'");
}
TEST(CouplingConfig, BadDiagnostics) {
  EXPECT_EQ(error_with({"diagnostics", "-5"}),
            "keyword 'diagnostics' expects an integer >= 0 (LBM steps between diagnostics, 0 = never), got '-5'");
}

// --- bc ---

TEST(CouplingConfig, BcBadFace) {
  EXPECT_EQ(error_with({"bc", "top", "wall"}),
            "keyword 'bc' expects a face (xlo xhi ylo yhi zlo zhi) or an axis (x y z), got 'top'");
}
TEST(CouplingConfig, BcBadType) {
  EXPECT_EQ(error_with({"bc", "zlo", "inlet"}),
            "keyword 'bc zlo' expects wall, moving_wall, velocity, pressure, outflow or periodic, got 'inlet'");
}
TEST(CouplingConfig, BcAxisNotPeriodic) {
  EXPECT_EQ(error_with({"bc", "x", "wall"}), "'bc x wall': an axis takes only 'periodic'; name a face (xlo or xhi) for 'wall'");
}
TEST(CouplingConfig, BcFacePeriodic) {
  EXPECT_EQ(error_with({"bc", "ylo", "periodic"}),
            "'bc ylo periodic': periodicity belongs to an axis, write 'bc y periodic'");
}
TEST(CouplingConfig, BcVelocityMissingComponent) {
  EXPECT_EQ(error_with({"bc", "zlo", "velocity", "0", "0"}),
            "keyword 'bc zlo velocity' expects 3 numbers (ux uy uz in m/s), got nothing");
}
TEST(CouplingConfig, BcMovingWallNormalVelocity) {
  EXPECT_EQ(error_with({"bc", "zhi", "moving_wall", "0.1", "0", "0.2"}),
            "'bc zhi moving_wall': the wall velocity must be tangential to the face (uz = 0), got uz = 0.2 m/s");
}
TEST(CouplingConfig, BcBadPressure) {
  EXPECT_EQ(error_with({"bc", "xhi", "pressure", "high"}),
            "keyword 'bc xhi pressure' expects a pressure (Pa, relative to the reference), got 'high'");
}
TEST(CouplingConfig, BcFaceGivenTwice) {
  EXPECT_EQ(error_with({"bc", "xlo", "wall", "bc", "x", "periodic"}), "bc for face 'xlo' is given twice");
}

// --- structure ---

TEST(CouplingConfig, UnknownKeyword) {
  EXPECT_EQ(error_with({"viscosity", "1e-6"}),
            "unknown keyword 'viscosity'; valid keywords: dx nu rho tau dt every substeps collision precision les "
            "method mode torque buoyancy bc body_force init init_velocity output u_max diagnostics solid_operator "
            "weighting subcells mem_walls mem_cells hydrodynamic_radius shape profile pressure_drop bed_height lubrication "
            "lubrication_cutoff lubrication_min_gap balance");
}
TEST(CouplingConfig, KeywordGivenTwice) {
  EXPECT_EQ(error_with({"every", "2", "every", "3"}), "keyword 'every' is given twice");
}
TEST(CouplingConfig, MissingDx) {
  EXPECT_EQ(error_of({"nu", "1e-6", "rho", "1000", "tau", "0.6"}),
            "missing required keyword 'dx' (lattice spacing, m)");
}
TEST(CouplingConfig, MissingNu) {
  EXPECT_EQ(error_of({"dx", "5e-4", "rho", "1000", "tau", "0.6"}),
            "missing required keyword 'nu' (kinematic viscosity, m^2/s)");
}
TEST(CouplingConfig, MissingRho) {
  EXPECT_EQ(error_of({"dx", "5e-4", "nu", "1e-6", "tau", "0.6"}),
            "missing required keyword 'rho' (fluid density, kg/m^3)");
}
TEST(CouplingConfig, TauAndDt) {
  EXPECT_EQ(error_with({"dt", "1e-4"}), "give either 'tau' or 'dt', not both");
}
TEST(CouplingConfig, NeitherTauNorDt) {
  EXPECT_EQ(error_of({"dx", "5e-4", "nu", "1e-6", "rho", "1000"}),
            "missing keyword 'tau' (relaxation time) or 'dt' (LBM time step, s): give exactly one");
}
TEST(CouplingConfig, EveryAndSubsteps) {
  EXPECT_EQ(error_with({"every", "2", "substeps", "3"}), "give either 'every' or 'substeps', not both");
}

// --- valid calls ---

TEST(CouplingConfig, Defaults) {
  const lc::CouplingConfig c = parse(kRequired);
  EXPECT_EQ(c.dx, 5e-4);
  EXPECT_EQ(c.nu, 1e-6);
  EXPECT_EQ(c.rho, 1000);
  ASSERT_TRUE(c.tau);
  EXPECT_EQ(*c.tau, 0.6);
  EXPECT_FALSE(c.dt);
  EXPECT_EQ(c.every, 1);
  EXPECT_EQ(c.substeps, 1);
  EXPECT_EQ(c.collision, lc::Collision::trt);
  EXPECT_FALSE(c.les);
  EXPECT_EQ(c.method, lc::Method::psm);
  EXPECT_EQ(c.mode, lc::Mode::two_way);
  EXPECT_TRUE(c.torque);
  EXPECT_TRUE(c.buoyancy);
  for (const auto& bc : c.bc) EXPECT_FALSE(bc);
  EXPECT_EQ(c.body_force, (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(c.init_steps, 0);
  EXPECT_EQ(c.init_velocity, (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(c.output_every, 0);
  EXPECT_FALSE(c.u_max);
  EXPECT_EQ(c.diagnostics_every, 100);
}

// One line with every keyword.
TEST(CouplingConfig, EveryKeyword) {
  const lc::CouplingConfig c = parse_with({"every", "10", "collision", "mrt", "les", "0.1", "method", "mem", "mode",
                                           "one-way", "torque", "no", "buoyancy", "no", "bc", "zlo", "velocity", "0",
                                           "0", "0.01", "bc", "zhi", "outflow", "bc", "x", "periodic", "bc", "ylo",
                                           "moving_wall", "0.02", "0", "0", "bc", "yhi", "pressure", "-5",
                                           "body_force", "0", "0", "-9810", "init", "2000", "init_velocity", "0", "0",
                                           "0.01", "output", "500",
                                           "out/fluid", "u_max", "0.05", "diagnostics", "0"});
  EXPECT_EQ(c.every, 10);
  EXPECT_EQ(c.collision, lc::Collision::mrt);
  EXPECT_EQ(*c.les, 0.1);
  EXPECT_EQ(c.method, lc::Method::mem);
  EXPECT_EQ(c.mode, lc::Mode::one_way);
  EXPECT_FALSE(c.torque);
  EXPECT_FALSE(c.buoyancy);
  EXPECT_EQ(c.bc[lc::zlo]->type, lc::BcType::velocity);
  EXPECT_EQ(c.bc[lc::zlo]->velocity, (std::array<double, 3>{0, 0, 0.01}));
  EXPECT_EQ(c.bc[lc::zhi]->type, lc::BcType::outflow);
  EXPECT_EQ(c.bc[lc::xlo]->type, lc::BcType::periodic);
  EXPECT_EQ(c.bc[lc::xhi]->type, lc::BcType::periodic);
  EXPECT_EQ(c.bc[lc::ylo]->type, lc::BcType::moving_wall);
  EXPECT_EQ(c.bc[lc::ylo]->velocity[0], 0.02);
  EXPECT_EQ(c.bc[lc::yhi]->type, lc::BcType::pressure);
  EXPECT_EQ(c.bc[lc::yhi]->pressure, -5);
  EXPECT_EQ(c.body_force[2], -9810);
  EXPECT_EQ(c.init_steps, 2000);
  EXPECT_EQ(c.init_velocity, (std::array<double, 3>{0, 0, 0.01}));
  EXPECT_EQ(c.output_every, 500);
  EXPECT_EQ(c.output_prefix, "out/fluid");
  EXPECT_EQ(*c.u_max, 0.05);
  EXPECT_EQ(c.diagnostics_every, 0);
}

TEST(CouplingConfig, DtAndSubsteps) {
  const lc::CouplingConfig c = parse({"dx", "1e-3", "nu", "1e-6", "rho", "1000", "dt", "1e-4", "substeps", "4"});
  EXPECT_FALSE(c.tau);
  EXPECT_EQ(*c.dt, 1e-4);
  EXPECT_EQ(c.substeps, 4);
  EXPECT_EQ(c.every, 1);
}

TEST(CouplingConfig, ModeNone) { EXPECT_EQ(parse_with({"mode", "none"}).mode, lc::Mode::none); }

TEST(CouplingConfig, PsmVariants) {
  const lc::CouplingConfig d = parse_with({});
  EXPECT_EQ(d.solid_operator, lc::SolidOperator::noble);
  EXPECT_EQ(d.weighting, lc::Weighting::B2);
  EXPECT_EQ(d.subcells, 8);
  const lc::CouplingConfig c =
      parse_with({"solid_operator", "superposition", "weighting", "B1", "subcells", "0"});
  EXPECT_EQ(c.solid_operator, lc::SolidOperator::superposition);
  EXPECT_EQ(c.weighting, lc::Weighting::B1);
  EXPECT_EQ(c.subcells, 0);
  const lc::CouplingConfig b = parse_with({"solid_operator", "bounce_back", "weighting", "B3"});
  EXPECT_EQ(b.solid_operator, lc::SolidOperator::bounce_back);
  EXPECT_EQ(b.weighting, lc::Weighting::B3);
  EXPECT_EQ(parse_with({"weighting", "step"}).weighting, lc::Weighting::step);
  EXPECT_EQ(error_with({"solid_operator", "ladd"}),
            "keyword 'solid_operator' expects noble, superposition or bounce_back, got 'ladd'");
  EXPECT_EQ(error_with({"weighting", "B4"}), "keyword 'weighting' expects B1, B2, B3 or step, got 'B4'");
  EXPECT_EQ(error_with({"subcells", "65"}),
            "keyword 'subcells' expects an integer from 0 to 64 (samples per axis, 0 = closed-form estimate), got '65'");
}

TEST(CouplingConfig, MemWalls) {
  EXPECT_EQ(parse_with({"method", "mem"}).mem_walls, lc::MemWalls::halfway);
  EXPECT_EQ(parse_with({"method", "mem", "mem_walls", "halfway"}).mem_walls, lc::MemWalls::halfway);
  EXPECT_EQ(parse_with({"mem_walls", "interpolated", "method", "mem"}).mem_walls, lc::MemWalls::interpolated);
  EXPECT_STREQ(lc::to_string(lc::MemWalls::interpolated), "interpolated");
  EXPECT_EQ(parse_with({"method", "mem", "mem_walls", "central"}).mem_walls, lc::MemWalls::central);
  EXPECT_EQ(error_with({"method", "mem", "mem_walls", "bouzidi"}),
            "keyword 'mem_walls' expects halfway, interpolated or central, got 'bouzidi'");
  EXPECT_EQ(error_with({"method", "mem", "mem_walls"}),
            "keyword 'mem_walls' expects halfway, interpolated or central, got nothing");
  const char* psm =
      "keyword 'mem_walls' needs method mem (method psm sets its spheres with solid_operator and weighting)";
  EXPECT_EQ(error_with({"mem_walls", "interpolated"}), psm);  // psm is the default method
  EXPECT_EQ(error_with({"method", "psm", "mem_walls", "halfway"}), psm);
  EXPECT_EQ(error_with({"method", "mem", "mem_walls", "halfway", "mem_walls", "interpolated"}),
            "keyword 'mem_walls' is given twice");
}

TEST(CouplingConfig, MemCells) {
  EXPECT_TRUE(parse_with({"method", "mem"}).mem_cells);  // the default
  EXPECT_TRUE(parse_with({"method", "mem", "mem_cells", "yes"}).mem_cells);
  EXPECT_FALSE(parse_with({"mem_cells", "no", "method", "mem"}).mem_cells);
  EXPECT_EQ(error_with({"mem_cells", "yes"}), "keyword 'mem_cells' needs method mem");
}

TEST(CouplingConfig, HydrodynamicRadius) {
  EXPECT_EQ(parse_with({}).hydrodynamic_radius, lc::HydroRadius::none);
  EXPECT_EQ(parse_with({"hydrodynamic_radius", "none"}).hydrodynamic_radius, lc::HydroRadius::none);
  EXPECT_EQ(parse_with({"hydrodynamic_radius", "auto"}).hydrodynamic_radius, lc::HydroRadius::automatic);
  const lc::CouplingConfig c = parse_with({"hydrodynamic_radius", "-0.25"});
  EXPECT_EQ(c.hydrodynamic_radius, lc::HydroRadius::shift);
  EXPECT_EQ(c.radius_shift, -0.25);
  const std::string expects = "keyword 'hydrodynamic_radius' expects none, auto or a radius shift in cells from -1 to 0.5";
  EXPECT_EQ(error_with({"hydrodynamic_radius", "0.6"}), expects + ", got '0.6'");
  EXPECT_EQ(error_with({"hydrodynamic_radius", "big"}), expects + ", got 'big'");
  EXPECT_EQ(error_with({"hydrodynamic_radius"}), expects + ", got nothing");
}

// Several templates: pairs of files up to the next keyword; an odd file left over is an error naming it.
TEST(CouplingConfig, ShapeTemplates) {
  const lc::CouplingConfig c =
      parse_with({"shape", "template", "a.vox", "a.in", "b.h5", "b.in", "subcells", "4"});
  ASSERT_EQ(c.templates.size(), 2u);
  EXPECT_EQ(c.templates[1].voxels, "b.h5");
  EXPECT_EQ(c.templates[1].clump, "b.in");
  EXPECT_EQ(c.subcells, 4);
  EXPECT_EQ(parse_with({"shape", "template", "a.vox", "a.in", "b.vox", "b.in"}).templates.size(), 2u);
  EXPECT_EQ(error_with({"shape", "template", "a.vox", "a.in", "b.vox", "buoyancy", "yes"}),
            "keyword 'shape template' expects a clump file (written by lbm-shapes clump) after the voxel file b.vox, "
            "got 'buoyancy'");
}

TEST(CouplingConfig, Shape) {
  EXPECT_FALSE(parse_with({}).shape_template());
  EXPECT_FALSE(parse_with({"shape", "union"}).shape_template());
  const lc::CouplingConfig c = parse_with({"shape", "template", "grain.vox", "grain.in"});
  ASSERT_EQ(c.templates.size(), 1u);
  EXPECT_EQ(c.templates[0].voxels, "grain.vox");
  EXPECT_EQ(c.templates[0].clump, "grain.in");
  EXPECT_EQ(error_with({"shape", "box"}),
            "keyword 'shape' expects union or template VOXEL_FILE CLUMP_FILE [VOXEL_FILE CLUMP_FILE ...], got 'box'");
  EXPECT_EQ(error_with({"shape", "template", "grain.vox"}),
            "keyword 'shape template' expects a clump file (written by lbm-shapes clump) after the voxel file "
            "grain.vox, got nothing");
  EXPECT_EQ(parse_with({"shape", "template", "g.vox", "g.in", "method", "mem"}).templates.size(), 1u)
      << "method mem sees templates too";
  EXPECT_EQ(parse_with({"shape", "template", "g.vox", "g.in", "subcells", "0"}).subcells, 0)
      << "templates take the closed form too (signed distance)";
}

TEST(CouplingConfig, Lubrication) {
  const lc::CouplingConfig d = parse_with({});
  EXPECT_FALSE(d.lubrication);
  EXPECT_EQ(d.lubrication_cutoff_normal, 2.0 / 3.0);
  EXPECT_EQ(d.lubrication_cutoff_tangential, 0.5);
  EXPECT_EQ(d.lubrication_min_gap, 1e-3);
  EXPECT_TRUE(parse_with({"lubrication", "yes"}).lubrication);
  EXPECT_FALSE(parse_with({"lubrication", "no"}).lubrication);
  const lc::CouplingConfig c =
      parse_with({"lubrication", "yes", "lubrication_cutoff", "1", "0.25", "lubrication_min_gap", "0.002"});
  EXPECT_EQ(c.lubrication_cutoff_normal, 1);
  EXPECT_EQ(c.lubrication_cutoff_tangential, 0.25);
  EXPECT_EQ(c.lubrication_min_gap, 0.002);
  EXPECT_EQ(parse_with({"lubrication_cutoff", "4", "4", "lubrication", "yes"}).lubrication_cutoff_normal, 4);

  EXPECT_EQ(error_with({"lubrication", "on"}), "keyword 'lubrication' expects yes or no, got 'on'");
  const std::string cutoff =
      "keyword 'lubrication_cutoff' expects two gaps in cells (normal, tangential), each > 0 and at most 4";
  EXPECT_EQ(error_with({"lubrication", "yes", "lubrication_cutoff", "0", "0.5"}), cutoff + ", got '0'");
  EXPECT_EQ(error_with({"lubrication", "yes", "lubrication_cutoff", "0.5", "4.5"}), cutoff + ", got '4.5'");
  EXPECT_EQ(error_with({"lubrication", "yes", "lubrication_cutoff", "0.5"}), cutoff + ", got nothing");
  EXPECT_EQ(error_with({"lubrication", "yes", "lubrication_cutoff", "0.5", "lubrication_min_gap", "0.01"}),
            cutoff + ", got 'lubrication_min_gap'");
  const std::string gap = "keyword 'lubrication_min_gap' expects a fraction of the radius > 0 and at most 0.1";
  EXPECT_EQ(error_with({"lubrication", "yes", "lubrication_min_gap", "0"}), gap + ", got '0'");
  EXPECT_EQ(error_with({"lubrication", "yes", "lubrication_min_gap", "0.2"}), gap + ", got '0.2'");
  EXPECT_EQ(error_with({"lubrication_cutoff", "1", "0.5"}), "keyword 'lubrication_cutoff' needs 'lubrication yes'");
  EXPECT_EQ(error_with({"lubrication", "no", "lubrication_min_gap", "0.01"}),
            "keyword 'lubrication_min_gap' needs 'lubrication yes'");
  EXPECT_EQ(error_with({"lubrication", "yes", "mode", "none"}),
            "keyword 'lubrication': needs the fluid (mode two-way or one-way), not mode none");
}

TEST(CouplingConfig, Balance) {
  EXPECT_EQ(parse_with({}).balance.axis, -1) << "LIGGGHTS' own cuts by default";
  const lc::CouplingConfig a = parse_with({"balance", "z", "auto"});
  EXPECT_EQ(a.balance.axis, 2);
  EXPECT_TRUE(a.balance.automatic);
  const lc::CouplingConfig f = parse_with({"balance", "x", "0.3", "0.55", "method", "mem"});
  EXPECT_EQ(f.balance.axis, 0);
  EXPECT_FALSE(f.balance.automatic);
  EXPECT_EQ(f.balance.fractions, (std::vector<double>{0.3, 0.55}));
  EXPECT_EQ(f.method, lc::Method::mem) << "the fractions end at the next keyword";

  EXPECT_EQ(error_with({"balance", "w", "auto"}), "keyword 'balance' expects an axis (x, y or z), got 'w'");
  const std::string cuts =
      "keyword 'balance' expects auto or the inner cuts as increasing fractions of the box length in (0, 1) after "
      "the axis";
  EXPECT_EQ(error_with({"balance", "z"}), cuts + ", got nothing");
  EXPECT_EQ(error_with({"balance", "z", "0.6", "0.3"}), cuts + ", got '0.3'");
  EXPECT_EQ(error_with({"balance", "z", "1"}), cuts + ", got '1'");
  EXPECT_EQ(error_with({"balance", "z", "0"}), cuts + ", got '0'");
  EXPECT_EQ(error_with({"balance", "z", "half"}), cuts + ", got 'half'");
  EXPECT_EQ(error_with({"balance", "z", "auto", "mode", "none"}),
            "keyword 'balance': needs the fluid (mode two-way or one-way), not mode none");
}
