// fix mps/dt and the stable time-step estimate of pair mps/elastoplastic during a run: the
// estimate is l0 / (c + |v|) times (tensor) the smallest principal stretch of the most
// compressed particle, so an affine compression by s lowers it by s and a rotation not at all;
// the fix keeps dt at its fraction of it, within its bounds; without the fix the style warns
// once per run when dt exceeds it. Every rank makes the same assertions (global values).

#include "mps_fixture.h"

#include <algorithm>
#include <cmath>

using namespace mpstest;
using ::testing::ContainsRegex;

namespace {

class MPSAdaptiveStep : public MPSStyleTest {
 protected:
  void SetUp() override
  {
    MPSStyleTest::SetUp();
    load_plugin();
  }
  void TearDown() override
  {
    MPSStyleTest::TearDown();
    remove_file(logfile);
  }
  // the P-wave speed of copper in plane strain
  static double c_p()
  {
    const Lame l = copper_lame("plane_strain");
    return std::sqrt((l.lambda + 2.0 * l.mu) / RHO_CU);
  }
  std::string logfile = temp_path("mps_dt.log");
};

Mat3 diagonal(double sx, double sy, double sz)
{
  return {Vec3{sx, 0, 0}, Vec3{0, sy, 0}, Vec3{0, 0, sz}};
}

} // namespace

TEST_F(MPSAdaptiveStep, FollowsCompressionNotRotation)
{
  make_2d_block(12, 8);
  set_pair("tensor plane_strain");
  commands({"timestep 1e-9", "fix dt all mps/dt 0.5", "run 0"});
  const double dt0 = L0 / c_p();
  EXPECT_NEAR(evaluate("f_dt[1]"), dt0, 1e-12 * dt0);
  EXPECT_NEAR(evaluate("f_dt[2]"), 1.0, 1e-12);
  EXPECT_NEAR(evaluate("dt"), 0.5 * dt0, 1e-12 * dt0);
  EXPECT_NEAR(evaluate("f_dt"), 0.5 * dt0, 1e-12 * dt0);

  // every particle compressed to 0.8 in x: the limit falls to 0.8 (the gradient is exact on an
  // affine map, so every particle has that stretch to round-off; one of them sets it)
  map_positions(diagonal(0.8, 1.0, 1.0));
  command("run 0");
  EXPECT_NEAR(evaluate("f_dt[1]"), 0.8 * dt0, 1e-9 * dt0);
  EXPECT_NEAR(evaluate("f_dt[2]"), 0.8, 1e-9);
  EXPECT_GE(evaluate("f_dt[3]"), 1.0);
  EXPECT_LE(evaluate("f_dt[3]"), static_cast<double>(natoms()));
  EXPECT_NEAR(evaluate("dt"), 0.4 * dt0, 1e-9 * dt0);

  // a rotation on top changes nothing; a moving particle shortens it as l0 / (c + |v|)
  const double a = 0.7;
  map_positions(
      {Vec3{std::cos(a), -std::sin(a), 0}, Vec3{std::sin(a), std::cos(a), 0}, Vec3{0, 0, 1}});
  command("run 0");
  EXPECT_NEAR(evaluate("f_dt[1]"), 0.8 * dt0, 1e-9 * dt0);
  command("velocity all set 300 0 0 units box");
  command("run 0");
  EXPECT_NEAR(evaluate("f_dt[1]"), 0.8 * L0 / (c_p() + 300.0), 1e-9 * dt0);
}

// compute mps/strain step: each particle's own estimate, whose smallest is the one fix mps/dt
// reads (to the bit), and which follows that particle's stretch and speed alone.
TEST_F(MPSAdaptiveStep, ComputeStrainStepGivesEachParticlesEstimate)
{
  make_2d_block(12, 8);
  set_pair("tensor plane_strain");
  commands({"timestep 1e-9", "fix dt all mps/dt 0.5", "compute s all mps/strain vonmises step",
            "compute lo all reduce min c_s[2]", "compute hi all reduce max c_s[2]",
            "group fast id 40", "compute vfast fast reduce max c_s[2]", "run 0"});
  const double est = evaluate("f_dt[1]");
  EXPECT_EQ(evaluate("c_lo"), est);
  // at rest and unstrained every particle allows the same, to the round-off of its F
  EXPECT_NEAR(evaluate("c_hi"), est, 1e-12 * est);
  command("velocity fast set 300 0 0 units box");
  command("run 0");
  EXPECT_EQ(evaluate("c_lo"), evaluate("f_dt[1]"));
  EXPECT_NEAR(evaluate("c_vfast"), est * c_p() / (c_p() + 300.0), 1e-12 * est);
  EXPECT_NEAR(evaluate("c_hi"), est, 1e-12 * est); // the others do not see the fast one's speed
  map_positions(diagonal(0.8, 1.0, 1.0));
  command("run 0");
  EXPECT_NEAR(evaluate("c_hi"), 0.8 * est, 1e-9 * est);
  EXPECT_EQ(evaluate("c_lo"), evaluate("f_dt[1]"));
}

TEST_F(MPSAdaptiveStep, PairwiseForcesDoNotStiffenUnderCompression)
{
  make_2d_block(12, 8);
  set_pair("pairwise plane_strain");
  commands({"fix dt all mps/dt 0.5", "run 0"});
  const double before = evaluate("f_dt[1]");
  map_positions(diagonal(0.8, 1.0, 1.0));
  command("run 0");
  EXPECT_EQ(evaluate("f_dt[1]"), before);
  EXPECT_EQ(evaluate("f_dt[2]"), 1.0);
}

TEST_F(MPSAdaptiveStep, BoundsAndEvery)
{
  make_2d_block(12, 8);
  set_pair("tensor plane_strain");
  const double dt0 = L0 / c_p();
  commands({"fix dt all mps/dt 0.5 max " + num(0.3 * dt0), "run 0"});
  EXPECT_NEAR(evaluate("dt"), 0.3 * dt0, 1e-12 * dt0);
  commands({"unfix dt", "fix dt all mps/dt 0.5 min " + num(0.6 * dt0) + " every 10", "run 0"});
  EXPECT_NEAR(evaluate("dt"), 0.6 * dt0, 1e-12 * dt0);
  // a short run advances the time by the steps actually taken
  commands({"unfix dt", "fix dt all mps/dt 0.25", "reset_timestep 0", "run 4"});
  EXPECT_NEAR(evaluate("time"), 4 * 0.25 * dt0, 1e-9 * dt0);
}

TEST_F(MPSAdaptiveStep, Arguments)
{
  make_2d_block(6, 6);
  EXPECT_LAMMPS_ERROR("Illegal fix mps/dt command", command("fix dt all mps/dt"));
  EXPECT_LAMMPS_ERROR("fix mps/dt fraction must be > 0, got 0", command("fix dt all mps/dt 0"));
  EXPECT_LAMMPS_ERROR("Unknown fix mps/dt keyword 'often'",
                      command("fix dt all mps/dt 0.5 often 2"));
  EXPECT_LAMMPS_ERROR("fix mps/dt keyword 'every' needs a value",
                      command("fix dt all mps/dt 0.5 every"));
  EXPECT_LAMMPS_ERROR("fix mps/dt every must be > 0", command("fix dt all mps/dt 0.5 every 0"));
  EXPECT_LAMMPS_ERROR("fix mps/dt min 2e-07 exceeds max 1e-07",
                      command("fix dt all mps/dt 0.5 min 2e-7 max 1e-7"));
  command("group left id 1:10");
  EXPECT_LAMMPS_ERROR("fix mps/dt must be defined for group all",
                      command("fix dt left mps/dt 0.5"));
  command("fix dt all mps/dt 0.5");
  command("pair_style zero 1.0");
  command("pair_coeff * *");
  EXPECT_LAMMPS_ERROR("fix mps/dt requires pair_style mps/elastoplastic", command("run 0"));
}

// Without the fix: one warning per run when dt exceeds the estimate, naming the step, the atom
// that sets the estimate and its stretch; none while dt is below it.
TEST_F(MPSAdaptiveStep, WarnsWhenCompressionLowersTheEstimate)
{
  open(logfile);
  load_plugin();
  make_2d_block(12, 8);
  set_pair("tensor plane_strain");
  const double dt0 = L0 / c_p();
  commands({"timestep " + num(0.9 * dt0), "run 0"});
  map_positions(diagonal(0.5, 1.0, 1.0));
  commands({"run 0", "run 0"});
  close();
  const std::string text = read_text_file(logfile);
  const std::string key = "exceeds the mps/elastoplastic stable estimate";
  int n = 0;
  for (auto at = text.find(key); at != std::string::npos; at = text.find(key, at + 1)) n++;
  EXPECT_EQ(n, 2) << "one warning in each of the two runs after the compression";
  EXPECT_THAT(text, ContainsRegex("WARNING: Step 0: the time step [0-9.e-]+ exceeds the "
                                  "mps/elastoplastic stable estimate [0-9.e-]+ set by atom [0-9]+ "
                                  "\\(smallest principal stretch 0.5\\): use fix mps/dt"));
}

// The estimate is scaled by the measured linear limit 2 / omega_max of the particles at the
// first setup (power iteration, 41 force evaluations) when that is below l0 / c: free surfaces
// and corners of a 3D pairwise block put it there; a periodic tensor lattice, whose limit is
// about 1.6 l0 / c_P, keeps the factor 1. The measurement leaves no trace: the positions are
// restored bitwise and the forces equal those of a second run 0, which measures nothing.
TEST_F(MPSAdaptiveStep, ScaledByTheLinearLimitOfTheBodyAsSetUp)
{
  open(logfile);
  load_plugin();
  make_3d_block(6, 6, 6);
  set_pair("pairwise 3d");
  const auto x_before = positions();
  commands({"fix dt all mps/dt 0.5", "run 0"});
  const auto x_after = positions();
  const auto f_first = forces();
  command("run 0");
  EXPECT_EQ(max_abs_difference(x_before, x_after), 0.0);
  EXPECT_EQ(max_abs_difference(f_first, forces()), 0.0);
  const Lame l = copper_lame("3d");
  const double c =
      std::max(std::sqrt((l.lambda + 2.0 * l.mu) / RHO_CU), std::sqrt(5.0 * l.mu / RHO_CU));
  const double factor = evaluate("f_dt[1]") / (L0 / c);
  close();
  const std::string text = read_text_file(logfile);
  EXPECT_THAT(text, ContainsRegex("linear limit of the particles as set up 2/omega_max [0-9.e-]+ "
                                  "\\([0-9.]+ min l0/c, 41 force evaluations\\): the estimates "
                                  "are scaled by 0\\.[0-9]+"));
  EXPECT_GT(factor, 0.5);
  EXPECT_LT(factor, 0.99);
  const auto at = text.find("the estimates are scaled by ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(factor, std::stod(text.substr(at + 28)), 1e-12);

  open(logfile);
  load_plugin();
  // a periodic 6 x 6 x 6 simple cubic lattice
  commands({"units si", "dimension 3", "boundary p p p", "atom_style atomic",
            "atom_modify map array", "lattice sc " + num(L0), "region box block 0 6 0 6 0 6",
            "create_box 1 box", "create_atoms 1 box", "mass 1 " + num(RHO_CU * L0 * L0 * L0)});
  set_pair("tensor 3d");
  commands({"fix dt all mps/dt 0.5", "run 0"});
  const Lame l3 = copper_lame("3d");
  EXPECT_NEAR(evaluate("f_dt[1]"), L0 / std::sqrt((l3.lambda + 2.0 * l3.mu) / RHO_CU), 1e-12);
  close();
  EXPECT_THAT(read_text_file(logfile), ContainsRegex("the estimates are scaled by 1,"));
}

// A particle crushed flat sets an estimate the run cannot live with: below 'floor' times the
// first setup's estimate (default 1e-3) the run stops, naming the particle and its stretch,
// instead of crawling; floor 0, or min, lets it go on.
TEST_F(MPSAdaptiveStep, StopsWhenACrushedParticleWouldMakeTheRunCrawl)
{
  make_2d_block(12, 8);
  set_pair("tensor plane_strain");
  commands({"timestep 1e-9", "fix dt all mps/dt 0.5 floor 0.5", "run 0"});
  // the whole block compressed to 0.4 in x: the estimate falls to 0.4 of the first one
  map_positions(diagonal(0.4, 1.0, 1.0));
  EXPECT_LAMMPS_ERROR("Step 0: fix mps/dt: the stable estimate .* fell below 0.5 of the first one "
                      "\\(.*\\), set by atom [0-9]+ \\(smallest principal stretch 0.4\\): the "
                      "particle is crushed",
                      command("run 0"));
  command("unfix dt");
  command("fix dt all mps/dt 0.5 floor 0");
  command("run 0");
  EXPECT_LAMMPS_ERROR("fix mps/dt floor must be in \\[0, 1\\), got 1",
                      command("fix dt2 all mps/dt 0.5 floor 1"));
}
