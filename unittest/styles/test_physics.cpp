// Physics of pair_style mps/elastoplastic at run 0 and in short runs, for both formulations in
// 2D (plane strain, plane stress) and 3D.

#include "mps_fixture.h"

#include "fix.h"
#include "modify.h"

#include <cmath>

using namespace mpstest;

namespace {

struct Case {
  const char *form;
  const char *kin;
  int dim;
};

void PrintTo(const Case &c, std::ostream *os)
{
  *os << c.form << " " << c.kin;
}

std::string case_name(const ::testing::TestParamInfo<Case> &info)
{
  return std::string(info.param.form) + "_" + info.param.kin;
}

const Case all_cases[] = {{"tensor", "plane_strain", 2}, {"pairwise", "plane_strain", 2},
                          {"tensor", "plane_stress", 2}, {"pairwise", "plane_stress", 2},
                          {"tensor", "3d", 3},           {"pairwise", "3d", 3}};

class MPSPhysics : public MPSStyleTest, public ::testing::WithParamInterface<Case> {
 protected:
  void SetUp() override
  {
    MPSStyleTest::SetUp();
    load_plugin();
  }

  bool tensor() const { return std::string(GetParam().form) == "tensor"; }

  // The small block of the case: 12 x 8 (2D) or 6 x 6 x 6 (3D) spacings.
  void make_case_block()
  {
    if (GetParam().dim == 2)
      make_2d_block(12, 8);
    else
      make_3d_block(6, 6, 6);
  }

  void set_case_pair(const std::string &extra = "")
  {
    set_pair(std::string(GetParam().form) + " " + GetParam().kin + " " + extra);
  }

  // A small general deformation gradient (no symmetry, det != 1).
  Mat3 deformation() const
  {
    if (GetParam().dim == 2) return {Vec3{1.001, 4e-4, 0}, Vec3{-2e-4, 0.9993, 0}, Vec3{0, 0, 1}};
    return {Vec3{1.001, 4e-4, -3e-4}, Vec3{-2e-4, 0.9993, 5e-4}, Vec3{1e-4, -6e-4, 1.0008}};
  }
};

Vec3 cross(const Vec3 &a, const Vec3 &b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Net force and torque about the centroid, and the scales they are measured against.
struct Balance {
  double net_force, force_sum, torque, torque_sum;
};

Balance balance(const std::vector<Vec3> &x, const std::vector<Vec3> &f)
{
  Vec3 c{}, F{}, T{};
  for (const auto &p : x)
    for (int k = 0; k < 3; k++) c[k] += p[k] / x.size();
  Balance b{};
  for (size_t i = 0; i < x.size(); i++) {
    const Vec3 r{x[i][0] - c[0], x[i][1] - c[1], x[i][2] - c[2]};
    const Vec3 t = cross(r, f[i]);
    for (int k = 0; k < 3; k++) {
      F[k] += f[i][k];
      T[k] += t[k];
    }
    b.force_sum += norm(f[i]);
    b.torque_sum += norm(r) * norm(f[i]);
  }
  b.net_force = norm(F);
  b.torque = norm(T);
  return b;
}

} // namespace

INSTANTIATE_TEST_SUITE_P(Cases, MPSPhysics, ::testing::ValuesIn(all_cases), case_name);

namespace {
class MPSTensorPhysics : public MPSPhysics {};
class MPSPlanarPhysics : public MPSPhysics {};
const Case tensor_cases[] = {all_cases[0], all_cases[2], all_cases[4]};
const Case planar_cases[] = {all_cases[0], all_cases[1], all_cases[2], all_cases[3]};
} // namespace

INSTANTIATE_TEST_SUITE_P(Cases, MPSTensorPhysics, ::testing::ValuesIn(tensor_cases), case_name);
INSTANTIATE_TEST_SUITE_P(Cases, MPSPlanarPhysics, ::testing::ValuesIn(planar_cases), case_name);

// (a) The reference configuration is stress free.
TEST_P(MPSPhysics, ReferenceConfigurationIsForceFree)
{
  make_case_block();
  set_case_pair();
  command("run 0");
  const auto f = forces();
  ASSERT_EQ(f.size(), static_cast<size_t>(natoms()));
  EXPECT_GT(natoms(), 0);
  EXPECT_LT(max_norm(f), 1e-12 * force_scale());
  EXPECT_LE(std::fabs(evaluate("pe")), 1e-12 * energy_scale() * natoms());
}

// (b) A uniform affine deformation x -> G x: the corrected gradient is exact on every
// non-degenerate family, so F = G on every particle, the interior is in equilibrium and only the
// surface carries forces. The forces balance (momentum) and exert no torque (angular momentum).
TEST_P(MPSPhysics, AffineDeformation)
{
  const int dim = GetParam().dim;
  // the interior must be at least 2 re deep: the family of an interior particle and the
  // families of its partners are then complete
  const double re = dim == 2 ? 3.0 : 1.5;
  if (dim == 2)
    make_2d_block(20, 16);
  else
    make_3d_block(10, 10, 10);
  set_case_pair("re " + num(re));
  command("compute strain all mps/strain stress");
  command("compute pv all pressure NULL virial");
  command("thermo_style custom step pe c_pv[1]"); // tallies the virial at each run 0
  command("run 0");
  const auto x0 = positions();
  const auto inner = interior(x0, 2 * re * L0);
  ASSERT_GE(inner.size(), 8u);

  const Mat3 G = deformation();
  map_positions(G);
  command("run 0");
  const auto x = positions();
  const auto f = forces();
  std::vector<Vec3> mapped;
  for (const auto &p : x0) mapped.push_back(apply(G, p));
  ASSERT_LT(max_abs_difference(x, mapped), 1e-15) << "the atoms were not moved";

  const double fmax = max_norm(f);
  EXPECT_GT(fmax, 1e-5 * force_scale()) << "the surface carries no force";
  double finner = 0.0;
  for (int i : inner) finner = std::max(finner, norm(f[i]));
  EXPECT_LT(finner, 1e-8 * fmax) << inner.size() << " interior particles";

  const auto b = balance(x, f);
  EXPECT_LT(b.net_force, 1e-10 * b.force_sum);
  EXPECT_LT(b.torque, 1e-10 * b.torque_sum);

  // Green-Lagrange strain E = (G^T G - I)/2 on every particle: the least-squares gradient is
  // exact on any non-degenerate family, in both formulations
  const Mat3 C = multiply(transpose(G), G);
  auto E = [&](int a, int b) { return 0.5 * (C[a][b] - (a == b ? 1.0 : 0.0)); };
  const auto strain = peratom("strain");
  ASSERT_EQ(strain.size(), x.size());
  std::vector<double> expect;
  if (dim == 2)
    expect = {E(0, 0), E(1, 1), E(0, 1), E(0, 0) + E(1, 1)};
  else
    expect = {E(0, 0), E(1, 1), E(2, 2), E(0, 1), E(0, 2), E(1, 2), E(0, 0) + E(1, 1) + E(2, 2)};
  int bad = 0;
  for (size_t i = 0; i < strain.size(); i++)
    for (size_t c = 0; c < expect.size(); c++)
      if (!(std::fabs(strain[i][c] - expect[c]) < 1e-10)) {
        if (bad++ < 5)
          ADD_FAILURE() << "atom " << i + 1 << " strain column " << c + 1 << ": " << strain[i][c]
                        << ", expected " << expect[c];
      }
  EXPECT_EQ(bad, 0);

  // Cauchy stress. (1) Its volume-weighted sum is the body's pair virial, exactly (tensor: the
  // hourglass forces vanish on an affine field; pairwise: the virial is split half to each end
  // of a pair): sum_i J V_i sigma_i = -P_virial vol.
  const size_t first = dim == 2 ? 5 : 8;
  // J V_i with J = det G (both formulations: F = G on every particle)
  const double J = dim == 2 ? G[0][0] * G[1][1] - G[0][1] * G[1][0]
                            : G[0][0] * (G[1][1] * G[2][2] - G[1][2] * G[2][1]) -
                                  G[0][1] * (G[1][0] * G[2][2] - G[1][2] * G[2][0]) +
                                  G[0][2] * (G[1][0] * G[2][1] - G[1][1] * G[2][0]);
  const double Vi = std::pow(L0, dim);
  const int comps2[3] = {0, 1, 2}, comps3[6] = {0, 1, 2, 3, 4, 5};
  const int *comps = dim == 2 ? comps2 : comps3;
  const char *pcol2[3] = {"1", "2", "4"}, *pcol3[6] = {"1", "2", "3", "4", "5", "6"};
  for (int k = 0; k < (dim == 2 ? 3 : 6); k++) {
    double sum = 0.0, mag = 0.0;
    for (const auto &v : strain) {
      sum += J * Vi * v[first + comps[k]];
      mag += J * Vi * std::fabs(v[first + comps[k]]);
    }
    const double pv = evaluate(std::string("c_pv[") + (dim == 2 ? pcol2[k] : pcol3[k]) + "]*vol");
    EXPECT_NEAR(sum, -pv, 1e-9 * mag) << "stress component " << k + 1;
  }

  // (2) Against linear elasticity of eps = sym(G) - I (strains ~1e-3: nonlinear terms ~1e-3 of
  // the stress). tensor: every component on every particle. pairwise: the interior particles
  // (complete families) carry one uniform stress whose normal mean is K tr(eps); its
  // deviatoric part depends on the lattice's fourth moment, which a square or cubic lattice at a
  // small re does not have isotropic (doc/validation.md), so it is only printed.
  const auto lame = copper_lame(GetParam().kin);
  auto eps = [&](int a, int b) { return 0.5 * (G[a][b] + G[b][a]) - (a == b ? 1.0 : 0.0); };
  const double tr = eps(0, 0) + eps(1, 1) + eps(2, 2);
  auto sig = [&](int a, int b) {
    return 2.0 * lame.mu * eps(a, b) + (a == b ? lame.lambda * tr : 0.0);
  };
  const bool stress_free_z = std::string(GetParam().kin) == "plane_stress";
  std::vector<double> sexpect;
  if (dim == 2)
    sexpect = {sig(0, 0), sig(1, 1), sig(0, 1), stress_free_z ? 0.0 : lame.lambda * tr};
  else
    sexpect = {sig(0, 0), sig(1, 1), sig(2, 2), sig(0, 1), sig(0, 2), sig(1, 2)};
  double sscale = 0.0;
  for (double v : sexpect) sscale = std::max(sscale, std::fabs(v));
  std::vector<int> check = inner;
  if (tensor()) {
    check.clear();
    for (size_t i = 0; i < strain.size(); i++) check.push_back(static_cast<int>(i));
  }
  double worst = 0.0, spread = 0.0, mean_err = 0.0;
  // the mean of the dim normal stresses: in-plane in 2D, the pressure in 3D
  auto normal_mean = [&](const double *v) {
    double m = 0.0;
    for (int a = 0; a < dim; a++) m += v[a];
    return m / dim;
  };
  const double mean_expect = normal_mean(sexpect.data());
  for (int i : check) {
    for (size_t c = 0; c < sexpect.size(); c++) {
      worst = std::max(worst, std::fabs(strain[i][first + c] - sexpect[c]) / sscale);
      spread = std::max(spread, std::fabs(strain[i][first + c] - strain[check[0]][first + c]));
    }
    const double mean = normal_mean(&strain[i][first]);
    mean_err = std::max(mean_err, std::fabs(mean - mean_expect) / std::fabs(mean_expect));
  }
  std::cout << "[ stress   ] " << GetParam().form << " " << GetParam().kin << ": largest error "
            << worst << " of max |sigma|, normal mean " << mean_err << "\n";
  if (tensor()) {
    EXPECT_LT(worst, 3e-3);
  } else {
    EXPECT_LT(spread, 1e-9 * sscale) << "the interior stress is not uniform";
    EXPECT_LT(mean_err, 1e-2);
  }
}

// (b) A rigid rotation by 90 degrees about z: no strain, no force.
TEST_P(MPSPhysics, RigidRotationIsStressFree)
{
  make_case_block();
  set_case_pair();
  command("compute strain all mps/strain stress");
  command("run 0");
  const auto x0 = positions();
  command("displace_atoms all rotate 0 0 0 0 0 1 90 units box");
  command("run 0");
  const auto x = positions();
  // the block really turned: x' = -y, y' = x
  for (size_t i = 0; i < x.size(); i++)
    ASSERT_LT(std::fabs(x[i][0] + x0[i][1]) + std::fabs(x[i][1] - x0[i][0]), 1e-15);
  EXPECT_LT(max_norm(forces()), 1e-10 * force_scale());
  EXPECT_LT(std::fabs(evaluate("pe")), 1e-10 * energy_scale() * natoms());
  double emax = 0.0, smax = 0.0;
  const size_t nstrain = GetParam().dim == 2 ? 5 : 8;
  for (const auto &v : peratom("strain")) {
    for (size_t c = 0; c < nstrain; c++) emax = std::max(emax, std::fabs(v[c]));
    for (size_t c = nstrain; c < v.size(); c++) smax = std::max(smax, std::fabs(v[c]));
  }
  EXPECT_LT(emax, 1e-10);
  EXPECT_LT(smax, 1e-10 * E_CU);
}

// (d) The pair style scatters no force to ghosts: newton_pair must not change anything.
TEST_P(MPSPhysics, NewtonPairOnOffIdentical)
{
  std::vector<Vec3> f[2], x[2];
  for (int pass = 0; pass < 2; pass++) {
    open();
    load_plugin();
    command(pass == 0 ? "newton on" : "newton off");
    make_case_block();
    set_case_pair();
    commands({"velocity all create 2e19 4928459 loop geom", "fix nve all nve", "timestep 2e-8",
              "run 50"});
    f[pass] = forces();
    x[pass] = positions();
  }
  const double scale = max_norm(f[0]);
  EXPECT_GT(scale, 0.0);
  // no force is scattered to ghosts, so the sums are the same: bitwise identical
  EXPECT_EQ(max_abs_difference(f[0], f[1]), 0.0);
  EXPECT_EQ(max_abs_difference(x[0], x[1]), 0.0);
}

// The forces do not depend on the domain decomposition: the same run on two processor grids.
// (Trivial with one rank; with several it moves the subdomain boundaries.)
TEST_P(MPSPhysics, DecompositionIndependent)
{
  const int dim = GetParam().dim;
  const std::string P = std::to_string(nprocs());
  const std::vector<std::string> grids = {P + " 1 1", dim == 2 ? "1 " + P + " 1" : "1 1 " + P};
  std::vector<Vec3> x[2];
  for (int pass = 0; pass < 2; pass++) {
    open();
    load_plugin();
    command("processors " + grids[pass]);
    make_case_block();
    set_case_pair();
    // velocity create rescales to the temperature, a sum over ranks whose rounding depends on
    // the decomposition: set a pseudo-random field that is a function of the position instead
    commands({"variable vx atom 0.1*sin(12345.7*x+23456.1*y+34567.3*z)",
              "variable vy atom 0.1*sin(23456.9*x+34567.3*y+12345.1*z)",
              "variable vz atom 0.1*sin(34567.1*x+12345.3*y+23456.7*z)",
              dim == 2 ? "velocity all set v_vx v_vy NULL" : "velocity all set v_vx v_vy v_vz",
              "fix nve all nve", "timestep 2e-8", "neighbor 1e-4 bin",
              "neigh_modify every 5 delay 0 check no", "run 60"});
    x[pass] = positions();
  }
  EXPECT_EQ(max_abs_difference(x[0], x[1]), 0.0);
}

// (c) The energy of a small uniaxial strain eps_xx = eps is the linear-elastic
// (lambda + 2 mu) eps^2 / 2 per unit volume (plane strain and 3D: the 3D lambda; plane stress:
// lambda* of the plane-stress law). The tensor formulation's F is exact for an affine field on
// every family, so every particle, not just the interior ones, has that energy. (The pairwise
// energy depends on the fourth moments of the lattice, which are not isotropic.)
TEST_P(MPSTensorPhysics, UniaxialStrainEnergyDensity)
{
  const int dim = GetParam().dim;
  if (dim == 2)
    make_2d_block(24, 16);
  else
    make_3d_block(10, 10, 10);
  set_case_pair();
  command("compute pe all pe/atom");
  command("run 0");
  const auto x0 = positions();
  const double eps = 1e-4;
  map_positions({Vec3{1 + eps, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}});
  command("run 0");

  const Lame c = copper_lame(GetParam().kin);
  const double volume = std::pow(L0, dim);
  const double expect = 0.5 * (c.lambda + 2 * c.mu) * eps * eps * volume;
  const auto pe = peratom("pe");
  ASSERT_EQ(pe.size(), x0.size());
  const auto inner = interior(x0, 3.0 * L0);
  ASSERT_GE(inner.size(), 8u);
  for (int i : inner) EXPECT_NEAR(pe[i][0], expect, 1e-3 * expect) << "atom " << i + 1;
  double total = 0.0;
  for (const auto &e : pe) total += e[0];
  EXPECT_NEAR(total, expect * natoms(), 1e-3 * expect * natoms());
  EXPECT_NEAR(evaluate("pe"), total, 1e-9 * total);
}

// (e) Energy conservation of velocity Verlet, 500 steps at a hundredth of the stable time step
// estimate l0 / c_P. The energy error of forces that are the exact gradient of the energy is the
// integrator's O(dt^2) fluctuation: halving dt divides it by 4 (a force inconsistent with the
// energy would leave an error that does not scale so).
TEST_P(MPSPlanarPhysics, EnergyConservation)
{
  const Lame c = copper_lame(GetParam().kin);
  const double dt_estimate = L0 / std::sqrt((c.lambda + 2 * c.mu) / RHO_CU);
  const double fraction[2] = {0.02, 0.01};
  double error[2] = {0.0, 0.0};
  for (int pass = 0; pass < 2; pass++) {
    open();
    load_plugin();
    make_2d_block(12, 8);
    set_case_pair();
    const int nsteps = pass == 0 ? 250 : 500; // the same time span
    commands({"velocity all create 2e19 5812 loop geom", "fix nve all nve",
              "timestep " + num(fraction[pass] * dt_estimate), "compute epot all pe",
              "compute ekin all ke", "fix energy all vector 1 c_epot c_ekin",
              "run " + std::to_string(nsteps)});
    auto *history = lmp->modify->get_fix_by_id("energy");
    ASSERT_NE(history, nullptr);
    ASSERT_EQ(history->size_array_rows, nsteps + 1);
    const double e0 = history->compute_array(0, 0) + history->compute_array(0, 1);
    ASSERT_GT(e0, 0.0);
    double pe_max = 0.0;
    for (int n = 0; n <= nsteps; n++) {
      const double pe = history->compute_array(n, 0), ke = history->compute_array(n, 1);
      error[pass] = std::max(error[pass], std::fabs(pe + ke - e0) / e0);
      pe_max = std::max(pe_max, pe);
    }
    EXPECT_GT(pe_max, 0.05 * e0) << "the velocity field did not strain the block";
  }
  EXPECT_LT(error[1], 1e-4);
  EXPECT_GT(error[0] / error[1], 3.8);
  EXPECT_LT(error[0] / error[1], 4.2);
}

// Fracture: a particle whose family no longer spans the space once bonds broke is detached (all
// its bonds dropped at both ends) instead of stopping the run, and moves on without internal
// force; compute pair mps/elastoplastic [3] counts the detached particles.
class MPSFracture : public MPSStyleTest {
 protected:
  void SetUp() override
  {
    MPSStyleTest::SetUp();
    load_plugin();
  }
};

TEST_F(MPSFracture, TornOffRowDetaches)
{
  make_2d_block(9, 2); // 3 rows of 10
  set_pair("tensor plane_strain");
  commands(
      {"compute cp all pair mps/elastoplastic", "thermo_style custom step pe c_cp[3]", "run 0"});
  EXPECT_EQ(evaluate("c_cp[3]"), 0.0);
  // lift the top row beyond break * re: its family (one row) and nothing else degenerates
  commands({"region top block INF INF " + num(1.5 * L0) + " INF INF INF units box",
            "group top region top", "displace_atoms top move 0 " + num(5 * L0) + " 0 units box",
            "run 0"});
  EXPECT_EQ(evaluate("c_cp[3]"), 10.0);
  const auto f = forces();
  const auto x = positions();
  double ftop = 0.0, fbottom = 0.0;
  for (size_t i = 0; i < x.size(); i++)
    (x[i][1] > 1.5 * L0 ? ftop : fbottom) =
        std::max(x[i][1] > 1.5 * L0 ? ftop : fbottom, norm(f[i]));
  EXPECT_EQ(ftop, 0.0) << "a detached particle has no internal force";
  EXPECT_LT(fbottom, 1e-8 * force_scale()) << "the two rows left stay in equilibrium";
  // a second refresh finds nothing new to detach
  command("run 0");
  EXPECT_EQ(evaluate("c_cp[3]"), 10.0);
}

// fix mps/plastic failure: particles whose plastic strain reaches the failure strain detach.
TEST_F(MPSFracture, FailureStrainDetaches)
{
  make_2d_block(12, 8);
  set_pair("tensor plane_strain");
  commands({"fix plast all mps/plastic hardening curve failure 0.02",
            "compute cp all pair mps/elastoplastic", "compute ep all reduce max f_plast[1]",
            "thermo_style custom step pe c_cp[3] c_ep", "thermo 50",
            // the top rows slide over the bottom ones: plastic shear concentrates between them
            "region top block INF INF " + num(4.5 * L0) + " INF INF INF units box",
            "group top region top", "velocity top set 100 0 0 units box", "fix 1 all nve",
            "timestep 2e-8", "run 200"});
  EXPECT_GT(evaluate("c_ep"), 0.02);
  EXPECT_GT(evaluate("c_cp[3]"), 0.0);
  EXPECT_LT(evaluate("c_cp[3]"), static_cast<double>(natoms()));
  EXPECT_TRUE(std::isfinite(evaluate("pe")));
}

// Detached particles fly on freely: the run says so, once and then each time the run's count
// has doubled, naming the lowest detached atom and where it is; compute mps/strain partners is
// 0 for them (and the family size for the others), so a dynamic group can leave them out.
TEST_F(MPSFracture, DetachingWarnsAndPartnersFindsThem)
{
  const std::string log = temp_path("detach.log");
  open(log);
  load_plugin();
  make_2d_block(12, 8);
  set_pair("tensor plane_strain");
  commands({"fix plast all mps/plastic hardening curve failure 0.02",
            "compute cp all pair mps/elastoplastic", "compute fam all mps/strain vonmises partners",
            "variable attached atom c_fam[2]>0", "compute nattached all reduce sum v_attached",
            "group body dynamic all var attached every 10", "variable nbody equal count(body)",
            "compute pmin all reduce min c_fam[2]", "compute pmax all reduce max c_fam[2]",
            "thermo_style custom step c_cp[3] c_nattached", "thermo 50",
            "region top block INF INF " + num(4.5 * L0) + " INF INF INF units box",
            "group top region top", "velocity top set 100 0 0 units box", "fix 1 all nve",
            "timestep 2e-8", "run 200"});
  const double detached = evaluate("c_cp[3]");
  ASSERT_GT(detached, 0.0);
  EXPECT_EQ(evaluate("c_nattached"), natoms() - detached) << "partners 0 exactly for the detached";
  EXPECT_EQ(evaluate("v_nbody"), natoms() - detached) << "the dynamic group of attached ones";
  EXPECT_EQ(evaluate("c_pmin"), 0.0);
  EXPECT_GE(evaluate("c_pmax"), 8.0) << "re 3 l0 in 2D: at least 8 partners inside the block";
  // the detached particles deleted between runs (keeping the IDs): the run goes on
  commands({"variable free atom c_fam[2]==0", "group gone variable free",
            "delete_atoms group gone compress no", "run 50"});
  EXPECT_EQ(static_cast<double>(natoms()), evaluate("c_nattached"));
  close();
  const std::string text = read_text_file(log);
  remove_file(log);
  EXPECT_THAT(text, ::testing::ContainsRegex(
                        "WARNING: Step [0-9]+: [0-9]+ particles? detached from (its|their) body "
                        "\\([0-9]+ in this run; atom [0-9]+ at [-0-9.e]+ [-0-9.e]+ [-0-9.e]+\\): "
                        "reached the failure strain or lost (its|their) family"));
  // at most one warning per doubling of the count
  size_t n = 0;
  for (size_t at = text.find("detached from"); at != std::string::npos;
       at = text.find("detached from", at + 1))
    n++;
  EXPECT_GE(n, 1u);
  EXPECT_LE(n, static_cast<size_t>(std::log2(detached)) + 1);
}

// Families are kept by atom ID: deleting particles with delete_atoms's default 'compress yes'
// renumbers the rest, and every family would silently point at other particles. The next
// refresh finds partners beyond re in the reference configuration and stops.
TEST_F(MPSFracture, RenumberedIDsStopTheRun)
{
  make_2d_block(12, 8);
  set_pair("tensor plane_strain");
  commands(
      {"fix 1 all nve", "timestep 2e-8", "run 10",
       "region corner block INF " + num(0.5 * L0) + " INF " + num(0.5 * L0) + " INF INF units box",
       "delete_atoms region corner"});
  EXPECT_LAMMPS_ERROR(
      "Atom [0-9]+'s family partner [0-9]+ lies [0-9.]+ re from it in the reference "
      "configuration, where every partner lies within re: the atom IDs changed "
      "after the families were built",
      command("run 10"));
}

// An updated reference (keyword update) repeats pass 1 on the step that moves it: the energy of
// that evaluation is tallied once, the same as without the update, and the stresses are
// unchanged by the move. A homogeneous 1 % stretch is beyond update 0.005, so the run 0 after it
// moves the reference (compute pair mps/elastoplastic [4] counts the updates).
class MPSReferenceUpdate : public MPSFracture {};

TEST_F(MPSReferenceUpdate, EnergyIsTalliedOnce)
{
  double pe[2], update_count[2];
  std::vector<Vec3> f[2];
  for (int pass = 0; pass < 2; pass++) {
    open();
    load_plugin();
    make_2d_block(12, 8);
    set_pair(pass == 0 ? "tensor plane_strain" : "tensor plane_strain update 0.005");
    commands(
        {"compute cp all pair mps/elastoplastic", "thermo_style custom step pe c_cp[4]", "run 0"});
    map_positions({Vec3{1.01, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}});
    command("run 0");
    pe[pass] = evaluate("pe");
    update_count[pass] = evaluate("c_cp[4]");
    f[pass] = forces();
  }
  EXPECT_EQ(update_count[0], 0.0);
  EXPECT_EQ(update_count[1], 1.0);
  ASSERT_GT(pe[0], 0.0);
  EXPECT_NEAR(pe[1], pe[0], 1e-9 * pe[0]);
  EXPECT_LT(max_abs_difference(f[1], f[0]), 1e-9 * max_norm(f[0]));
}

// An update makes the current configuration the hourglass penalty's rest state: the penalty's
// energy over the replaced families leaves the potential energy and is handed to fix
// mps/plastic as dissipated work (compute pair [7] counts it). A block stretched by 1e-4 with
// one interior particle moved by 2e-4 l0 (elastic; non-affine, so the penalty holds
// energy) is evaluated with and without an update: the potential energy falls by the released
// energy and the plastic work rises by it (without the release, the plastic work stayed at 0
// and the energy was lost).
TEST_F(MPSReferenceUpdate, HourglassEnergyOfTheOldReferenceBecomesPlasticWork)
{
  double pe[2], work[2], released[2], updates[2];
  for (int pass = 0; pass < 2; pass++) {
    open();
    load_plugin();
    make_2d_block(12, 8);
    set_pair(pass == 0 ? "tensor plane_strain" : "tensor plane_strain update 5e-5");
    commands({"fix plast all mps/plastic", "compute cp all pair mps/elastoplastic",
              "thermo_style custom step pe f_plast c_cp[4] c_cp[7]", "run 0"});
    map_positions({Vec3{1.0001, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}});
    commands({"group one id 46",
              "displace_atoms one move " + num(2e-4 * L0) + " " + num(1e-4 * L0) + " 0 units box",
              "run 0"});
    pe[pass] = evaluate("pe");
    work[pass] = evaluate("f_plast");
    released[pass] = evaluate("c_cp[7]");
    updates[pass] = evaluate("c_cp[4]");
  }
  EXPECT_EQ(updates[0], 0.0);
  EXPECT_EQ(updates[1], 1.0);
  EXPECT_EQ(released[0], 0.0);
  EXPECT_EQ(work[0], 0.0); // elastic
  ASSERT_GT(released[1], 1e-3 * pe[0]);
  EXPECT_NEAR(pe[0] - pe[1], released[1], 1e-6 * released[1]);
  EXPECT_NEAR(work[1] - work[0], released[1], 1e-9 * released[1]);
}

// The reach the families grew to is kept in the restart file: a block stretched twice along
// 22.5 degrees has its reference moved (the reach grows from 1.5 to 3.25 re, applied at the
// setup of the next run), then runs with violent thermal velocities (about 1 km/s) that update
// the reference at |F - I| > 0.01 in the 200 steps. The run continued from a restart file
// written after the growth is bitwise the uninterrupted one, and its setup shows the grown ghost
// cutoff; with the reach forgotten at the restart (tried) the positions differ by 1.6e-8 m: the
// families of the next update are cut at the initial 2.25 l0, while the stretched ones reach
// 3 l0.
TEST_F(MPSReferenceUpdate, GrownReachSurvivesARestart)
{
  const double c = std::cos(std::acos(-1.0) / 8), s = std::sin(std::acos(-1.0) / 8);
  const double a = 2.0, b = 0.5;
  const std::string restart = temp_path("reach.restart"), log = temp_path("reach_restart.log");
  auto styles = [&]() {
    set_pair("tensor plane_strain update 0.01");
    commands({"fix nve all nve", "compute cp all pair mps/elastoplastic",
              "thermo_style custom step pe c_cp[4]", "timestep 5e-11"});
  };
  open();
  load_plugin();
  make_2d_block(12, 8);
  styles();
  command("run 0");
  map_positions({Vec3{a * c * c + b * s * s, (a - b) * c * s, 0},
                 Vec3{(a - b) * c * s, a * s * s + b * c * c, 0}, Vec3{0, 0, 1}});
  commands({"run 0", "run 0", "velocity all create 1e27 31337 loop geom",
            "write_restart " + restart, "run 200"});
  const auto x = positions();
  const double updates = evaluate("c_cp[4]");
  EXPECT_GT(updates, 1.0);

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
  // reach 1.25 x 2 x 1.01 x 1.5 l0 = 3.79 l0 and the skin 1 l0 (before: 1.5 x 1.5 l0 + 1 l0)
  EXPECT_THAT(text, ::testing::HasSubstr("ghost atom cutoff = 0.0047875"));
}

// The reference moves to a block stretched along 22.5 degrees (between the lattice directions,
// so the nearest neighbours are stretched less and stay bonded): beyond break * re / l0 = 2.25
// (the defaults, the reach before it has grown) the rebuilt families cannot reach the nearest
// initial neighbours along the stretch, and the style says so, naming the stretch and the
// reach; at 2.0 it says nothing. Either way the reach then grows with the stretch, and the log
// says so.
TEST_F(MPSReferenceUpdate, StretchBeyondTheFamiliesReachWarns)
{
  const double c = std::cos(std::acos(-1.0) / 8), s = std::sin(std::acos(-1.0) / 8);
  for (const double stretch : {2.0, 2.35}) {
    const std::string log = temp_path("reach.log");
    open(log);
    load_plugin();
    make_2d_block(12, 8);
    set_pair("tensor plane_strain update 0.3");
    command("run 0");
    // F = R diag(stretch, 1/stretch) R^T, R the rotation by 22.5 degrees
    const double a = stretch, b = 1.0 / stretch;
    map_positions({Vec3{a * c * c + b * s * s, (a - b) * c * s, 0},
                   Vec3{(a - b) * c * s, a * s * s + b * c * c, 0}, Vec3{0, 0, 1}});
    try {
      command("run 0"); // the families left may not span the plane: any outcome but a crash
    } catch (LAMMPS_NS::LAMMPSException &) {
    }
    close();
    const std::string text = read_text_file(log);
    remove_file(log);
    const std::string warning = " times along one direction since the start, beyond the reach "
                                "of its updated family, 2\\.25 l0";
    if (stretch > 2.25)
      EXPECT_THAT(text, ::testing::ContainsRegex(
                            "WARNING: Step 0: atom [0-9]+ is stretched 2\\.35" + warning));
    else
      EXPECT_THAT(text, ::testing::Not(::testing::ContainsRegex(warning)));
    EXPECT_THAT(text, ::testing::ContainsRegex("the largest stretch since the start is 2(\\.35)?"
                                               ": the families' reach grows from 1\\.5 to"));
  }
}
