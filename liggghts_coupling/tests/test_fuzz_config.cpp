// Seeded fuzz test of the fix's arguments: the README's example lines, mutated (words deleted, duplicated,
// swapped or replaced by awkward values and other keywords, numbers scaled, lines cut short), go through
// parse_coupling_args and, when they parse, through the time stepping and the units. Every case must end in a
// valid configuration or a CouplingError whose message names a keyword: never a crash or an exception of another
// type. FUZZ_SEED=N in the environment tries another seed.
#include <gtest/gtest.h>

#include "readme_examples.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/coupling_config.h"
#include "core/coupling_error.h"
#include "core/fluid_setup.h"
#include "core/time_stepping.h"

namespace lc = liggghts_coupling;

namespace {

const std::vector<std::string> kKeywords = {
    "dx",     "nu",          "rho",    "tau",        "dt",          "every",          "substeps",  "collision",
    "les",    "method",      "mode",   "torque",     "buoyancy",    "bc",             "body_force", "init",
    "init_velocity", "output", "u_max", "diagnostics", "solid_operator", "weighting", "subcells",
    "mem_walls", "mem_cells", "hydrodynamic_radius", "shape", "profile", "pressure_drop", "bed_height", "lubrication", "lubrication_cutoff",
    "lubrication_min_gap", "precision"};

const std::vector<std::string> kAwkward = {
    "nan", "inf", "-inf", "-1", "0", "-0", "0.5", "0.5000001", "1e308", "1e-308", "1e999", "-1e999", "0x10",
    "1000000000000", "99999999999999999999", "2147483648", "-2147483649", "1.5", "abc", "yes", "no", "", " ",
    "&", "#", "x", "xlo", "zhi", "periodic", "velocity", "wall", "template", "none", "auto", "1e30", "5e-4m",
    "1,5", "+", "-", ".", "e5", "1e", "0.62.1", "\t", "psm", "mem", "trt", "B2", "halfway", "interpolated",
    "float", "double"};

// The argument lists (after "fix ID group lbm_couple") of the README's Examples block.
std::vector<std::vector<std::string>> example_arguments() {
  std::vector<std::vector<std::string>> examples;
  for (const std::string& command : readme_example_commands()) {
    std::istringstream words(command);
    std::vector<std::string> args;
    for (std::string w; words >> w;) args.push_back(w);
    if (args.size() > 4) examples.emplace_back(args.begin() + 4, args.end());
  }
  return examples;
}

class Mutator {
 public:
  explicit Mutator(unsigned seed) : rng_(seed) {}

  std::vector<std::string> mutate(std::vector<std::string> a) {
    const int n = 1 + pick(3);
    for (int k = 0; k < n; ++k) {
      const std::size_t i = a.empty() ? 0 : pick(a.size());
      switch (pick(9)) {
        case 7:
        case 8:  // a number scaled: mostly still valid, so that the later stages see varied configurations
          if (!a.empty()) scale(a[i]);
          break;
        case 0:  // delete a word
          if (!a.empty()) a.erase(a.begin() + i);
          break;
        case 1:  // duplicate a word
          if (!a.empty()) a.insert(a.begin() + i, a[i]);
          break;
        case 2:  // swap two words
          if (!a.empty()) std::swap(a[i], a[pick(a.size())]);
          break;
        case 3:  // an awkward value in place of a word
          if (!a.empty()) a[i] = any(kAwkward);
          break;
        case 4:  // another keyword, inserted
          a.insert(a.begin() + i, any(kKeywords));
          break;
        case 5:  // cut the line short
          a.resize(i);
          break;
        default:  // an awkward value appended
          a.push_back(any(kAwkward));
      }
    }
    return a;
  }

 private:
  void scale(std::string& word) {
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    if (word.empty() || *end != '\0') return;
    static const double kFactors[] = {0.5, 2, 10, 0.1, 1.0000001, 3, 1e3};
    std::ostringstream s;
    s.precision(9);
    s << v * kFactors[pick(7)];
    word = s.str();
  }
  std::size_t pick(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
  const std::string& any(const std::vector<std::string>& v) { return v[pick(v.size())]; }
  std::mt19937 rng_;
};

bool names_a_keyword(const std::string& message) {
  for (const std::string& k : kKeywords) {
    for (std::size_t at = message.find(k); at != std::string::npos; at = message.find(k, at + 1)) {
      const auto word_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
      const bool starts = at == 0 || !word_char(message[at - 1]);
      const bool ends = at + k.size() == message.size() || !word_char(message[at + k.size()]);
      if (starts && ends) return true;
    }
  }
  return false;
}

std::string shown(const std::vector<std::string>& a) {
  std::string s;
  for (const std::string& w : a) s += "[" + w + "] ";
  return s;
}

// The LIGGGHTS-free set-up of the arguments: parsed, then (with the DEM step the configuration asks for) the time
// stepping and the units; `parsed` tells whether it got past the parser. Throws what they throw.
void set_up(const std::vector<std::string>& args, bool& parsed) {
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  const lc::CouplingConfig c = lc::parse_coupling_args(static_cast<int>(argv.size()), argv.data());
  parsed = true;
  EXPECT_TRUE(std::isfinite(c.dx) && c.dx > 0 && std::isfinite(c.nu) && c.nu > 0 && std::isfinite(c.rho) &&
              c.rho > 0 && c.every >= 1 && c.substeps >= 1)
      << shown(args);
  for (double v : c.init_velocity) EXPECT_TRUE(std::isfinite(v)) << shown(args);
  for (double v : c.body_force) EXPECT_TRUE(std::isfinite(v)) << shown(args);
  const double dt_lb = c.tau ? (*c.tau - 0.5) * c.dx * c.dx / (3 * c.nu) : *c.dt;
  const double dt_dem = c.substeps > 1 ? dt_lb * c.substeps : dt_lb / c.every;
  const lc::TimeStepping time = lc::resolve_time_stepping(c, dt_dem);
  lc::fluid_units(c, time);
}

}  // namespace

TEST(FuzzConfig, MutatedReadmeExamplesEndInAConfigOrAKeywordError) {
  const std::vector<std::vector<std::string>> examples = example_arguments();
  ASSERT_EQ(examples.size(), 7u) << "examples found in " << README_PATH;
  const char* seed_text = std::getenv("FUZZ_SEED");
  const unsigned kSeed = seed_text ? static_cast<unsigned>(std::strtoul(seed_text, nullptr, 10)) : 20261219u;
  const int kCasesPerExample = 100;
  Mutator mutator(kSeed);
  int valid = 0, refused = 0, parsed = 0;
  for (const std::vector<std::string>& example : examples)
    for (int k = 0; k < kCasesPerExample; ++k) {
      const std::vector<std::string> args = mutator.mutate(example);
      bool got_past_parser = false;
      try {
        set_up(args, got_past_parser);
        ++valid;
      } catch (const lc::CouplingError& e) {
        ++refused;
        parsed += got_past_parser;
        EXPECT_TRUE(names_a_keyword(e.what())) << shown(args) << "\n  -> " << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << shown(args) << "\n  -> not a CouplingError: " << e.what();
      } catch (...) {
        ADD_FAILURE() << shown(args) << "\n  -> an exception that is not a std::exception";
      }
    }
  EXPECT_EQ(valid + refused, static_cast<int>(examples.size()) * kCasesPerExample);
  EXPECT_GT(valid, static_cast<int>(examples.size()) * kCasesPerExample / 20) << "too few mutations stay valid to test the later stages";
  std::printf("fuzz: %d cases (seed %u): %d valid, %d refused naming a keyword (%d of them after parsing)\n",
              valid + refused, kSeed, valid, refused, parsed);
}
