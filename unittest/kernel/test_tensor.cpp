// The tensor (corrected MPS, total Lagrangian) formulation of tensor.h on small jittered
// clusters: the pair force
//   f_i = sum_j w_ij [ (B_i + B_j) X_ij + (k_i + k_j) x_ij ],  B_i = V_i P_i A_i - k_i F_i,
// must be minus the gradient of
//   E(x) = sum_i V_i W(F_i) + sum_i k_i/2 sum_j w_ij |x_ij - F_i X_ij|^2,
// checked by central finite differences, for the stress and the hourglass parts separately (so a
// failure names the term that is off) and together. Also: the hourglass energy identity, linear
// and angular momentum, and the affine (patch) test.
#include "lattice.h"

#include "kernel/material/elastic.h"
#include "kernel/material/hyperelastic.h"
#include "operators.h"
#include "kernel/discretisation/tensor.h"

#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <type_traits>

using namespace mps_test;

namespace {

const double l0 = 1e-3;
const double alpha = 0.5; // hourglass / shear stiffness ratio

enum class Law { plane_strain, plane_stress, three_d };
enum class Part { stress, hourglass, total };

const char *part_name(Part p)
{
  return p == Part::stress ? "stress" : p == Part::hourglass ? "hourglass" : "total";
}

mps::Kinematics kinematics(Law law)
{
  return law == Law::plane_strain   ? mps::Kinematics::plane_strain
         : law == Law::plane_stress ? mps::Kinematics::plane_stress
                                    : mps::Kinematics::three_d;
}

template <int D> class TensorModel {
 public:
  TensorModel(const Lattice<D> &ref, double re, Law law)
      : ref_(ref), law_(law), fam_(build_families(ref.X, re)), cache_(fam_, ref_.X)
  {
    const auto c = mps::elastic_constants(124e9, 0.34, 8960, kinematics(law)); // copper
    bulk_ = c.bulk;
    mu_ = c.mu;
    const std::size_t n = ref.size();
    K_.resize(n);
    A_.resize(n);
    V_.assign(n, std::pow(l0, D));
    k_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Family<D> &f = fam_[i];
      K_[i] = Mat<D>::zero();
      double sum_wX2 = 0.0;
      for (std::size_t m = 0; m < f.size(); ++m) {
        mps::accumulate_outer<D>(K_[i], f.w[m], f.X[m], f.X[m]);
        for (int a = 0; a < D; ++a) sum_wX2 += f.w[m] * f.X[m][a] * f.X[m][a];
      }
      ok_ = mps::shape_inverse(f.nb(), A_[i]) && ok_;
      k_[i] = alpha * mu_ * V_[i] / sum_wX2;
    }
  }

  bool ok() const { return ok_; }
  const std::vector<Family<D>> &families() const { return fam_; }

  // Current pair vector x_ij of the m-th neighbour of i.
  Point<D> pair(std::size_t i, std::size_t m, const std::vector<Point<D>> &x) const
  {
    Point<D> r;
    for (int a = 0; a < D; ++a) r[a] = x[fam_[i].j[m]][a] - x[i][a];
    return r;
  }

  // F_i = G_i A_i with G_i from the pair style's gather loop (family_loops.h)
  Mat<D> deformation_gradient(std::size_t i, const std::vector<Point<D>> &x) const
  {
    std::vector<const double *> rows;
    double unused;
    const auto G = mps::tensor_gather<D, false>(cache_.view(), cache_.positions(x, rows),
                                                static_cast<int>(i), unused);
    return G * A_[i];
  }

  // P and W of the law; plane strain embeds F with F_zz = 1 and keeps P's in-plane block.
  void stress(const Mat<D> &F, Mat<D> &P, double &W) const
  {
    bool good = false;
    if constexpr (D == 2) {
      if (law_ == Law::plane_strain) {
        const Mat<3> F3 = mps::embed(F, 1.0);
        Mat<3> tau3, P3;
        good = mps::neo_hookean(F3, bulk_, mu_, tau3, W) && mps::first_piola(F3, tau3, P3);
        P = mps::in_plane(P3);
      } else {
        Mat<2> tau;
        good = mps::neo_hookean(F, bulk_, mu_, tau, W) && mps::first_piola(F, tau, P);
      }
    } else {
      Mat<3> tau;
      good = mps::neo_hookean(F, bulk_, mu_, tau, W) && mps::first_piola(F, tau, P);
    }
    if (!good) ADD_FAILURE() << "inverted particle: the test deformation is too large";
  }

  // sum_j w_ij |x_ij - F X_ij|^2, the direct sum.
  double misfit(std::size_t i, const std::vector<Point<D>> &x, const Mat<D> &F) const
  {
    double s = 0.0;
    for (std::size_t m = 0; m < fam_[i].size(); ++m) {
      const Point<D> r = pair(i, m, x);
      for (int a = 0; a < D; ++a) {
        double d = r[a];
        for (int b = 0; b < D; ++b) d -= F[a][b] * fam_[i].X[m][b];
        s += fam_[i].w[m] * d * d;
      }
    }
    return s;
  }

  // The hourglass energy of i from tensor.h's identity S - tr(F K F^T).
  double hourglass_kernel(std::size_t i, const std::vector<Point<D>> &x, const Mat<D> &F) const
  {
    double S = 0.0;
    for (std::size_t m = 0; m < fam_[i].size(); ++m) {
      const Point<D> r = pair(i, m, x);
      for (int a = 0; a < D; ++a) S += fam_[i].w[m] * r[a] * r[a];
    }
    return mps::hourglass_energy(F, K_[i], S, k_[i]);
  }

  double hourglass_direct(std::size_t i, const std::vector<Point<D>> &x, const Mat<D> &F) const
  {
    return 0.5 * k_[i] * misfit(i, x, F);
  }

  double energy(const std::vector<Point<D>> &x, Part part) const
  {
    double E = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const Mat<D> F = deformation_gradient(i, x);
      if (part != Part::hourglass) {
        Mat<D> P;
        double W = 0.0;
        stress(F, P, W);
        E += V_[i] * W;
      }
      if (part != Part::stress) E += hourglass_direct(i, x, F);
    }
    return E;
  }

  // Pair forces from tensor_coefficients and tensor_pair_force; each particle sums over its own
  // family (so each pair is evaluated from both ends, which also checks the antisymmetry).
  std::vector<Point<D>> forces(const std::vector<Point<D>> &x, Part part) const
  {
    const std::size_t n = x.size();
    std::vector<mps::TensorParticle<D>> c(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Mat<D> F = deformation_gradient(i, x);
      Mat<D> P = Mat<D>::zero();
      double W = 0.0;
      if (part != Part::hourglass) stress(F, P, W);
      const double k = part == Part::stress ? 0.0 : k_[i];
      c[i] = mps::tensor_coefficients(F, P, A_[i], V_[i], k);
    }
    // pass 2 of the pair style (family_loops.h) over coefficient rows
    std::vector<std::vector<double>> rows(n, std::vector<double>(D * D + 1));
    std::vector<const double *> coef;
    for (std::size_t i = 0; i < n; ++i) {
      mps::store_tensor_coefficients<D>(c[i], rows[i].data());
      coef.push_back(rows[i].data());
    }
    std::vector<Point<D>> f(n, Point<D>{});
    auto frows = force_rows(f);
    std::vector<const double *> xrows;
    mps::tensor_forces<D, false>(
        static_cast<int>(n), cache_.view(), cache_.positions(x, xrows), coef.data(), frows.data(),
        [](int) { return false; }, [](int, const double *, const double *) {});
    return f;
  }

 private:
  Lattice<D> ref_;
  Law law_;
  double bulk_ = 0, mu_ = 0;
  bool ok_ = true;
  std::vector<Family<D>> fam_;
  Cache<D> cache_;
  std::vector<Mat<D>> K_, A_;
  std::vector<double> V_, k_;
};

// x = X + G0 (X - Xc) + a smooth wave + a random non-affine part of 2% of l0.
template <int D> std::vector<Point<D>> deform(const Lattice<D> &ref, unsigned seed)
{
  std::mt19937 rng(seed);
  const Mat<D> G0 = random_matrix<D>(rng, 0.05);
  Vec<D> k[D];
  double phase[D];
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int a = 0; a < D; ++a) {
    k[a] = random_vec<D>(rng);
    phase[a] = pi * u(rng);
  }
  Point<D> xc{};
  for (const auto &p : ref.X)
    for (int a = 0; a < D; ++a) xc[a] += p[a] / ref.size();
  const double L = 6 * l0;
  std::vector<Point<D>> x = ref.X;
  for (std::size_t i = 0; i < x.size(); ++i) {
    Point<D> d;
    for (int a = 0; a < D; ++a) d[a] = ref.X[i][a] - xc[a];
    const Point<D> g = G0 * d;
    for (int a = 0; a < D; ++a) {
      double arg = phase[a];
      for (int b = 0; b < D; ++b) arg += 2 * pi * k[a][b] * d[b] / L;
      x[i][a] += g[a] + 0.02 * L * std::sin(arg) + 0.02 * l0 * u(rng);
    }
  }
  return x;
}

struct Case {
  Law law;
  const char *name;
};

void PrintTo(const Case &c, std::ostream *os)
{
  *os << c.name;
}
std::string case_name(const ::testing::TestParamInfo<Case> &info)
{
  return info.param.name;
}

// The jittered cluster: 7x7 square (2D) or 5x5x5 cubic (3D), jittered by 10% of l0; re = 2.1 l0.
// (The affine test uses 11x11 and 9x9x9 lattices, which have a deep interior.)
template <int D> Lattice<D> cluster()
{
  if constexpr (D == 2)
    return jittered(square_lattice(7, 7, l0, {0.3 * l0, -0.2 * l0}), 0.1, 77);
  else
    return jittered(cubic_lattice(5, 5, 5, l0, {0.3 * l0, -0.2 * l0, 0.1 * l0}), 0.1, 77);
}

template <class Fn> void with_model(const Case &c, Fn fn)
{
  if (c.law == Law::three_d)
    fn(TensorModel<3>(cluster<3>(), 2.1 * l0, c.law), cluster<3>());
  else
    fn(TensorModel<2>(cluster<2>(), 2.1 * l0, c.law), cluster<2>());
}

template <int D> double max_norm(const std::vector<Point<D>> &f)
{
  double m = 0.0;
  for (const auto &v : f) m = std::max(m, norm(v));
  return m;
}

// Compares f with -dE/dx by central differences; on failure says by how much f is scaled.
template <int D>
void check_gradient(const TensorModel<D> &model, const std::vector<Point<D>> &x, Part part)
{
  const auto f = model.forces(x, part);
  const double h = 1e-6 * l0;
  double worst = 0.0, dot = 0.0, fd2 = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int a = 0; a < D; ++a) {
      auto xp = x, xm = x;
      xp[i][a] += h;
      xm[i][a] -= h;
      const double fd = -(model.energy(xp, part) - model.energy(xm, part)) / (2 * h);
      worst = std::max(worst, std::fabs(f[i][a] - fd));
      dot += f[i][a] * fd;
      fd2 += fd * fd;
    }
  const double scale = max_norm(f);
  ASSERT_GT(scale, 0.0);
  report(std::string(part_name(part)) + " force: max |f + dE/dx| / max |f|", worst / scale);
  EXPECT_LE(worst, 1e-6 * scale) << "the " << part_name(part)
                                 << " pair force is not -dE/dx; best fit f = " << dot / fd2
                                 << " * (-dE/dx) (-1: sign flipped, 2 or 0.5: factor 2)";
}

class Tensor : public ::testing::TestWithParam<Case> {};

} // namespace

TEST_P(Tensor, StressForceIsMinusEnergyGradient)
{
  with_model(GetParam(), [](const auto &model, const auto &ref) {
    ASSERT_TRUE(model.ok());
    check_gradient(model, deform(ref, 5), Part::stress);
  });
}

TEST_P(Tensor, HourglassForceIsMinusEnergyGradient)
{
  with_model(GetParam(), [](const auto &model, const auto &ref) {
    ASSERT_TRUE(model.ok());
    check_gradient(model, deform(ref, 5), Part::hourglass);
  });
}

TEST_P(Tensor, TotalForceIsMinusEnergyGradient)
{
  with_model(GetParam(), [](const auto &model, const auto &ref) {
    ASSERT_TRUE(model.ok());
    check_gradient(model, deform(ref, 6), Part::total);
  });
}

TEST_P(Tensor, HourglassEnergyIdentityMatchesDirectSum)
{
  with_model(GetParam(), [](const auto &model, const auto &ref) {
    const auto x = deform(ref, 7);
    double worst = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto F = model.deformation_gradient(i, x);
      const double direct = model.hourglass_direct(i, x, F);
      ASSERT_GT(direct, 0.0) << "the test deformation must be non-affine";
      worst = std::max(worst, std::fabs(model.hourglass_kernel(i, x, F) - direct) / direct);
    }
    report("hourglass_energy vs direct sum: max rel difference", worst);
    EXPECT_LE(worst, 1e-9);
  });
}

TEST_P(Tensor, LeastSquaresFitMinimisesTheMisfit)
{
  // F_i is the minimiser of sum_j w |x_ij - F X_ij|^2: any perturbation increases the misfit.
  with_model(GetParam(), [](const auto &model, const auto &ref) {
    constexpr int D = std::decay_t<decltype(ref)>::dim;
    const auto x = deform(ref, 8);
    std::mt19937 rng(9);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto F = model.deformation_gradient(i, x);
      const double best = model.misfit(i, x, F);
      for (int t = 0; t < 3; ++t) {
        EXPECT_GT(model.misfit(i, x, F + random_matrix<D>(rng, 1e-3)), best);
      }
    }
  });
}

TEST_P(Tensor, ForcesConserveLinearAndAngularMomentum)
{
  with_model(GetParam(), [](const auto &model, const auto &ref) {
    constexpr int D = std::decay_t<decltype(ref)>::dim;
    const auto x = deform(ref, 10);
    const auto f = model.forces(x, Part::total);
    Point<D> total{}, xc{};
    for (std::size_t i = 0; i < x.size(); ++i)
      for (int a = 0; a < D; ++a) {
        total[a] += f[i][a];
        xc[a] += x[i][a] / x.size();
      }
    const double fmax = max_norm(f);
    EXPECT_LE(norm(total), 1e-12 * fmax);
    // torque about the centroid, against the sum of |r| |f|
    double torque[3] = {0, 0, 0}, scale = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      double r[3] = {0, 0, 0}, g[3] = {0, 0, 0};
      for (int a = 0; a < D; ++a) {
        r[a] = x[i][a] - xc[a];
        g[a] = f[i][a];
      }
      torque[0] += r[1] * g[2] - r[2] * g[1];
      torque[1] += r[2] * g[0] - r[0] * g[2];
      torque[2] += r[0] * g[1] - r[1] * g[0];
      scale += std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) * norm(f[i]);
    }
    const double tnorm =
        std::sqrt(torque[0] * torque[0] + torque[1] * torque[1] + torque[2] * torque[2]);
    report("total force / max |f|", norm(total) / fmax);
    report("total torque / sum |r||f|", tnorm / scale);
    EXPECT_LE(tnorm, 1e-12 * scale);
  });
}

// Affine motion x = G X + c: F_i = G everywhere, no hourglass energy or force anywhere, and on
// the regular lattice (uniform stress, identical symmetric families) zero force on every particle
// whose whole family is interior.
TEST_P(Tensor, AffineDeformationPatchTest)
{
  const Case c = GetParam();
  auto check = [&](const auto &regular) {
    constexpr int D = std::decay_t<decltype(regular)>::dim;
    for (bool jit : {false, true}) {
      const auto ref = jit ? jittered(regular, 0.1, 31) : regular;
      const TensorModel<D> model(ref, 2.1 * l0, c.law);
      ASSERT_TRUE(model.ok());
      std::mt19937 rng(32);
      const Mat<D> G = Mat<D>::identity() + random_matrix<D>(rng, 0.05);
      const Vec<D> shift = random_vec<D>(rng, l0);
      std::vector<Point<D>> x(ref.size());
      for (std::size_t i = 0; i < ref.size(); ++i) {
        x[i] = G * ref.X[i];
        for (int a = 0; a < D; ++a) x[i][a] += shift[a];
      }
      const std::string what = std::string(c.name) + (jit ? " jittered" : " regular");
      // Hourglass energies against k/2 S = k/2 sum_j w |x_ij|^2, the scale of the two terms
      // that hourglass_energy's identity S - tr(F K F^T) subtracts (so it is zero only to
      // rounding of that scale, while the direct sum is zero to rounding squared).
      double Gerr = 0.0, hg_direct = 0.0, hg_kernel = 0.0;
      for (std::size_t i = 0; i < x.size(); ++i) {
        const auto F = model.deformation_gradient(i, x);
        const double scale = model.hourglass_direct(i, x, Mat<D>::zero());
        Gerr = std::max(Gerr, max_abs(F - G) / max_abs(G));
        hg_direct = std::max(hg_direct, model.hourglass_direct(i, x, F) / scale);
        hg_kernel = std::max(hg_kernel, model.hourglass_kernel(i, x, F) / scale);
      }
      report(what + " affine: max hourglass_energy / (k/2 S)", hg_kernel);
      EXPECT_LE(Gerr, 1e-12) << what;
      EXPECT_LE(hg_direct, 1e-24) << what;
      EXPECT_LE(hg_kernel, 1e-13) << what;

      const auto f_hg = model.forces(x, Part::hourglass);
      const auto f = model.forces(x, Part::total);
      const auto full = complete_families(build_families(regular.X, 2.1 * l0));
      const auto deep = deep_interior(model.families(), full);
      ASSERT_GT(count(deep), 0u) << "lattice too small to have a deep interior";
      const auto surface = surface_sites(ref);
      double f_surface = 0.0, f_deep = 0.0;
      Point<D> deep_sum{};
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (surface[i]) f_surface = std::max(f_surface, norm(f[i]));
        if (!deep[i]) continue;
        f_deep = std::max(f_deep, norm(f[i]));
        for (int a = 0; a < D; ++a) deep_sum[a] += f[i][a];
      }
      ASSERT_GT(f_surface, 0.0);
      EXPECT_LE(max_norm(f_hg), 1e-10 * f_surface) << what << ": hourglass force on affine motion";
      report(what + " affine: max |f| deep interior / max |f| surface", f_deep / f_surface);
      report(what + " affine: |sum f| deep interior / max |f| surface", norm(deep_sum) / f_surface);
      if (!jit) {
        EXPECT_LE(f_deep, 1e-10 * f_surface) << what;
        EXPECT_LE(norm(deep_sum), 1e-10 * f_surface) << what;
      }
    }
  };
  if (c.law == Law::three_d)
    check(cubic_lattice(9, 9, 9, l0, {0.3 * l0, -0.2 * l0, 0.1 * l0}));
  else
    check(square_lattice(11, 11, l0, {0.3 * l0, -0.2 * l0}));
}

INSTANTIATE_TEST_SUITE_P(Clusters, Tensor,
                         ::testing::Values(Case{Law::plane_strain, "plane_strain"},
                                           Case{Law::plane_stress, "plane_stress"},
                                           Case{Law::three_d, "three_d"}),
                         case_name);
