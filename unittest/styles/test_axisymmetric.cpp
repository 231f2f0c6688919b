// The axisymmetric kinematics (pair_style mps/elastoplastic tensor axisymmetric): a section of a
// solid of revolution, x = r >= 0 and y the axis, each particle a ring of mass rho 2 pi R l0^2,
// with the mirror images of the particles near the axis as partners. Patch tests exact in the
// interior and at the axis, the regularity there, the thick-walled cylinder of Lame, the energy
// of a vibrating ring, radial conduction against the Bessel solution, contact per ring, the
// deck errors, and the same bits on any number of ranks and across a restart.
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

constexpr double PI = 3.14159265358979323846;

class MPSAxisymmetric : public MPSStyleTest {
 protected:
  // rings at x = (inner + i + 1/2) L0, y = j L0 (i < nr, j < nz) of type 1, in a box from the
  // axis to (inner + nr + extra) L0; IDs in lattice order; masses rho 2 pi x L0^2
  std::string cylinder_data(int nr, int nz, int inner = 0, int extra = 1)
  {
    std::string text = "LAMMPS data file: axisymmetric rings\n\n" + std::to_string(nr * nz) +
                       " atoms\n" + std::to_string(ntypes) + " atom types\n\n0 " +
                       num((inner + nr + extra) * L0) + " xlo xhi\n0 " + num(nz * L0) +
                       " ylo yhi\n" + num(-0.5 * L0) + " " + num(0.5 * L0) +
                       " zlo zhi\n\nMasses\n\n";
    for (int t = 1; t <= ntypes; t++) text += std::to_string(t) + " 1.0\n";
    text += "\nAtoms # atomic\n\n";
    int id = 0;
    for (int j = 0; j < nz; j++)
      for (int i = 0; i < nr; i++)
        text +=
            std::to_string(++id) + " 1 " + num((inner + i + 0.5) * L0) + " " + num(j * L0) + " 0\n";
    const std::string path = temp_path("rings.data");
    write_text_file(path, text);
    return path;
  }
  void read_cylinder(const std::string &data, const std::string &boundary = "f p p")
  {
    commands({"units si", "dimension 2", "boundary " + boundary, "atom_style atomic",
              "atom_modify map array", "read_data " + data,
              "fix rm all property/atom rmass ghost yes",
              "variable ring atom 2*PI*x*" + num(RHO_CU) + "*" + num(L0 * L0),
              "set group all mass v_ring", "neighbor " + num(0.3 * L0) + " bin"});
  }
  void make_cylinder(int nr, int nz, int inner = 0, const std::string &boundary = "f p p")
  {
    const std::string data = cylinder_data(nr, nz, inner);
    read_cylinder(data, boundary);
    remove_file(data);
  }
  // Lame constants of copper in 3D
  double lambda() const { return copper_lame("3d").lambda; }
  double mu() const { return copper_lame("3d").mu; }
};

} // namespace

// u_r = a r, u_z = b z (the cylinder stretched, z periodic) is a uniform state: every ring's F is
// exact, F_rr = F_tt at the axis (regularity), the stress is uniform with sigma_rr = sigma_tt,
// and no ring but those of the free outer surface feels a force, in the interior and at the
// axis, where the rings take the mirror images of their neighbours as partners.
TEST_F(MPSAxisymmetric, PatchTestExactInTheInteriorAndAtTheAxis)
{
  const double a = 0.01, b = 0.005;
  load_plugin();
  make_cylinder(10, 8);
  set_pair("tensor axisymmetric");
  commands({"compute s all mps/strain strain hoop stress partners", "run 0",
            "change_box all y scale " + num(1 + b) + " remap units box",
            "variable ux atom " + num(a) + "*x", "displace_atoms all move v_ux 0 0 units box",
            "run 0"});
  const auto f = forces();
  const auto s = peratom("s");
  const auto x = positions();
  // columns: exx eyy exy ett stt sxx syy sxy szz partners
  const double ea = a + 0.5 * a * a, eb = b + 0.5 * b * b;
  const double hoop_scale = 2.0 * PI * L0 * L0 * s[0][5]; // 2 pi A sigma_rr
  for (size_t n = 0; n < x.size(); n++) {
    const double R = x[n][0] / (1 + a);
    EXPECT_NEAR(s[n][0], ea, 1e-12) << "E_rr of atom " << n + 1;
    EXPECT_NEAR(s[n][1], eb, 1e-12);
    EXPECT_NEAR(s[n][2], 0.0, 1e-12);
    EXPECT_NEAR(s[n][3], ea, 1e-12) << "E_tt of atom " << n + 1;
    EXPECT_NEAR(s[n][4], s[0][4], 1e-9 * s[0][4]);
    EXPECT_NEAR(s[n][5], s[n][4], 1e-9 * s[0][4]) << "sigma_rr = sigma_tt";
    EXPECT_NEAR(s[n][7], 0.0, 1e-9 * s[0][4]);
    if (R < 7.9 * L0) {
      EXPECT_LT(norm(f[n]), 1e-9 * hoop_scale) << "atom " << n + 1 << " at R/L0 = " << R / L0;
    }
  }
  // the axis rings: 5 partners of their own (1.5 l0 family) and 3 mirror images
  EXPECT_EQ(s[0][9], 8.0);
  EXPECT_EQ(s[1][9], 8.0); // the second: 8 partners of its own, its image 3 l0 away
}

// The thick-walled cylinder of Lame under internal pressure p, in plane strain (y periodic):
// u_r = p R1^2 / (E (R2^2 - R1^2)) (1 + nu) ((1 - 2 nu) r + R2^2 / r). The pressure pushes the
// rings of the inner surface (p 2 pi R1 l0 each), damping finds the static state. At R1 = 10 l0,
// R2 = 30 l0 the radial displacement is 2.0 % below it across the wall (1.1 % at half the
// spacing: the surfaces' positions, first order in l0 / R1); a hoop term of the wrong size or
// sign is off by far more.
TEST_F(MPSAxisymmetric, LameCylinderUnderInternalPressure)
{
  const int inner = 10, nr = 20;
  const double p = 50e6, R1 = inner * L0, R2 = (inner + nr) * L0;
  load_plugin();
  make_cylinder(nr, 4, inner);
  set_pair("tensor axisymmetric");
  commands({"region inl block INF " + num((inner + 1) * L0) + " INF INF INF INF units box",
            "group inl region inl", "variable fp atom " + num(p * 2 * PI * R1 * L0),
            "fix push inl addforce v_fp 0 0", "fix nve all nve",
            "fix damp all langevin 0 0 2e-5 12345", "timestep " + num(0.1 * L0 / 4615.3),
            "compute u all displace/atom", "run 14000"});
  const auto x = positions();
  const auto u = peratom("u");
  const double E = E_CU, nu = NU_CU;
  double worst = 0.0;
  for (size_t n = 0; n < x.size(); n++) {
    const double r = x[n][0] - u[n][0];
    const double lame =
        p * R1 * R1 / (E * (R2 * R2 - R1 * R1)) * (1 + nu) * ((1 - 2 * nu) * r + R2 * R2 / r);
    worst = std::max(worst, std::fabs(u[n][0] / lame - 1.0));
    if (r > R1 + 2 * L0) { // away from the loaded surface
      EXPECT_NEAR(u[n][0] / lame, 0.98, 0.006) << "r / l0 = " << r / L0;
    }
  }
  EXPECT_LT(worst, 0.035);
}

// A ring (R = 10-20 l0, y periodic) breathing at 5 m/s, elastic, over 10 periods: the forces
// are the exact gradient of the energy away from the axis, so the total energy only oscillates
// with the step (velocity Verlet): within 1.1e-5 of its start here (bound 5e-5). A uniform
// radial velocity is no rigid motion: the ring is computed, not asleep in free flight.
TEST_F(MPSAxisymmetric, RingVibrationConservesEnergy)
{
  load_plugin();
  make_cylinder(10, 4, 10);
  set_pair("tensor axisymmetric");
  const double c = 4615.3, T = 2 * PI * 15 * L0 / 3720.1; // the breathing period 2 pi R / c_bar
  const double dt = 0.1 * L0 / c;
  commands({"variable vr atom 5.0", "velocity all set v_vr 0 0", "fix nve all nve",
            "timestep " + num(dt), "compute ke all ke", "variable e equal c_ke+pe",
            "compute cp all pair mps/elastoplastic", "thermo_style custom step pe v_e c_cp[5]",
            "run 0"});
  EXPECT_EQ(evaluate("c_cp[5]"), 0.0) << "no body asleep";
  const double e0 = evaluate("v_e");
  double worst = 0.0;
  const int chunk = static_cast<int>(T / dt / 4);
  for (int k = 0; k < 40; k++) {
    command("run " + std::to_string(chunk));
    worst = std::max(worst, std::fabs(evaluate("v_e") / e0 - 1.0));
  }
  EXPECT_GT(evaluate("pe"), 0.1 * e0);
  EXPECT_LT(worst, 5e-5);
}

// Radial conduction in a cylinder held at T0 at its outer ring r = R:
// T = T0 + dT J0(alpha r) exp(-kappa alpha^2 t), alpha R = 2.4048 (the first zero of J0). The
// rings conduct with their ring volumes (the conservative form of laplacian T + T_r / r); at
// t = 1 / (kappa alpha^2) every ring is within 0.5 K of it, dT = 100 K (measured: the axis 0.95 %
// below dT J0 / e, 0.35 K).
TEST_F(MPSAxisymmetric, RadialConductionFollowsTheBesselSolution)
{
  const int nr = 20;
  const double R = (nr - 0.5) * L0, alpha = 2.404825557695773 / R;
  const double k = 385.0, rho_c = RHO_CU * 383.0; // potentials/copper.mps
  const double tau = rho_c / (k * alpha * alpha);
  load_plugin();
  make_cylinder(nr, 2);
  set_pair("tensor axisymmetric");
  // J0(z) by its series in u = (z/2)^2, nested (error below 1e-9 for z <= 2.41)
  const std::string u = "((" + num(alpha) + "*x/2)^2)";
  std::string j0 = "1";
  for (int n = 8; n >= 1; n--) j0 = "(1-" + u + "/" + std::to_string(n * n) + "*" + j0 + ")";
  commands({"variable T0 atom 300+100*" + j0, "fix plast all mps/plastic temperature v_T0",
            "region held block " + num((nr - 1) * L0) + " INF INF INF INF INF units box",
            "group held region held", "group inside subtract all held", "fix heat inside mps/heat",
            "compute s all mps/strain strain plastic", "timestep " + num(tau / 400), "run 400"});
  const auto T = peratom("s"); // exx eyy exy eps_p T
  const auto x = positions();
  for (size_t n = 0; n < x.size(); n++) {
    const double z = alpha * x[n][0];
    double series = 1.0, term = 1.0;
    for (int m = 1; m < 12; m++) series += (term *= -(z * z / 4) / (m * m));
    const double expect = 100.0 * series * std::exp(-1.0);
    EXPECT_NEAR(T[n][4] - 300.0, expect, 0.5) << "r / l0 = " << x[n][0] / L0;
  }
}

// A solid cylinder (the axis inside) breathing: at the axis the mirror images carry the signed
// radial weight that keeps the patch test exact there, and that part of the force is not the
// gradient of the energy. The energy error over 10 periods: 0.91 % at 10 rings, 0.29 % at 20
// (doc/theory.md 4.2); it falls with the spacing.
TEST_F(MPSAxisymmetric, SolidCylinderEnergyErrorFallsWithResolution)
{
  double err[2];
  for (int k = 0; k < 2; k++) {
    const int nr = k == 0 ? 10 : 20;
    open();
    load_plugin();
    make_cylinder(nr, 4);
    set_pair("tensor axisymmetric");
    const double dt = 0.1 * L0 / 4615.3, T = 2 * PI * nr * L0 / (1.84 * 4615.3);
    commands({"variable vr atom 5.0*x/" + num(nr * L0), "velocity all set v_vr 0 0",
              "fix nve all nve", "timestep " + num(dt), "compute ke all ke",
              "variable e equal c_ke+pe", "thermo_style custom step pe v_e", "run 0"});
    const double e0 = evaluate("v_e");
    err[k] = 0.0;
    const int chunk = static_cast<int>(T / dt / 4);
    for (int n = 0; n < 40; n++) {
      command("run " + std::to_string(chunk));
      err[k] = std::max(err[k], std::fabs(evaluate("v_e") / e0 - 1.0));
    }
  }
  EXPECT_LT(err[0], 0.012);
  EXPECT_LT(err[1], 0.004);
  EXPECT_LT(err[1], 0.5 * err[0]);
}

// Two rings touching, pressed 0.2 l0 into each other along the axis: the contact of a section is
// a force per ring, 2 pi rbar times the planar one (and the energy too), plus the radial
// -pi e of the circle's length. Here each pair lies along y, so rbar = x: the axisymmetric force
// is 2 pi x times that of plane strain, and the radial part is -pi e of the pair.
TEST_F(MPSAxisymmetric, ContactIsAForcePerRing)
{
  ntypes = 2;
  std::vector<Vec3> f[2];
  for (int k = 0; k < 2; k++) {
    open();
    load_plugin();
    const std::string data = cylinder_data(4, 6, 2);
    if (k == 0)
      read_cylinder(data, "f f p");
    else
      commands({"units si", "dimension 2", "boundary f f p", "atom_style atomic",
                "atom_modify map array", "read_data " + data, "mass * " + num(RHO_CU * L0 * L0),
                "neighbor " + num(0.3 * L0) + " bin"});
    remove_file(data);
    commands({"region top block INF INF " + num(2.5 * L0) + " INF INF INF units box",
              "set region top type 2", "group top type 2",
              "displace_atoms top move 0 " + num(-0.2 * L0) + " 0 units box",
              std::string("pair_style mps/elastoplastic tensor ") +
                  (k == 0 ? "axisymmetric" : "plane_strain"),
              "pair_coeff 1 1 " + copper() + " body 1", "pair_coeff 2 2 " + copper() + " body 2",
              "pair_coeff 1 2 contact", "run 0"});
    f[k] = forces();
  }
  const auto x = positions();                    // the plane-strain instance: same positions
  const double dc = L0, r = 0.8 * L0, kn = E_CU; // stiffness 1: E* l0^0, E* = E
  const double e = kn * dc * (dc * std::log(dc / r) - (dc - r));
  for (int n = 8; n < 12; n++) {                 // the lower body's top row, below the interface
    ASSERT_LT(f[1][n][1], -0.1 * kn * 0.2 * L0); // pushed down by the upper body
    EXPECT_NEAR(f[0][n][1], 2 * PI * x[n][0] * f[1][n][1], 1e-9 * std::fabs(f[0][n][1]));
    EXPECT_NEAR(f[0][n][0], -PI * e, 1e-9 * PI * e);
  }
}

TEST_F(MPSAxisymmetric, DeckErrors)
{
  load_plugin();
  commands({"units si", "dimension 2", "boundary p p p", "atom_style atomic",
            "atom_modify map array", "region b block -5e-3 5e-3 0 5e-3 -5e-4 5e-4 units box",
            "create_box 1 b", "create_atoms 1 single 1e-3 1e-3 0 units box", "mass 1 1"});
  set_pair("tensor axisymmetric");
  EXPECT_LAMMPS_ERROR("axisymmetric: x is the radius, it cannot be periodic", command("run 0"));
  command("change_box all boundary f p p");
  EXPECT_LAMMPS_ERROR("axisymmetric: the axis is x = 0, so the box must start there \\(its lower "
                      "x bound is -0.005",
                      command("run 0"));
  command("change_box all x final 0 5e-3 units box");
  EXPECT_LAMMPS_ERROR("axisymmetric needs per-atom masses", command("run 0"));
  EXPECT_LAMMPS_ERROR("pairwise does not support axisymmetric",
                      command("pair_style mps/elastoplastic pairwise axisymmetric"));

  open();
  load_plugin();
  make_cylinder(4, 4);
  commands({"create_atoms 1 single 0 1e-3 0 units box", "set atom 17 mass 1e-6"});
  set_pair("tensor axisymmetric");
  EXPECT_LAMMPS_ERROR("atom 17 lies at x = 0, on or across the axis", command("run 0"));

  open();
  load_plugin();
  make_3d_block(3, 3, 3);
  set_pair("tensor axisymmetric");
  EXPECT_LAMMPS_ERROR("axisymmetric does not match dimension 3: use 3d", command("run 0"));

  open();
  load_plugin();
  make_2d_block(4, 4);
  set_pair("tensor plane_strain");
  command("compute s all mps/strain hoop");
  EXPECT_LAMMPS_ERROR("compute mps/strain keyword 'hoop' needs pair_style mps/elastoplastic "
                      "tensor axisymmetric",
                      command("run 0"));
}

namespace {
// a cylinder of 6 x 6 rings (type 2) at 200 m/s onto a substrate of 12 x 8 rings (type 1):
// Johnson-Cook copper with heating and conduction, contact with adhesion, the updated
// reference, fix mps/dt
std::vector<std::string> impact_deck(const std::string &data, const std::string &copper)
{
  return {"units si",
          "dimension 2",
          "boundary f s p",
          "atom_style atomic",
          "atom_modify map array",
          "read_data " + data,
          "fix rm all property/atom rmass ghost yes",
          "variable ring atom 2*PI*x*" + num(RHO_CU) + "*" + num(L0 * L0),
          "set group all mass v_ring",
          "neighbor " + num(0.3 * L0) + " bin",
          "region top block INF INF " + num(7.5 * L0) + " INF INF INF units box",
          "set region top type 2",
          "group top type 2",
          "region right block " + num(6 * L0) + " INF INF INF INF INF units box",
          "group right region right",
          "group strike intersect top right",
          "delete_atoms group strike compress no",
          "displace_atoms top move 0 " + num(0.2 * L0) + " 0 units box",
          "velocity top set 0 -200 0",
          "pair_style mps/elastoplastic tensor axisymmetric update 0.3",
          "pair_coeff 1 1 " + copper + " body 1",
          "pair_coeff 2 2 " + copper + " body 2",
          "pair_coeff 1 2 contact adhesion tensile strain 0.05",
          "fix plast all mps/plastic",
          "fix heat all mps/heat contact 1e8",
          "fix nve all nve",
          "fix dt all mps/dt 0.5"};
}
} // namespace

// The same bits on all ranks as on one (under mpirun: styles.mpi.np2/np4.MPSAxisymmetric), with
// mirror images, contact, heat, the plastic state and the updated reference in play.
TEST_F(MPSAxisymmetric, ImpactOnAnyNumberOfRanks)
{
  ntypes = 2;
  const std::string data = cylinder_data(12, 14);
  std::vector<Vec3> x[2];
  double plastic[2];
  for (int k = 0; k < 2; k++) {
    if (k == 0)
      open();
    else
      open_on(MPI_COMM_SELF);
    load_plugin();
    commands(impact_deck(data, copper()));
    commands(
        {"compute cp all pair mps/elastoplastic", "thermo_style custom step c_cp[4]", "run 300"});
    x[k] = positions();
    plastic[k] = evaluate("f_plast");
    EXPECT_GT(evaluate("c_cp[4]"), 0.0) << "the reference moved";
  }
  close();
  EXPECT_GT(plastic[0], 0.0);
  EXPECT_EQ(plastic[0], plastic[1]);
  EXPECT_EQ(max_abs_difference(x[0], x[1]), 0.0);
}

TEST_F(MPSAxisymmetric, RestartContinuesToTheBit)
{
  ntypes = 2;
  const std::string data = cylinder_data(12, 14), restart = temp_path("axi.restart");
  load_plugin();
  commands(impact_deck(data, copper()));
  commands(
      {"compute cp all pair mps/elastoplastic", "thermo_style custom step c_cp[4]", "run 250"});
  ASSERT_GT(evaluate("c_cp[4]"), 0.0) << "the reference moved before the restart file";
  commands({"write_restart " + restart, "run 0"});
  const auto f0 = forces();
  const double dt0 = evaluate("dt"), work0 = evaluate("f_plast");
  command("run 150");
  const auto x = positions();
  open();
  load_plugin();
  commands({"read_restart " + restart, "fix rm all property/atom rmass ghost yes",
            "neighbor " + num(0.3 * L0) + " bin",
            "pair_style mps/elastoplastic tensor axisymmetric update 0.3",
            "pair_coeff 1 1 " + copper() + " body 1", "pair_coeff 2 2 " + copper() + " body 2",
            "pair_coeff 1 2 contact adhesion tensile strain 0.05", "fix plast all mps/plastic",
            "fix heat all mps/heat contact 1e8", "fix nve all nve", "fix dt all mps/dt 0.5",
            "run 0"});
  EXPECT_EQ(max_abs_difference(f0, forces()), 0.0) << "forces at the restart";
  EXPECT_EQ(dt0, evaluate("dt"));
  EXPECT_EQ(work0, evaluate("f_plast"));
  command("run 150");
  EXPECT_EQ(max_abs_difference(x, positions()), 0.0);
  remove_file(restart);
}

// The spacing of a ring is that of its section at the initial radius: a run that follows
// reference updates (which move the reference radius) reports the same spacing, and re with it.
TEST_F(MPSAxisymmetric, SpacingStaysThatOfTheInitialSection)
{
  ntypes = 2;
  const std::string data = cylinder_data(12, 14), log = temp_path("spacing.log");
  open(log);
  load_plugin();
  commands(impact_deck(data, copper()));
  commands(
      {"compute cp all pair mps/elastoplastic", "thermo_style custom step c_cp[4]", "run 300"});
  ASSERT_GT(evaluate("c_cp[4]"), 0.0);
  command("run 0");
  close();
  const std::string text = read_text_file(log);
  remove_file(log);
  const std::string key = "material Cu_OFHC: l0 ";
  std::vector<std::string> seen;
  for (auto at = text.find(key); at != std::string::npos; at = text.find(key, at + 1))
    seen.push_back(text.substr(at + key.size(), 12));
  ASSERT_EQ(seen.size(), 4u); // two types, two runs
  EXPECT_EQ(seen[2], seen[0]);
  EXPECT_EQ(seen[3], seen[1]);
}
