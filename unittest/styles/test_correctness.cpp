// What a run reports must not depend on the number of ranks, and a restart must continue it to
// the bit: the step factor and a pending reach growth kept in restart files, the exact sums of
// the plastic work and the interface heat, and the measured linear limit, compared between the
// instance on all ranks and one on each rank alone (the comparison means something under
// mpirun: styles.mpi.np2/np4.MPSCorrectness); free-flight particles of the pairwise formulation
// carry no energy; one fix mps/plastic only; atom IDs beyond 2^31 (LAMMPS_BIGBIG) named exactly.
#include "mps_fixture.h"

#include "atom.h"
#include "force.h"
#include "lammps.h"
#include "pair.h"

#include <cmath>
#include <functional>
#include <string>

using namespace mpstest;
using ::testing::HasSubstr;

namespace {

class MPSCorrectness : public MPSStyleTest {
 protected:
  // the value of expr after deck() on all ranks, and on each rank alone
  std::pair<double, double> on_all_and_alone(const std::function<void()> &deck,
                                             const std::string &expr)
  {
    open();
    deck();
    const double all = evaluate(expr);
    open_on(MPI_COMM_SELF);
    deck();
    const double alone = evaluate(expr);
    close();
    return {all, alone};
  }

  // 2D: a lower body (type 1, rows 0..4) and an upper one (type 2, rows 5..9) 0.9 l0 above it,
  // touching; IDs in lattice order
  std::string two_bodies_data()
  {
    std::string text = "LAMMPS data file: two touching bodies\n\n121 atoms\n2 atom types\n\n";
    text += "-1e-3 11e-3 xlo xhi\n-1e-3 11e-3 ylo yhi\n-5e-4 5e-4 zlo zhi\n\nMasses\n\n";
    for (int t = 1; t <= 2; t++) text += std::to_string(t) + " " + num(RHO_CU * L0 * L0) + "\n";
    text += "\nAtoms # atomic\n\n";
    int id = 0;
    for (int j = 0; j <= 10; j++)
      for (int i = 0; i <= 10; i++)
        text += std::to_string(++id) + (j <= 4 ? " 1 " : " 2 ") + num(i * L0) + " " +
                num(j * L0 - (j <= 4 ? 0.0 : 0.1 * L0)) + " 0\n";
    const std::string path = temp_path("two_bodies.data");
    write_text_file(path, text);
    return path;
  }
};

} // namespace

// The step factor is measured once, on the particles as set up, for the settings and materials
// it belongs to; a restart file keeps it (without it, the restarted run measured again on the
// compressed block and fix mps/dt set another step). The same pair_style issued again keeps it
// too; another one measures anew, on the compressed block as it is.
TEST_F(MPSCorrectness, StepFactorSurvivesARestartWithFixDt)
{
  const std::string restart = temp_path("factor.restart");
  load_plugin();
  make_3d_block(6, 6, 6);
  set_pair("pairwise 3d");
  commands({"fix nve all nve", "fix dt all mps/dt 0.5", "run 0"});
  const double measured = evaluate("f_dt[1]");
  map_positions({Vec3{0.7, 0, 0}, Vec3{0, 0.7, 0}, Vec3{0, 0, 0.7}});
  commands({"run 0", "write_restart " + restart});
  const double before = evaluate("f_dt[1]");
  EXPECT_EQ(before, measured); // pairwise: the estimate does not follow the compression
  set_pair("pairwise 3d");
  command("run 0");
  EXPECT_EQ(evaluate("f_dt[1]"), before) << "the same pair_style keeps the factor";

  open();
  load_plugin();
  command("read_restart " + restart);
  set_pair("pairwise 3d");
  commands({"fix nve all nve", "fix dt all mps/dt 0.5", "run 0"});
  EXPECT_EQ(evaluate("f_dt[1]"), before) << "the restarted run keeps the factor";
  set_pair("pairwise 3d re 2.0");
  command("run 0");
  const double anew = evaluate("f_dt[1]");
  EXPECT_NE(anew, before) << "other settings measure anew";
  // on the compressed block, from the change of the forces (measured from the forces themselves,
  // the compressed block's own forces swamped the perturbation: 4e-10 s)
  EXPECT_GT(anew, 0.5 * before);
  close();
  remove_file(restart);
}

// A reach growth requested at the last force evaluation before a restart file is written (it is
// applied at the next rebuild) is kept in the file: the block of GrownReachSurvivesARestart,
// stretched twice along 22.5 degrees, writes its restart file right after the update that asks
// for the growth. The restarted run applies it at its setup and ends bitwise where the
// uninterrupted one does; with the request forgotten (before the file kept it) its ghost cutoff
// stays at 1.5 x 1.5 l0 + skin and the positions differ.
TEST_F(MPSCorrectness, PendingReachGrowthSurvivesARestart)
{
  const double c = std::cos(std::acos(-1.0) / 8), s = std::sin(std::acos(-1.0) / 8);
  const double a = 2.0, b = 0.5;
  const std::string restart = temp_path("pending.restart"), log = temp_path("pending.log");
  auto styles = [&]() {
    set_pair("tensor plane_strain update 0.01");
    commands({"fix nve all nve", "timestep 5e-11"});
  };
  load_plugin();
  make_2d_block(12, 8);
  styles();
  command("run 0");
  map_positions({Vec3{a * c * c + b * s * s, (a - b) * c * s, 0},
                 Vec3{(a - b) * c * s, a * s * s + b * c * c, 0}, Vec3{0, 0, 1}});
  // the update at this setup asks for the growth; the file is written before it is applied
  // (the velocities are in it: velocity create rescales by a sum in the ranks' local order)
  commands({"run 0", "velocity all create 1e27 31337 loop geom", "write_restart " + restart,
            "run 0", "run 200"});
  const auto x = positions();

  open(log);
  load_plugin();
  command("read_restart " + restart);
  styles();
  command("run 200");
  EXPECT_EQ(max_abs_difference(x, positions()), 0.0);
  close();
  const std::string text = read_text_file(log);
  remove_file(log);
  remove_file(restart);
  EXPECT_THAT(text, HasSubstr("ghost atom cutoff = 0.0047875"));
}

// The power iteration's Rayleigh quotient sums over the ranks exactly: the measured 2/omega_max
// has the same bits on any number of ranks (with sums in rank order it did not, so its rounding
// to the three-digit factor could differ).
TEST_F(MPSCorrectness, LinearLimitOnAnyNumberOfRanks)
{
  const std::string data = block_data(3, 6, 6, 6);
  auto deck = [&]() {
    load_plugin();
    read_block(data, 3, "s s s");
    set_pair("pairwise 3d");
    command("run 0");
  };
  double limit[2];
  for (int k = 0; k < 2; k++) {
    if (k == 0)
      open();
    else
      open_on(MPI_COMM_SELF);
    deck();
    int dim = -1;
    limit[k] = *static_cast<double *>(lmp->force->pair->extract("linear_limit", dim));
    close();
  }
  EXPECT_GT(limit[0], 0.0);
  EXPECT_EQ(limit[0], limit[1]);
}

// The plastic work of fix mps/plastic, and the heat fix mps/heat reports (the thermal energy and
// the heat across the interface of two touching bodies at 300 and 400 K), summed exactly: the
// same bits on all ranks as on one.
TEST_F(MPSCorrectness, PlasticWorkAndHeatOnAnyNumberOfRanks)
{
  const std::string block = block_data(2, 12, 8, 0);
  const auto work = on_all_and_alone(
      [&]() {
        load_plugin();
        read_block(block, 2, "s s p");
        set_pair("tensor plane_strain");
        commands({"fix plast all mps/plastic", "fix nve all nve", "timestep 2e-8",
                  "velocity all ramp vx -150 150 y 0 8e-3 sum no",
                  "velocity all create 3e20 4928 loop geom sum yes", "run 100"});
      },
      "f_plast");
  EXPECT_GT(work.first, 0.0);
  EXPECT_EQ(work.first, work.second);

  const std::string pair = two_bodies_data();
  for (const char *expr : {"f_heat[1]", "f_heat"}) {
    const auto heat = on_all_and_alone(
        [&]() {
          load_plugin();
          commands({"units si", "dimension 2", "boundary s s p", "atom_style atomic",
                    "atom_modify map array", "read_data " + pair,
                    "pair_style mps/elastoplastic tensor plane_strain",
                    "pair_coeff 1 1 " + copper() + " body 1",
                    "pair_coeff 2 2 " + copper() + " body 2", "pair_coeff 1 2 contact",
                    "variable T atom 300+100*(type-1)", "fix plast all mps/plastic temperature v_T",
                    "fix heat all mps/heat contact 1e9", "fix nve all nve", "timestep 2e-8",
                    "thermo_style custom step f_heat[1]", "run 50"});
        },
        expr);
    EXPECT_NE(heat.first, 0.0) << expr;
    EXPECT_EQ(heat.first, heat.second) << expr;
  }
  remove_file(pair);
}

// A pairwise body in free flight is not computed: no loop of the pass touches it, so its
// particles carry exactly no energy (the plastic and energy loops once ran over them, and their
// round-off strains of a translated lattice gave them some).
TEST_F(MPSCorrectness, FreeFlightPairwiseParticlesCarryNoEnergy)
{
  const std::string pair = two_bodies_data();
  load_plugin();
  commands({"units si",
            "dimension 2",
            "boundary s s p",
            "atom_style atomic",
            "atom_modify map array",
            "read_data " + pair,
            "group upper type 2",
            "group lower type 1",
            "displace_atoms upper move 0 6e-3 0",
            "pair_style mps/elastoplastic pairwise plane_strain",
            "pair_coeff 1 1 " + copper() + " body 1",
            "pair_coeff 2 2 " + copper() + " body 2",
            "pair_coeff 1 2 contact",
            "fix plast all mps/plastic",
            "fix nve all nve",
            "velocity upper set 3 -20 0",
            "velocity lower ramp vx -5 5 y 0 4e-3",
            "timestep 2e-8",
            "compute ea all pe/atom",
            "compute emin upper reduce min c_ea",
            "compute emax upper reduce max c_ea",
            "compute cp all pair mps/elastoplastic",
            "thermo_style custom step c_emin c_emax c_cp[5]",
            "thermo 10",
            "run 40"});
  EXPECT_EQ(evaluate("c_cp[5]"), 1.0) << "the upper body is asleep";
  EXPECT_EQ(evaluate("c_emin"), 0.0);
  EXPECT_EQ(evaluate("c_emax"), 0.0);
  remove_file(pair);
}

// The pair style, fix mps/heat and compute mps/strain read one plastic state.
TEST_F(MPSCorrectness, OneFixPlasticOnly)
{
  load_plugin();
  make_2d_block(6, 6);
  set_pair("tensor plane_strain");
  commands({"fix p1 all mps/plastic", "fix p2 all mps/plastic"});
  EXPECT_LAMMPS_ERROR("Only one fix mps/plastic may be defined", command("run 0"));
}

// Atom IDs beyond 2^31 (with LAMMPS_BIGBIG; 2e9 with 32-bit IDs) reach the messages and the
// outputs that name an atom unchanged: no reduction casts them to int.
TEST_F(MPSCorrectness, LargeAtomIdsAreNamedExactly)
{
  const LAMMPS_NS::tagint offset =
      sizeof(LAMMPS_NS::tagint) == 8 ? LAMMPS_NS::tagint(3000000000) : 2000000000;
  const int n = 7;
  auto data = [&](bool lone) {
    std::string text = "LAMMPS data file: large IDs\n\n" + std::to_string(n * n + (lone ? 1 : 0)) +
                       " atoms\n1 atom types\n\n-1e-3 15e-3 xlo xhi\n-1e-3 8e-3 ylo yhi\n-5e-4 "
                       "5e-4 zlo zhi\n\nMasses\n\n1 " +
                       num(RHO_CU * L0 * L0) + "\n\nAtoms # atomic\n\n";
    LAMMPS_NS::tagint id = offset;
    for (int j = 0; j < n; j++)
      for (int i = 0; i < n; i++)
        text += std::to_string(++id) + " 1 " + num(i * L0) + " " + num(j * L0) + " 0\n";
    if (lone) text += std::to_string(++id) + " 1 " + num(13 * L0) + " " + num(3 * L0) + " 0\n";
    const std::string path = temp_path("large_ids.data");
    write_text_file(path, text);
    return path;
  };
  auto deck = [&](const std::string &file) {
    commands({"units si", "dimension 2", "boundary s s p", "atom_style atomic",
              "atom_modify map hash", "read_data " + file});
    set_pair("tensor plane_strain");
    commands({"fix nve all nve", "fix dt all mps/dt 0.5"});
  };
  const std::string with_lone = data(true);
  load_plugin();
  deck(with_lone);
  EXPECT_LAMMPS_ERROR("Atom " + std::to_string(offset + n * n + 1) + " has no family",
                      command("run 0"));
  remove_file(with_lone);

  const std::string block = data(false);
  open();
  load_plugin();
  deck(block);
  commands({"velocity all set 0 -50 0", "run 0"});
  // every particle allows the same step: the lowest ID names it
  EXPECT_EQ(evaluate("f_dt[3]"), static_cast<double>(offset + 1));
  remove_file(block);
}
