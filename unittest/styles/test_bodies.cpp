// Bodies by molecule ID (pair_style ... bodies molecule), bodies created during a run (fix
// deposit, create_atoms between runs) and bodies in free flight (free_flight skip): families
// never cross bodies, contact acts between two bodies of one type, a new body gets its family
// when it appears, a restart in the middle of a deposition continues it to the bit, and the bad
// inputs of insertion stop with a message that names the atom or the option.

#include "mps_fixture.h"

#include "atom.h"

#include <cmath>
#include <string>
#include <vector>

using namespace mpstest;

namespace {

constexpr double C_P = 4615.0; // copper's P-wave speed (m/s), for the time step

class MPSBodies : public MPSStyleTest {
 protected:
  void SetUp() override
  {
    MPSStyleTest::SetUp();
    load_plugin();
  }

  // A 2D box for blocks of copper on a square lattice of spacing L0 (lattice units below),
  // optionally with molecule IDs on owned and ghost atoms.
  void box(bool molecules, int types = 1, const std::string &ghost = "ghost yes",
           const std::string &boundary = "m m p")
  {
    commands({"units si", "dimension 2", "boundary " + boundary, "atom_style atomic",
              "atom_modify map array", "lattice sq " + num(L0),
              "region box block 0 24 0 16 -0.5 0.5", "create_box " + std::to_string(types) + " box",
              "mass * " + num(RHO_CU * L0 * L0), "neighbor " + num(0.3 * L0) + " bin",
              "comm_modify vel yes"});
    if (molecules) command("fix mol all property/atom mol " + ghost);
  }
  // a block of sites x0..x1, y0..y1 (lattice units) of this type and (if given) molecule ID
  void block(const std::string &name, int x0, int x1, int y0, int y1, int type = 1, int mol = -1)
  {
    commands({"region " + name + " block " + num(x0 - 0.25) + " " + num(x1 + 0.25) + " " +
                  num(y0 - 0.25) + " " + num(y1 + 0.25) + " -0.5 0.5",
              "create_atoms " + std::to_string(type) + " region " + name,
              "group " + name + " region " + name});
    if (mol >= 0) command("set group " + name + " mol " + std::to_string(mol));
  }
  // Two 6 x 6 blocks, the right one `gap` spacings from the left one, which moves right at v:
  // molecules 1 and 2 of type 1 (bodies molecule), or types 1 and 2 as bodies 1 and 2.
  void two_blocks(bool by_molecule, int gap, double v, const std::string &keywords = "")
  {
    box(by_molecule, by_molecule ? 1 : 2);
    block("left", 0, 5, 0, 5, 1, by_molecule ? 1 : -1);
    block("right", 5 + gap, 10 + gap, 0, 5, by_molecule ? 1 : 2, by_molecule ? 2 : -1);
    if (by_molecule) {
      commands({"pair_style mps/elastoplastic tensor plane_strain bodies molecule " + keywords,
                "pair_coeff 1 1 " + copper(), "pair_coeff 1 1 contact range 1.1 damping 0.1"});
    } else {
      commands({"pair_style mps/elastoplastic tensor plane_strain " + keywords,
                "pair_coeff 1 1 " + copper() + " body 1", "pair_coeff 2 2 " + copper() + " body 2",
                "pair_coeff 1 2 contact range 1.1 damping 0.1"});
    }
    commands({"velocity left set " + num(v) + " 0 0 units box", "fix nve all nve",
              "timestep " + num(0.2 * L0 / C_P), "compute pairs all pair mps/elastoplastic",
              "compute st all mps/strain vonmises partners contact"});
  }
  // a molecule template file: the sites (lattice units, z = 0) of an n x n square centred on
  // the origin
  std::string square_template(int n)
  {
    std::string text = "# " + std::to_string(n) + " x " + std::to_string(n) + " square\n\n" +
                       std::to_string(n * n) + " atoms\n\nCoords\n\n";
    int id = 0;
    for (int j = 0; j < n; j++)
      for (int i = 0; i < n; i++)
        text += std::to_string(++id) + " " + num((i - 0.5 * (n - 1)) * L0) + " " +
                num((j - 0.5 * (n - 1)) * L0) + " 0\n";
    text += "\nTypes\n\n";
    for (int k = 1; k <= n * n; k++) text += std::to_string(k) + " 1\n";
    return material_file("square" + std::to_string(n) + ".mol", text);
  }
  std::vector<double> column(const std::string &compute, int col)
  {
    std::vector<double> out;
    for (const auto &row : peratom(compute)) out.push_back(row[col]);
    return out;
  }
};

} // namespace

TEST_F(MPSBodies, KeywordErrors)
{
  box(false);
  block("a", 0, 5, 0, 5);
  EXPECT_LAMMPS_ERROR("Unknown pair_style mps/elastoplastic bodies 'atoms': use type or molecule",
                      command("pair_style mps/elastoplastic tensor plane_strain bodies atoms"));
  EXPECT_LAMMPS_ERROR(
      "Unknown pair_style mps/elastoplastic free_flight 'never': use skip or compute",
      command("pair_style mps/elastoplastic tensor plane_strain free_flight never"));
  command("pair_style mps/elastoplastic tensor plane_strain bodies molecule");
  EXPECT_LAMMPS_ERROR("with pair_style mps/elastoplastic bodies molecule each molecule ID is a "
                      "body \\(drop 'body N'\\)",
                      command("pair_coeff 1 1 " + copper() + " body 2"));
  command("pair_coeff 1 1 " + copper());
  EXPECT_LAMMPS_ERROR("bodies molecule needs molecule IDs: an atom style that has them, or 'fix "
                      "property/atom mol ghost yes'",
                      command("run 0"));
}

// By molecule, every type pair can touch: one type needs its own contact settings.
TEST_F(MPSBodies, OneTypeNeedsContactSettings)
{
  box(true);
  block("left", 0, 5, 0, 5, 1, 1);
  block("right", 7, 12, 0, 5, 1, 2);
  commands({"pair_style mps/elastoplastic tensor plane_strain bodies molecule",
            "pair_coeff 1 1 " + copper()});
  EXPECT_LAMMPS_ERROR("Types 1 and 1 can belong to different bodies \\(bodies molecule: each "
                      "molecule is a body\\) and need 'pair_coeff 1 1 contact ...'",
                      command("run 0"));
}

// Two blocks of one type side by side, one spacing apart (within re = 1.5 l0): as one body the
// facing columns join each other's families; as two molecules they do not, and every family is
// that of the blocks as two types, as two bodies.
TEST_F(MPSBodies, FamiliesNeverCrossBodies)
{
  two_blocks(true, 1, 0.0);
  command("run 0");
  const auto by_molecule = column("st", 1);
  const auto touching = column("st", 2);

  open();
  load_plugin();
  two_blocks(false, 1, 0.0);
  command("run 0");
  EXPECT_EQ(by_molecule, column("st", 1));
  EXPECT_EQ(touching, column("st", 2));

  open();
  load_plugin();
  box(false);
  block("left", 0, 5, 0, 5);
  block("right", 6, 11, 0, 5);
  set_pair("tensor plane_strain");
  commands({"compute st all mps/strain vonmises partners", "run 0"});
  const auto one_body = column("st", 1);
  int crossing = 0;
  for (size_t i = 0; i < one_body.size(); i++) crossing += one_body[i] != by_molecule[i];
  EXPECT_EQ(crossing, 2 * 6) << "the two facing columns gain partners across the gap as one body";
  // the facing columns touch their neighbours across the gap, and only they
  int touching_atoms = 0;
  for (double t : touching) touching_atoms += t > 0;
  EXPECT_EQ(touching_atoms, 2 * 6);
}

// Contact between two bodies of one type: the blocks as molecules collide and part exactly as
// the blocks as two types (the same families and the same contact pairs, summed in the same
// order).
TEST_F(MPSBodies, ContactBetweenMoleculesOfOneType)
{
  two_blocks(true, 2, 200.0);
  command("run 0");
  EXPECT_EQ(evaluate("c_pairs[1]"), 0.0);
  command("run 400");
  const auto a = positions();
  const double touched = evaluate("c_pairs[1]");

  open();
  load_plugin();
  two_blocks(false, 2, 200.0);
  commands({"run 0", "run 400"});
  EXPECT_EQ(max_abs_difference(a, positions()), 0.0);
  EXPECT_EQ(touched, evaluate("c_pairs[1]"));
  // the left block has slowed: momentum went to the right one through the contact
  EXPECT_LT(evaluate("vcm(left,x)"), 150.0);
  EXPECT_GT(evaluate("vcm(right,x)"), 20.0);
}

// free_flight skip: both blocks sleep until the contact list finds them within reach, and the
// run then follows the computed one to round-off.
TEST_F(MPSBodies, FreeFlightSleepsUntilContact)
{
  two_blocks(true, 4, 200.0, "free_flight skip");
  command("run 0");
  EXPECT_EQ(evaluate("c_pairs[5]"), 2.0);
  command("run 50");
  EXPECT_EQ(evaluate("c_pairs[5]"), 2.0) << "still three spacings apart";
  command("run 650");
  EXPECT_EQ(evaluate("c_pairs[5]"), 0.0) << "woken by the contact";
  const auto a = positions();

  open();
  load_plugin();
  two_blocks(true, 4, 200.0, "free_flight compute");
  command("run 700");
  EXPECT_EQ(evaluate("c_pairs[5]"), 0.0);
  // the skipped stresses are round-off (or exactly zero: F = K K^-1 on a perfect lattice)
  EXPECT_LT(max_abs_difference(a, positions()), 1e-9 * L0);
}

// A body pushed by a fix is no longer a rigid flight: it wakes at the next step.
TEST_F(MPSBodies, PushedBodyWakes)
{
  auto run = [&](const std::string &skip) {
    box(true);
    block("a", 0, 7, 0, 5, 1, 1);
    commands({"region edge block -0.25 0.25 INF INF -0.5 0.5", "group edge region edge"});
    commands(
        {"pair_style mps/elastoplastic tensor plane_strain bodies molecule free_flight " + skip,
         "pair_coeff 1 1 " + copper(), "pair_coeff 1 1 contact", "fix nve all nve",
         "fix push edge addforce " + num(-1e-4 * E_CU * L0) + " 0 0",
         "timestep " + num(0.2 * L0 / C_P), "compute pairs all pair mps/elastoplastic", "run 0"});
  };
  run("skip");
  EXPECT_EQ(evaluate("c_pairs[5]"), 1.0);
  command("run 200");
  EXPECT_EQ(evaluate("c_pairs[5]"), 0.0);
  const auto a = positions();
  open();
  load_plugin();
  run("compute");
  command("run 200");
  EXPECT_LT(max_abs_difference(a, positions()), 1e-9 * L0);
}

// A body moved between runs (displace_atoms) is no longer a rigid flight: the setup of the next
// run wakes it, and it carries the stress of the stretch (the default is free_flight skip).
TEST_F(MPSBodies, DisplacedBodyWakes)
{
  box(false);
  block("a", 0, 7, 0, 5);
  set_pair("tensor plane_strain");
  commands({"compute pairs all pair mps/elastoplastic", "run 0"});
  EXPECT_EQ(evaluate("c_pairs[5]"), 1.0);
  EXPECT_EQ(evaluate("pe"), 0.0);
  commands({"displace_atoms all ramp x 0.0 " + num(1e-3 * 7 * L0) + " x 0.0 " + num(7 * L0) +
                " units box",
            "run 0"});
  EXPECT_EQ(evaluate("c_pairs[5]"), 0.0);
  EXPECT_GT(evaluate("pe"), 0.0);
}

// Erosion (pair_style ... erode s): inverted particles, or particles crushed below the smallest
// principal stretch s, are detached instead of stopping the run; the rest carry on.
TEST_F(MPSBodies, ErosionDetachesCrushedParticles)
{
  EXPECT_LAMMPS_ERROR("pair_style mps/elastoplastic erode must lie in \\[0, 1\\), got 1.5",
                      command("pair_style mps/elastoplastic tensor plane_strain erode 1.5"));
  EXPECT_LAMMPS_ERROR("pair_style mps/elastoplastic erode needs the tensor formulation",
                      command("pair_style mps/elastoplastic pairwise plane_strain erode 0.1"));
  box(false);
  block("a", 0, 16, 0, 6);
  set_pair("tensor plane_strain re 3.0 erode 0.1");
  commands({"compute pairs all pair mps/elastoplastic", "run 0"});
  EXPECT_EQ(evaluate("c_pairs[6]"), 0.0);
  // the left end mirrored about x = 0: det F = -1 there, as in MPSDeckErrors.InvertedParticles
  double **x = lmp->atom->x;
  for (int i = 0; i < lmp->atom->nlocal; i++)
    if (x[i][0] < 3.5 * L0) x[i][0] = -x[i][0];
  EXPECT_NO_THROW(command("run 0"));
  EXPECT_GT(evaluate("c_pairs[6]"), 0.0);
  EXPECT_EQ(evaluate("c_pairs[3]"), evaluate("c_pairs[6]")) << "the eroded are the detached";
  // a uniform compression to 0.05 in x: every particle is crushed below 0.1
  open();
  load_plugin();
  box(false);
  block("a", 0, 16, 0, 6);
  set_pair("tensor plane_strain erode 0.1");
  commands({"compute pairs all pair mps/elastoplastic", "run 0"});
  map_positions({Vec3{0.05, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}});
  EXPECT_NO_THROW(command("run 0"));
  EXPECT_EQ(evaluate("c_pairs[6]"), evaluate("count(all)"));
}

// A body created between runs (create_atoms ... mol) gets its family at the next run: the same
// as the same square present from the start, never joined to the block beside it.
TEST_F(MPSBodies, CreatedBodyGetsItsFamily)
{
  const auto tmpl = square_template(4);
  box(true);
  block("left", 0, 5, 0, 5, 1, 1);
  commands({"molecule sq " + tmpl,
            "pair_style mps/elastoplastic tensor plane_strain bodies molecule",
            "pair_coeff 1 1 " + copper(), "pair_coeff 1 1 contact", "fix nve all nve",
            "fix plast all mps/plastic", "timestep " + num(0.2 * L0 / C_P),
            "compute st all mps/strain vonmises partners", "run 10"});
  // sites 7..10 x 0..3: two spacings from the block
  commands({"create_atoms 0 single " + num(8.5 * L0) + " " + num(1.5 * L0) +
                " 0 mol sq 4711 rotate 0 0 0 1 units box",
            "run 0"});
  const auto partners = column("st", 1);
  ASSERT_EQ(partners.size(), 36u + 16u);
  EXPECT_EQ(evaluate("count(all)"), 52.0);

  open();
  load_plugin();
  box(false, 2);
  block("left", 0, 5, 0, 5, 1);
  block("square", 7, 10, 0, 3, 2);
  commands({"pair_style mps/elastoplastic tensor plane_strain",
            "pair_coeff 1 1 " + copper() + " body 1", "pair_coeff 2 2 " + copper() + " body 2",
            "pair_coeff 1 2 contact", "compute st all mps/strain vonmises partners", "run 0"});
  EXPECT_EQ(partners, column("st", 1));
}

// A body created later whose families are larger than any before (a finer spacing under one
// family radius) widens the rows of partner IDs: the older families keep their partners.
TEST_F(MPSBodies, LargerCreatedFamiliesWidenTheRows)
{
  box(false, 2);
  block("left", 0, 5, 0, 5, 1);
  commands({"mass 2 " + num(RHO_CU * 0.25 * L0 * L0),
            "pair_style mps/elastoplastic tensor plane_strain re/length " + num(1.6 * L0),
            "pair_coeff 1 1 " + copper() + " body 1", "pair_coeff 2 2 " + copper() + " body 2",
            "pair_coeff 1 2 contact", "fix nve all nve", "timestep " + num(0.1 * L0 / C_P),
            "compute st all mps/strain vonmises partners", "run 0"});
  const auto before = column("st", 1);
  ASSERT_EQ(before.size(), 36u);
  // half the spacing, the same radius: 28 partners inside, against 8 in the first block
  commands({"lattice sq " + num(0.5 * L0),
            "region fine block " + num(9.8 * L0) + " " + num(13.2 * L0) + " " + num(-0.2 * L0) +
                " " + num(3.2 * L0) + " -0.5 0.5 units box",
            "create_atoms 2 region fine", "run 0"});
  const auto partners = column("st", 1), strain = column("st", 0);
  ASSERT_GT(partners.size(), 36u);
  double largest = 0.0;
  for (std::size_t k = 36; k < partners.size(); k++) largest = std::max(largest, partners[k]);
  EXPECT_GT(largest, 20.0);
  for (std::size_t k = 0; k < 36; k++) {
    EXPECT_EQ(partners[k], before[k]) << "atom " << k + 1;
    EXPECT_LT(std::fabs(strain[k]), 1e-12) << "atom " << k + 1;
  }
  command("run 20");
  EXPECT_EQ(column("st", 1)[0], before[0]);
}

// The bad inputs of insertion: a body of one particle, and a body placed over another.
TEST_F(MPSBodies, InsertionErrors)
{
  const std::string single =
      material_file("single.mol", "# one atom\n\n1 atoms\n\nCoords\n\n1 0 0 0\n\nTypes\n\n1 1\n");
  const auto tmpl = square_template(4);
  auto setup = [&]() {
    box(true);
    block("left", 0, 5, 0, 5, 1, 1);
    commands({"molecule one " + single, "molecule sq " + tmpl,
              "pair_style mps/elastoplastic tensor plane_strain bodies molecule",
              "pair_coeff 1 1 " + copper(), "pair_coeff 1 1 contact", "fix nve all nve",
              "timestep " + num(0.2 * L0 / C_P), "run 0"});
  };
  setup();
  command("create_atoms 0 single " + num(12 * L0) + " " + num(2 * L0) + " 0 mol one 1 units box");
  EXPECT_LAMMPS_ERROR("Atom 37 has no family: no particle of its body lies within re = .* \\(body "
                      "2; .*a body of one particle cannot carry stress",
                      command("run 0"));

  open();
  load_plugin();
  setup();
  // the square's left column half a spacing from the block's right face
  command("create_atoms 0 single " + num(7.0 * L0) + " " + num(1.5 * L0) +
          " 0 mol sq 4711 rotate 0 0 0 1 units box");
  EXPECT_LAMMPS_ERROR("atom .* of body 2, just created \\(fix deposit, create_atoms\\), lies "
                      ".* from atom .* of body 1, within the contact distance .*: the new body "
                      "overlaps another",
                      command("run 0"));
}

// Molecule IDs on the ghosts: without them (fix property/atom mol without ghost yes) the families
// would stop at the periodic boundary.
TEST_F(MPSBodies, GhostsNeedMoleculeIDs)
{
  box(true, 1, "", "p m p");
  commands({"region all_sites block INF INF INF INF INF INF", "create_atoms 1 region all_sites",
            "set group all mol 7",
            "pair_style mps/elastoplastic tensor plane_strain bodies molecule",
            "pair_coeff 1 1 " + copper(), "pair_coeff 1 1 contact"});
  EXPECT_LAMMPS_ERROR("The ghost image of atom .* carries molecule ID .*, its owner 7: .*the "
                      "ghost atoms need their molecule IDs \\(fix property/atom mol ghost yes\\)",
                      command("run 0"));
}

// A stream of squares from fix deposit onto a block (the substrate, molecule 0): each gets its
// family as it appears, and a restart half-way continues the deposition to the bit (positions,
// families, plastic state, the deposit fix's random sequence).
TEST_F(MPSBodies, DepositionRestartContinues)
{
  const auto tmpl = square_template(3);
  const std::string restart = temp_path("deposition.restart");
  auto styles = [&]() {
    commands({"molecule sq " + tmpl,
              "pair_style mps/elastoplastic tensor plane_strain bodies molecule "
              "free_flight skip",
              "pair_coeff 1 1 " + copper(), "pair_coeff 1 1 contact adhesion 2e8 strain 0.01",
              "fix plast all mps/plastic", "fix nve all nve",
              "region ins block " + num(L0) + " " + num(22 * L0) + " " + num(6 * L0) + " " +
                  num(8 * L0) + " " + num(-0.5 * L0) + " " + num(0.5 * L0) + " units box",
              "fix stream all deposit 5 0 60 5113 region ins mol sq near " + num(2 * L0) +
                  " vy -600 -400 id next units box",
              "timestep " + num(0.15 * L0 / C_P), "compute pairs all pair mps/elastoplastic",
              "compute ep all reduce max f_plast[1]"});
  };
  box(true, 1, "ghost yes", "p m p");
  block("substrate", 0, 23, 0, 3, 1, 0);
  styles();
  commands({"run 300", "write_restart " + restart, "run 300"});
  const auto a = positions();
  const double plastic = evaluate("c_ep");
  EXPECT_EQ(a.size(), 24u * 4u + 5u * 9u);
  EXPECT_GT(plastic, 0.0) << "the squares struck the block";

  open();
  load_plugin();
  command("read_restart " + restart);
  commands({"fix mol all property/atom mol ghost yes", "neighbor " + num(0.3 * L0) + " bin",
            "comm_modify vel yes"});
  styles();
  command("run 300");
  EXPECT_EQ(max_abs_difference(a, positions()), 0.0);
  EXPECT_EQ(plastic, evaluate("c_ep"));
  remove_file(restart);
}
