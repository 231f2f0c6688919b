// Restart files, the log of the pair style, and redefining the pair style in one instance.

#include "mps_fixture.h"

#include "library.h"
#include "atom.h"
#include <mpi.h>

#include <cmath>
#include <regex>

using namespace mpstest;
using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

class MPSRestart : public MPSStyleTest, public ::testing::WithParamInterface<const char *> {
 protected:
  void TearDown() override
  {
    MPSStyleTest::TearDown();
    remove_file(restart);
  }

  // Everything a restart file does not hold: the plugin, the pair style, the integrator.
  void styles()
  {
    set_pair(std::string(GetParam()) + " plane_strain");
    command("fix nve all nve");
  }

  std::string restart = temp_path("mps.restart");
};

std::string form_name(const ::testing::TestParamInfo<const char *> &info)
{
  return info.param;
}

} // namespace

INSTANTIATE_TEST_SUITE_P(Formulations, MPSRestart, ::testing::Values("tensor", "pairwise"),
                         form_name);

// (f) The reference configuration and families come back from the restart file: continuing
// from it reproduces the uninterrupted run (families rebuilt at the strained positions would
// make that state the stress-free one and change the trajectory).
TEST_P(MPSRestart, RoundTripContinuesTheRun)
{
  load_plugin();
  make_2d_block(12, 8);
  styles();
  commands({"velocity all create 2e19 31337 loop geom", "timestep 2e-8", "run 100",
            "write_restart " + restart, "run 100"});
  const auto a = positions();
  const auto a_force = forces();
  const double scale = 12 * L0;

  open();
  load_plugin();
  command("read_restart " + restart);
  styles();
  command("run 100");
  const auto b = positions();
  EXPECT_LE(max_abs_difference(a, b), 1e-12 * scale) << "new instance";
  EXPECT_LE(max_abs_difference(a_force, forces()), 1e-12 * max_norm(a_force)) << "new instance";

  // clear unloads the plugin before LAMMPS 12Jun2025 and keeps it after (load is then a no-op)
  command("clear");
  if (plugins_persist())
    EXPECT_GT(lammps_plugin_count(), 0);
  else
    EXPECT_LAMMPS_ERROR("Unrecognized pair style 'mps/elastoplastic'",
                        command("pair_style mps/elastoplastic tensor plane_strain"));
  load_plugin();
  command("read_restart " + restart);
  styles();
  command("run 100");
  EXPECT_LE(max_abs_difference(a, positions()), 1e-12 * scale) << "after clear";
}

/* ---------------------------------------------------------------------- */

namespace {

struct LogCase {
  const char *form, *kin;
  int dim;
};

void PrintTo(const LogCase &c, std::ostream *os)
{
  *os << c.form << " " << c.kin;
}

class MPSLog : public MPSStyleTest, public ::testing::WithParamInterface<LogCase> {
 protected:
  void TearDown() override
  {
    MPSStyleTest::TearDown();
    remove_file(logfile);
  }

  // Open an instance logging to logfile, run the commands, close it and return the log.
  std::string log_of(const std::vector<std::string> &lines)
  {
    open(logfile);
    load_plugin();
    if (GetParam().dim == 2)
      make_2d_block(12, 8);
    else
      make_3d_block(6, 6, 6);
    commands(lines);
    close();
    return read_text_file(logfile);
  }

  std::string style() const { return std::string(GetParam().form) + " " + GetParam().kin; }

  std::string logfile = temp_path("mps.log");
};

std::string log_case_name(const ::testing::TestParamInfo<LogCase> &info)
{
  return std::string(info.param.form) + "_" + info.param.kin;
}

// the value printed after "<key> " in the first line of text matching the law report
double law_value(const std::string &text, const std::string &key)
{
  std::smatch m;
  const std::regex re("type 1 body 1 material Cu_OFHC:.* " + key + " ([-+0-9.eE]+)");
  if (!std::regex_search(text, m, re)) return NAN;
  return std::stod(m[1]);
}

int count(const std::string &text, const std::string &what)
{
  int n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) n++;
  return n;
}

const char *const exceeds = "exceeds the mps/elastoplastic stable estimate";

} // namespace

INSTANTIATE_TEST_SUITE_P(Cases, MPSLog,
                         ::testing::Values(LogCase{"tensor", "plane_strain", 2},
                                           LogCase{"pairwise", "plane_stress", 2},
                                           LogCase{"tensor", "3d", 3}),
                         log_case_name);

// (g) The log states the formulation and kinematics and the law's constants, with a stable
// time step estimate l0 / c_P; a time step above it draws a warning.
TEST_P(MPSLog, ReportsTheLawAndTheStableTimeStep)
{
  const std::string text = log_of({"pair_style mps/elastoplastic " + style() + " re 3.0",
                                   "pair_coeff * * " + copper(), "timestep 2e-8", "run 0"});
  EXPECT_THAT(text, HasSubstr(std::string("pair mps/elastoplastic: ") + GetParam().form +
                              " formulation, " + GetParam().kin + " kinematics"));
  const Lame c = copper_lame(GetParam().kin);
  const double c_p = std::sqrt((c.lambda + 2 * c.mu) / RHO_CU), c_s = std::sqrt(c.mu / RHO_CU);
  const double tol = 1e-5; // the log prints 6 digits
  EXPECT_NEAR(law_value(text, "l0"), L0, tol * L0);
  EXPECT_NEAR(law_value(text, "re"), 3 * L0, tol * L0);
  EXPECT_NEAR(law_value(text, "lambda"), c.lambda, tol * c.lambda);
  EXPECT_NEAR(law_value(text, "mu"), c.mu, tol * c.mu);
  EXPECT_NEAR(law_value(text, "c_P"), c_p, tol * c_p);
  EXPECT_NEAR(law_value(text, "c_S"), c_s, tol * c_s);
  // at rest: l0 / c, with c = c_P, or for pairwise the larger of c_P and sqrt(mu (d+2) / rho)
  const int d = GetParam().dim;
  const double c_dev = std::sqrt(c.mu * (d + 2) / RHO_CU);
  const double c_eff = std::string(GetParam().form) == "pairwise" ? std::max(c_p, c_dev) : c_p;
  EXPECT_NEAR(law_value(text, "stable dt estimate"), L0 / c_eff, tol * L0 / c_eff);
  EXPECT_EQ(count(text, exceeds), 0) << "2e-8 is below the estimate";
}

// The estimate shrinks with the fastest particle: l0 / (c + v_max).
TEST_P(MPSLog, EstimateAccountsForTheFastestParticle)
{
  const std::string text =
      log_of({"pair_style mps/elastoplastic " + style(), "pair_coeff * * " + copper(),
              "velocity all set 1000 0 0 units box", "timestep 2e-8", "run 0"});
  const Lame c = copper_lame(GetParam().kin);
  const double c_p = std::sqrt((c.lambda + 2 * c.mu) / RHO_CU);
  const double c_dev = std::sqrt(c.mu * (GetParam().dim + 2) / RHO_CU);
  const double c_eff = std::string(GetParam().form) == "pairwise" ? std::max(c_p, c_dev) : c_p;
  const auto mark = text.find("with the fastest particle (1000 m/s)");
  ASSERT_NE(mark, std::string::npos) << text;
  const std::string key = "stable dt estimate ";
  const auto at = text.rfind(key, mark);
  ASSERT_NE(at, std::string::npos);
  const double dt = std::stod(text.substr(at + key.size()));
  EXPECT_NEAR(dt, L0 / (c_eff + 1000.0), 1e-5 * dt);
}

TEST_P(MPSLog, WarnsWhenTheTimeStepExceedsTheEstimate)
{
  const std::string text =
      log_of({"pair_style mps/elastoplastic " + style(), "pair_coeff * * " + copper(),
              "timestep 2e-8", "run 0", "timestep 1e-6", "run 0"});
  EXPECT_EQ(count(text, exceeds), 1);
  EXPECT_THAT(text, ContainsRegex("WARNING: Time step 1e-0?6 exceeds the mps/elastoplastic stable "
                                  "estimate [0-9.e-]+"));
}

// LAMMPS sorts atoms in space with bins of half the pair cutoff; same-body pairs report none,
// so the style gives it half of re + skin instead of letting LAMMPS turn sorting off. A bin the
// deck chose, or sorting switched off, is left alone.
TEST_P(MPSLog, GivesLAMMPSASortBin)
{
  const std::string pair = "pair_style mps/elastoplastic " + style() + " re 3.0";
  std::string text = log_of({pair, "pair_coeff * * " + copper(), "run 0"});
  EXPECT_THAT(text, HasSubstr("atoms sorted in space every 1000 steps with bins of 0.002 "));
  EXPECT_THAT(text, Not(HasSubstr("Atom sorting therefore disabled")));
  text = log_of({"atom_modify sort 500 0.0042", pair, "pair_coeff * * " + copper(), "run 0"});
  EXPECT_THAT(text, Not(HasSubstr("atoms sorted in space")));
  text = log_of({"atom_modify sort 0 0.0", pair, "pair_coeff * * " + copper(), "run 0"});
  EXPECT_THAT(text, Not(HasSubstr("atoms sorted in space")));
}

// Sorting reorders the atoms of a rank; every family and contact sum runs in atom-ID order, so
// a run sorted every 50 steps (neighbour lists rebuilt every 10) ends bitwise where the
// unsorted run does.
TEST_P(MPSLog, SortingDoesNotChangeTheRun)
{
  std::vector<Vec3> x[2];
  std::vector<LAMMPS_NS::tagint> order[2]; // this rank's atom IDs in local order
  for (int sorted = 0; sorted < 2; sorted++) {
    open();
    load_plugin();
    command(sorted ? "atom_modify sort 50 0.0" : "atom_modify sort 0 0.0");
    if (GetParam().dim == 2)
      make_2d_block(12, 8);
    else
      make_3d_block(6, 6, 6);
    commands({"pair_style mps/elastoplastic " + style(), "pair_coeff * * " + copper(),
              "neighbor " + num(0.3 * L0) + " bin", "neigh_modify every 10 delay 0 check no",
              "velocity all create 2e19 31337 loop geom", "fix 1 all nve", "timestep 2e-8",
              "run 300"});
    x[sorted] = positions();
    order[sorted].assign(lmp->atom->tag, lmp->atom->tag + lmp->atom->nlocal);
  }
  // the same decomposition, so the same atoms per rank: sorting must have changed their order
  int mine = order[0] != order[1], any = 0;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  EXPECT_TRUE(any) << "sorting did not reorder the atoms: the test compares nothing";
  EXPECT_EQ(max_abs_difference(x[0], x[1]), 0.0);
}

/* ---------------------------------------------------------------------- */

namespace {
class MPSRedefinition : public MPSStyleTest {
 protected:
  // Forces after x -> G x of a 2D block whose pair style is given by the commands issued
  // before and after the run that makes the families.
  std::vector<Vec3> deformed_forces(const std::string &first, const std::string &second)
  {
    open();
    load_plugin();
    make_2d_block(12, 8);
    set_pair(first);
    command("run 0");
    if (!second.empty()) set_pair(second);
    map_positions({Vec3{1.001, 4e-4, 0}, Vec3{-2e-4, 0.9993, 0}, Vec3{0, 0, 1}});
    command("run 0");
    return forces();
  }
};
} // namespace

// The same pair style with another formulation in the same instance: the per-atom arrays sized
// for the old formulation (2 force coefficients per atom for pairwise, 5 for tensor in 2D) must
// be resized, and the forces must be those of the new formulation.
TEST_F(MPSRedefinition, SwitchingTheFormulation)
{
  for (const auto &[from, to] : {std::pair<std::string, std::string>{"pairwise", "tensor"},
                                 std::pair<std::string, std::string>{"tensor", "pairwise"}}) {
    const std::string args = " plane_strain re 3.0";
    const auto expect = deformed_forces(to + args, "");
    const auto got = deformed_forces(from + args, to + args);
    EXPECT_LE(max_abs_difference(expect, got), 1e-12 * max_norm(expect)) << from << " -> " << to;
  }
}

// Reissuing pair_style with the same style only calls settings() again: keywords not given must
// take their defaults again, not keep the values of the previous pair_style command.
TEST_F(MPSRedefinition, ReissuedPairStyleResetsTheDefaults)
{
  const std::string logfile = temp_path("reissue.log");
  auto log_of = [&](const std::vector<std::string> &lines) {
    open(logfile);
    load_plugin();
    make_2d_block(12, 8);
    commands(lines);
    close();
    return read_text_file(logfile);
  };
  const std::string style = "pair_style mps/elastoplastic tensor plane_strain";
  const std::string coeff = "pair_coeff * * " + copper();
  const std::string plain = log_of({style, coeff, "run 0"});
  const double re_default = law_value(plain, "re");
  ASSERT_GT(re_default, L0);
  const std::string text = log_of(
      {style + " re/length " + num(re_default + 0.5 * L0) + " weight cubic hourglass 0.1 break 2.0",
       style, coeff, "run 0"});
  remove_file(logfile);
  EXPECT_NEAR(law_value(text, "re"), re_default, 1e-5 * L0)
      << "re of the first pair_style command kept";
  // the header line: formulation, kinematics, weight, hourglass, break
  auto header = [](const std::string &t) {
    std::smatch m;
    return std::regex_search(t, m, std::regex("pair mps/elastoplastic: [^\\n]*")) ? m.str() : "";
  };
  EXPECT_EQ(header(text), header(plain));
}
