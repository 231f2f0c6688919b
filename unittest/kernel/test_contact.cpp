// Contact laws of contact.h between particles of different bodies, with the parameters the pair
// style derives for copper on copper (init_one): the penalty normal force (zero at and beyond
// the contact distance, continuous there, linear with stiffness k_n at small overlap, monotone
// and unbounded as r -> 0, minus the gradient of its energy), the pair force along the line of
// centres and equal and opposite from the two ends, normal damping (opposes the normal relative
// velocity, dissipative, only while touching), regularised Coulomb friction (bounded by mu f_n,
// against the slip, linear below the slip speed) and adhesion (only once bonded, bounded by the
// strength, linear softening to zero at the end of its range, minus the gradient of its energy).
#include "lattice.h"

#include "kernel/interaction/contact.h"
#include "kernel/material/plastic_state.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

using namespace mps_test;

namespace {

// Copper on copper, spacing l0, with the pair_coeff contact settings below.
const double youngs = 124e9, density = 8960.0, l0 = 1e-4;
const double zeta = 0.5, friction = 0.3, slip = 0.1, strength = 100e6, bond_strain = 0.3,
             bond_range = 0.5;

// The law init_one builds for two types of spacing l0 in dim dimensions (range 1, stiffness 1).
mps::ContactLaw copper_contact(int dim)
{
  mps::ContactLaw c;
  const double Estar = 2.0 * youngs * youngs / (youngs + youngs);
  const double m = density * std::pow(l0, dim);
  c.distance = l0;
  c.stiffness = Estar * std::pow(l0, dim - 2);
  c.damping = 2.0 * zeta * std::sqrt(0.5 * m * c.stiffness);
  c.friction = friction;
  c.slip_speed = slip;
  c.bond_force = strength * std::pow(l0, dim - 1);
  c.bond_range = bond_range * l0;
  c.bond_column = mps::plastic::alpha;
  c.bond_threshold = bond_strain;
  return c;
}

template <int D> double dot(const Vec<D> &a, const Vec<D> &b)
{
  double s = 0.0;
  for (int k = 0; k < D; ++k) s += a[k] * b[k];
  return s;
}

template <int D> Vec<D> scaled(const Vec<D> &a, double s)
{
  Vec<D> b;
  for (int k = 0; k < D; ++k) b[k] = s * a[k];
  return b;
}

template <int D> Vec<D> plus(const Vec<D> &a, const Vec<D> &b)
{
  Vec<D> c;
  for (int k = 0; k < D; ++k) c[k] = a[k] + b[k];
  return c;
}

template <int D> Vec<D> minus(const Vec<D> &a, const Vec<D> &b)
{
  return plus(a, scaled(b, -1.0));
}

template <int D> Vec<D> random_unit(std::mt19937 &rng)
{
  Vec<D> v = random_vec<D>(rng);
  while (norm(v) < 0.1) v = random_vec<D>(rng);
  return scaled(v, 1.0 / norm(v));
}

// A unit vector normal to the unit vector e.
template <int D> Vec<D> random_normal_to(const Vec<D> &e, std::mt19937 &rng)
{
  for (;;) {
    const Vec<D> v = random_vec<D>(rng);
    const Vec<D> t = minus(v, scaled(e, dot(v, e)));
    if (norm(t) > 0.1) return scaled(t, 1.0 / norm(t));
  }
}

template <int D> struct Result {
  Vec<D> f; // force on i
  double energy;
};

// contact_force as the pair style calls it: dx = x_j - x_i, dv = v_j - v_i, r = |dx|.
template <int D>
Result<D> contact(const mps::ContactLaw &c, const Vec<D> &dx, const Vec<D> &dv, double alpha)
{
  Result<D> out{};
  mps::contact_force<D>(c, dx.v, dv.v, norm(dx), alpha, out.f.v, out.energy);
  return out;
}

template <int D> Vec<D> zero_vec()
{
  Vec<D> v{};
  return v;
}

// Force magnitude and energy of one of the scalar laws (penalty_force, cohesive_force) at r.
struct Scalar {
  double force, energy;
};
template <class Law> Scalar scalar(Law law, const mps::ContactLaw &c, double r)
{
  Scalar s;
  s.force = law(c, r, s.energy);
  return s;
}
double penalty(const mps::ContactLaw &c, double r)
{
  return scalar(mps::penalty_force, c, r).force;
}
double penalty_energy(const mps::ContactLaw &c, double r)
{
  return scalar(mps::penalty_force, c, r).energy;
}
double cohesion(const mps::ContactLaw &c, double r)
{
  return scalar(mps::cohesive_force, c, r).force;
}
double cohesion_energy(const mps::ContactLaw &c, double r)
{
  return scalar(mps::cohesive_force, c, r).energy;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Penalty normal force

TEST(Contact, PenaltyVanishesAtAndBeyondTheContactDistance)
{
  for (int dim : {2, 3}) {
    const auto c = copper_contact(dim);
    for (double r : {c.distance, std::nextafter(c.distance, 2.0), 1.001 * c.distance,
                     1.5 * c.distance, 10.0 * c.distance}) {
      double e = 42.0;
      EXPECT_EQ(mps::penalty_force(c, r, e), 0.0) << "dim " << dim << " r / d_c " << r / c.distance;
      EXPECT_EQ(e, 0.0) << "dim " << dim << " r / d_c " << r / c.distance;
    }
  }
  // and the whole contact force of an unbonded pair, however the particles move
  std::mt19937 rng(1);
  for (int k = 0; k < 20; ++k) {
    const auto c = copper_contact(3);
    const Vec<3> e = random_unit<3>(rng);
    const Vec<3> dx = scaled(e, c.distance * (1.0 + 1e-9 + 0.1 * k));
    const auto out = contact<3>(c, dx, random_vec<3>(rng, 10.0), 0.0);
    EXPECT_EQ(norm(out.f), 0.0) << "sample " << k;
    EXPECT_EQ(out.energy, 0.0) << "sample " << k;
  }
}

// f -> 0 and E -> 0 as r -> d_c from inside: f = k delta (1 + O(delta / d_c)),
// E = k delta^2 / 2 (1 + O(delta / d_c)) with the overlap delta = d_c - r.
TEST(Contact, PenaltyIsContinuousAtTheContactDistance)
{
  for (int dim : {2, 3}) {
    const auto c = copper_contact(dim);
    const double k = c.stiffness, dc = c.distance;
    for (double t : {1e-4, 1e-6, 1e-8, 1e-10}) {
      const double delta = t * dc;
      const double f = penalty(c, dc - delta);
      const double E = penalty_energy(c, dc - delta);
      EXPECT_GT(f, 0.0) << "dim " << dim << " overlap " << t;
      EXPECT_LE(f, 1.01 * k * delta) << "dim " << dim << " overlap " << t;
      // the energy is a difference of two terms of order k d_c delta: round-off ~1e-16 k d_c^2
      EXPECT_NEAR(E, 0.5 * k * delta * delta, 0.01 * 0.5 * k * delta * delta + 1e-15 * k * dc * dc)
          << "dim " << dim << " overlap " << t;
    }
  }
}

TEST(Contact, PenaltyIsLinearAtSmallOverlapWithTheStiffness)
{
  for (int dim : {2, 3}) {
    const auto c = copper_contact(dim);
    const double k = c.stiffness, dc = c.distance;
    report("dim " + std::to_string(dim) + " k_n", k);
    // the documented law f = k d_c (d_c / r - 1) = k delta d_c / (d_c - delta); d_c / r - 1
    // cancels to ~1e-16 / t relative at overlap t d_c
    for (double t : {1e-6, 1e-3, 0.01, 0.1, 0.5}) {
      const double delta = t * dc;
      const double f = penalty(c, dc - delta);
      const double expected = k * delta / (1.0 - t);
      EXPECT_NEAR(f, expected, (1e-14 + 1e-15 / t) * expected) << "overlap " << t;
    }
    // the secant stiffness f / delta tends to k: the relative excess is t / (1 - t)
    const double secant = penalty(c, dc * (1.0 - 1e-6)) / (1e-6 * dc);
    report("dim " + std::to_string(dim) + " secant stiffness at overlap 1e-6 d_c / k_n",
           secant / k);
    EXPECT_NEAR(secant, k, 2e-6 * k);
    // and the tangent stiffness at r = d_c by a one-sided difference inside (step 1e-7 d_c:
    // truncation error 1e-7 relative, round-off ~1e-9)
    const double h = 1e-7 * dc;
    const double tangent = (penalty(c, dc - 2.0 * h) - penalty(c, dc - h)) / h;
    EXPECT_NEAR(tangent, k, 1e-6 * k);
  }
}

TEST(Contact, PenaltyGrowsMonotonicallyAndIsUnbounded)
{
  for (int dim : {2, 3}) {
    const auto c = copper_contact(dim);
    const double dc = c.distance, k = c.stiffness;
    double f_prev = 0.0, e_prev = 0.0;
    for (int n = 1; n <= 1000; ++n) {
      const double r = dc * (1.0 - n / 1000.5); // down to r = 5e-4 d_c
      const double f = penalty(c, r), e = penalty_energy(c, r);
      ASSERT_GT(f, f_prev) << "dim " << dim << " r / d_c " << r / dc;
      ASSERT_GT(e, e_prev) << "dim " << dim << " r / d_c " << r / dc;
      f_prev = f;
      e_prev = e;
    }
    // r -> 0: f ~ k d_c^2 / r, so no finite impact energy pushes particles through each other
    for (double t : {1e-3, 1e-6, 1e-9}) EXPECT_GT(penalty(c, t * dc), 0.99 * k * dc / t);
    EXPECT_GT(penalty_energy(c, 1e-9 * dc), 19.0 * k * dc * dc); // k d_c^2 (ln 1e9 - 1)
  }
}

// f = -dE/dr, by central differences with step 1e-6 r (truncation ~1e-12 relative; round-off of
// E, a difference of terms of order k d_c^2, ~1e-16 k d_c^2 / (1e-6 r), small against f for
// overlaps above 1e-3 d_c).
TEST(Contact, PenaltyForceIsMinusEnergyDerivative)
{
  for (int dim : {2, 3}) {
    const auto c = copper_contact(dim);
    const double dc = c.distance;
    double worst = 0.0;
    for (double t : {0.001, 0.01, 0.05, 0.2, 0.5, 0.9, 0.99}) {
      const double r = (1.0 - t) * dc, h = 1e-6 * r;
      const double fd = -(penalty_energy(c, r + h) - penalty_energy(c, r - h)) / (2.0 * h);
      const double f = penalty(c, r);
      const double rel = std::fabs(fd - f) / f;
      worst = std::max(worst, rel);
      EXPECT_LE(rel, 1e-6) << "dim " << dim << " overlap " << t << ": f " << f << " -dE/dr " << fd;
    }
    report("dim " + std::to_string(dim) + " worst |f + dE/dr| / f", worst);
  }
}

// ---------------------------------------------------------------------------------------------
// The pair force

template <int D> void check_line_of_centres_and_newton(unsigned seed)
{
  std::mt19937 rng(seed);
  const auto c = copper_contact(D);
  std::uniform_real_distribution<double> u(0.3, 1.4);
  int touching = 0, bonded = 0;
  for (int k = 0; k < 200; ++k) {
    const Vec<D> e = random_unit<D>(rng);
    const double r = u(rng) * c.distance;
    const Vec<D> dx = scaled(e, r);
    const double alpha = k % 2 ? 0.5 : 0.0; // bonded every other sample
    // at rest: the force is central, repulsive inside d_c, attractive in the cohesive range
    const auto rest = contact<D>(c, dx, zero_vec<D>(), alpha);
    const double fn = dot(rest.f, e);
    EXPECT_LE(norm(minus(rest.f, scaled(e, fn))), 1e-14 * norm(rest.f)) << "sample " << k;
    if (r < c.distance) {
      EXPECT_LT(fn, 0.0) << "sample " << k << ": no repulsion on i inside d_c";
      ++touching;
    } else if (alpha >= c.bond_threshold && r < c.distance + c.bond_range) {
      EXPECT_GT(fn, 0.0) << "sample " << k << ": no attraction of a bonded pair";
      ++bonded;
    } else {
      EXPECT_EQ(fn, 0.0) << "sample " << k;
    }
    // Newton's third law, with damping and friction: from j, dx and dv change sign
    const Vec<D> dv = random_vec<D>(rng, 2.0);
    const auto fi = contact<D>(c, dx, dv, alpha);
    const auto fj = contact<D>(c, scaled(dx, -1.0), scaled(dv, -1.0), alpha);
    EXPECT_LE(norm(plus(fi.f, fj.f)), 1e-14 * norm(fi.f)) << "sample " << k;
    EXPECT_EQ(fi.energy, fj.energy) << "sample " << k;
    EXPECT_EQ(fi.energy, rest.energy) << "sample " << k << ": the energy depends on velocity";
  }
  EXPECT_GT(touching, 50);
  EXPECT_GT(bonded, 20);
}

TEST(Contact, ForceIsCentralAtRestAndEqualAndOpposite)
{
  check_line_of_centres_and_newton<2>(11);
  check_line_of_centres_and_newton<3>(12);
}

// At rest the force on i is -dE/dx_i (x_i moved, x_j fixed: dx changes by -h): central
// differences with step 1e-7 d_c (truncation ~1e-12 relative, round-off ~1e-9 relative at the
// smallest forces sampled, overlaps and cohesive stretches above 1e-2 d_c).
template <int D> void check_gradient(unsigned seed)
{
  std::mt19937 rng(seed);
  const auto c = copper_contact(D);
  const double h = 1e-7 * c.distance;
  double worst = 0.0;
  const double rs[] = {0.3, 0.6, 0.9, 0.98, 1.02, 1.2, 1.45};
  for (double rr : rs) {
    for (double alpha : {0.0, 1.0}) {
      const Vec<D> dx = scaled(random_unit<D>(rng), rr * c.distance);
      const auto out = contact<D>(c, dx, zero_vec<D>(), alpha);
      for (int a = 0; a < D; ++a) {
        Vec<D> xp = dx, xm = dx;
        xp[a] -= h; // x_i + h e_a
        xm[a] += h;
        const double fd = -(contact<D>(c, xp, zero_vec<D>(), alpha).energy -
                            contact<D>(c, xm, zero_vec<D>(), alpha).energy) /
                          (2.0 * h);
        const double scale = norm(out.f);
        if (scale == 0.0) {
          EXPECT_EQ(fd, 0.0);
          continue;
        }
        const double err = std::fabs(fd - out.f[a]) / scale;
        worst = std::max(worst, err);
        EXPECT_LE(err, 1e-6) << "d " << D << " r/d_c " << rr << " alpha " << alpha << " axis " << a
                             << ": f " << out.f[a] << " -dE/dx " << fd;
      }
    }
  }
  report("d=" + std::to_string(D) + " worst |f + dE/dx_i| / |f|", worst);
}

TEST(Contact, ForceAtRestIsMinusEnergyGradient)
{
  check_gradient<2>(21);
  check_gradient<3>(22);
}

// ---------------------------------------------------------------------------------------------
// Damping

template <int D> void check_damping(unsigned seed)
{
  std::mt19937 rng(seed);
  mps::ContactLaw c = copper_contact(D);
  c.friction = 0.0; // the damping part alone
  ASSERT_GT(c.damping, 0.0);
  for (int k = 0; k < 100; ++k) {
    const Vec<D> e = random_unit<D>(rng);
    const Vec<D> dx = scaled(e, (0.5 + 0.004 * k) * c.distance); // 0.5 d_c .. 0.9 d_c
    const auto rest = contact<D>(c, dx, zero_vec<D>(), 0.0);
    const double vn = (k % 2 ? 1.0 : -1.0) * (0.01 + 0.05 * k);
    const Vec<D> t = random_normal_to<D>(e, rng);
    // a normal relative velocity plus a tangential one (which damping ignores)
    const Vec<D> dv = plus(scaled(e, vn), scaled(t, 3.0));
    const auto moving = contact<D>(c, dx, dv, 0.0);
    const Vec<D> fd = minus(moving.f, rest.f);
    // the difference of two forces dominated by the penalty: round-off ~1e-16 of the penalty
    const double tol = 1e-14 * (norm(rest.f) + norm(moving.f));
    // gamma_n v_n along the line of centres
    EXPECT_NEAR(dot(fd, e), c.damping * vn, tol) << "sample " << k;
    EXPECT_LE(norm(minus(fd, scaled(e, dot(fd, e)))), tol) << "sample " << k;
    // against the normal relative velocity of i: its power on the pair (v_i - v_j) . f_i < 0
    EXPECT_LT(dot(fd, scaled(dv, -1.0)), 0.0) << "sample " << k;
    // approaching (v_n < 0): more repulsion on i; separating: less
    if (vn < 0.0) {
      EXPECT_LT(dot(moving.f, e), dot(rest.f, e)) << "sample " << k;
    } else {
      EXPECT_GT(dot(moving.f, e), dot(rest.f, e)) << "sample " << k;
    }
    // a purely tangential relative velocity is not damped
    const auto sliding = contact<D>(c, dx, scaled(t, 3.0), 0.0);
    EXPECT_LE(norm(minus(sliding.f, rest.f)), 1e-12 * norm(rest.f)) << "sample " << k;
    EXPECT_EQ(moving.energy, rest.energy) << "sample " << k << ": damping stores energy";
  }
  // only while touching: none at or beyond d_c, bonded or not
  for (double rr : {1.0 + 1e-9, 1.1, 1.3, 2.0}) {
    const Vec<D> e = random_unit<D>(rng);
    const Vec<D> dx = scaled(e, rr * c.distance);
    for (double alpha : {0.0, 1.0}) {
      const auto rest = contact<D>(c, dx, zero_vec<D>(), alpha);
      const auto moving = contact<D>(c, dx, scaled(e, 5.0), alpha);
      EXPECT_EQ(norm(minus(moving.f, rest.f)), 0.0) << "r/d_c " << rr << " alpha " << alpha;
    }
  }
}

TEST(Contact, DampingOpposesTheNormalRelativeVelocity)
{
  check_damping<2>(31);
  check_damping<3>(32);
}

// ---------------------------------------------------------------------------------------------
// Friction

template <int D> void check_friction(unsigned seed)
{
  std::mt19937 rng(seed);
  mps::ContactLaw c = copper_contact(D);
  c.damping = 0.0; // the friction part alone (the normal velocity below is then irrelevant)
  ASSERT_GT(c.friction, 0.0);
  ASSERT_GT(c.slip_speed, 0.0);
  double worst_ratio = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Vec<D> e = random_unit<D>(rng);
    const Vec<D> dx = scaled(e, (0.6 + 0.0019 * k) * c.distance); // 0.6 d_c .. 0.98 d_c
    const double fn = penalty(c, norm(dx));
    const Vec<D> t = random_normal_to<D>(e, rng);
    // slip speeds from 1e-4 to 1e2 slip speeds, plus a normal velocity friction must ignore
    const double vt = c.slip_speed * std::pow(10.0, -4.0 + 6.0 * k / 199.0);
    const Vec<D> dv = plus(scaled(t, vt), scaled(e, (k % 3 - 1) * 0.7));
    const auto out = contact<D>(c, dx, dv, 0.0);
    const double f_normal = dot(out.f, e);
    const Vec<D> ft = minus(out.f, scaled(e, f_normal));
    // round-off: ~1e-16 f_n from splitting off the normal part, and the tangential velocity
    // v_t = dv - v_n e has an error ~1e-16 |dv|, scaled by mu f_n / max(v_t, v_slip)
    const double tol = 1e-14 * fn * (1.0 + norm(dv) / std::max(vt, c.slip_speed));
    // the normal part is the penalty alone
    EXPECT_NEAR(f_normal, -fn, 1e-13 * fn) << "sample " << k;
    // the tangential part is along the relative tangential velocity v_j - v_i: it drags i
    // with j, against the slip of i relative to j
    EXPECT_GT(dot(ft, t), 0.0) << "sample " << k;
    EXPECT_LE(norm(minus(ft, scaled(t, dot(ft, t)))), tol) << "sample " << k;
    EXPECT_LT(dot(ft, scaled(dv, -1.0)), 0.0) << "sample " << k << ": friction feeds energy in";
    // mu f_n v_t / max(v_t, v_slip): the Coulomb cap beyond the slip speed, linear below
    const double expected = c.friction * fn * vt / std::max(vt, c.slip_speed);
    EXPECT_NEAR(norm(ft), expected, tol) << "sample " << k;
    const double ratio = norm(ft) / (c.friction * fn);
    worst_ratio = std::max(worst_ratio, ratio);
    EXPECT_LE(ratio, 1.0 + 1e-13) << "sample " << k << ": above the Coulomb cap";
    if (vt >= c.slip_speed) {
      EXPECT_NEAR(ratio, 1.0, 1e-13) << "sample " << k;
    }
  }
  report("d=" + std::to_string(D) + " largest |f_t| / (mu f_n)", worst_ratio);
  // no slip, no friction; and none without contact (even for a bonded pair)
  const Vec<D> e = random_unit<D>(rng);
  const auto stuck = contact<D>(c, scaled(e, 0.8 * c.distance), scaled(e, -0.3), 0.0);
  EXPECT_LE(norm(minus(stuck.f, scaled(e, dot(stuck.f, e)))), 1e-14 * norm(stuck.f));
  const Vec<D> t = random_normal_to<D>(e, rng);
  for (double rr : {1.0 + 1e-9, 1.2}) {
    const auto apart = contact<D>(c, scaled(e, rr * c.distance), scaled(t, 5.0), 1.0);
    const auto rest = contact<D>(c, scaled(e, rr * c.distance), zero_vec<D>(), 1.0);
    EXPECT_EQ(norm(minus(apart.f, rest.f)), 0.0) << "r/d_c " << rr;
  }
  // friction 0: nothing tangential
  c.friction = 0.0;
  const auto smooth = contact<D>(c, scaled(e, 0.8 * c.distance), scaled(t, 5.0), 0.0);
  EXPECT_LE(norm(minus(smooth.f, scaled(e, dot(smooth.f, e)))), 1e-14 * norm(smooth.f));
}

TEST(Contact, FrictionIsRegularisedCoulombAgainstTheSlip)
{
  check_friction<2>(41);
  check_friction<3>(42);
}

// The friction force grows continuously through the slip speed (no jump at v_t = v_slip) and is
// proportional to the normal force at a fixed slip velocity.
TEST(Contact, FrictionIsContinuousAndProportionalToTheNormalForce)
{
  mps::ContactLaw c = copper_contact(2);
  c.damping = 0.0;
  const Vec<2> e = {1.0, 0.0}, t = {0.0, 1.0};
  const Vec<2> dx = scaled(e, 0.9 * c.distance);
  const double fn = penalty(c, 0.9 * c.distance);
  const double below = contact<2>(c, dx, scaled(t, c.slip_speed * (1.0 - 1e-12)), 0.0).f[1];
  const double above = contact<2>(c, dx, scaled(t, c.slip_speed * (1.0 + 1e-12)), 0.0).f[1];
  EXPECT_NEAR(below, c.friction * fn, 1e-11 * c.friction * fn);
  EXPECT_NEAR(above, c.friction * fn, 1e-11 * c.friction * fn);
  for (double rr : {0.5, 0.7, 0.95}) {
    for (double v : {0.2 * c.slip_speed, 3.0 * c.slip_speed}) {
      const Vec<2> d = scaled(e, rr * c.distance);
      const double ft = contact<2>(c, d, scaled(t, v), 0.0).f[1];
      const double expected = c.friction * penalty(c, rr * c.distance) * std::min(1.0, v / slip);
      EXPECT_NEAR(ft, expected, 1e-12 * expected) << "r/d_c " << rr << " v " << v;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Adhesion

TEST(Contact, CohesionSoftensLinearlyAndIsBoundedByTheStrength)
{
  for (int dim : {2, 3}) {
    const auto c = copper_contact(dim);
    const double F = c.bond_force, R = c.bond_range, dc = c.distance;
    report("dim " + std::to_string(dim) + " peak cohesive force", F);
    EXPECT_EQ(cohesion(c, dc), F) << "the peak is at r = d_c";
    EXPECT_NEAR(cohesion_energy(c, dc), -0.5 * F * R, 1e-15 * F * R);
    for (int n = 0; n <= 100; ++n) {
      const double s = R * n / 100.5;
      const double f = cohesion(c, dc + s);
      EXPECT_NEAR(f, F * (1.0 - s / R), 1e-14 * F) << "dim " << dim << " s/R " << s / R;
      EXPECT_GE(f, 0.0);
      EXPECT_LE(f, F);
    }
    // continuous at the end of the range, and zero beyond it
    const double end = dc + R;
    EXPECT_LE(cohesion(c, end * (1.0 - 1e-12)), 1e-10 * F);
    EXPECT_LE(std::fabs(cohesion_energy(c, end * (1.0 - 1e-12))), 1e-20 * F * R);
    for (double r : {end, 1.01 * end, 3.0 * end}) {
      EXPECT_EQ(cohesion(c, r), 0.0) << "r / (d_c + range) " << r / end;
      EXPECT_EQ(cohesion_energy(c, r), 0.0) << "r / (d_c + range) " << r / end;
    }
    // no cohesion inside the contact distance (the penalty acts there) ...
    for (double r : {0.5 * dc, std::nextafter(dc, 0.0)}) EXPECT_EQ(cohesion(c, r), 0.0);
    // ... nor without a strength
    mps::ContactLaw off = c;
    off.bond_force = 0.0;
    EXPECT_EQ(cohesion(off, dc + 0.3 * R), 0.0);
    EXPECT_EQ(cohesion_energy(off, dc + 0.3 * R), 0.0);
  }
}

// f = -dE/dr of the cohesion (attractive, so dE/dr = +f), central differences with step
// 1e-6 R well inside the range (truncation zero for the quadratic energy; round-off ~1e-10).
TEST(Contact, CohesiveForceIsMinusEnergyDerivative)
{
  for (int dim : {2, 3}) {
    const auto c = copper_contact(dim);
    const double h = 1e-6 * c.bond_range;
    for (double t : {0.01, 0.2, 0.5, 0.8, 0.99}) {
      const double r = c.distance + t * c.bond_range;
      const double dEdr = (cohesion_energy(c, r + h) - cohesion_energy(c, r - h)) / (2.0 * h);
      EXPECT_NEAR(dEdr, cohesion(c, r), 1e-7 * c.bond_force) << "dim " << dim << " s/R " << t;
    }
  }
}

template <int D> void check_bonding(unsigned seed)
{
  std::mt19937 rng(seed);
  const auto c = copper_contact(D);
  for (int k = 0; k < 50; ++k) {
    const Vec<D> e = random_unit<D>(rng);
    const double s = c.bond_range * (k + 0.5) / 50.0;
    const Vec<D> dx = scaled(e, c.distance + s);
    const Vec<D> dv = random_vec<D>(rng, 1.0);
    // below the bonding strain: nothing acts in the gap
    for (double alpha : {0.0, 0.5 * c.bond_threshold, std::nextafter(c.bond_threshold, 0.0)}) {
      const auto out = contact<D>(c, dx, dv, alpha);
      EXPECT_EQ(norm(out.f), 0.0) << "sample " << k << " alpha " << alpha;
      EXPECT_EQ(out.energy, 0.0) << "sample " << k << " alpha " << alpha;
    }
    // from the bonding strain on: attraction toward j, F (1 - s / R) along e, and only that
    // (no damping or friction outside contact)
    const double expected = c.bond_force * (1.0 - s / c.bond_range);
    for (double alpha : {c.bond_threshold, 2.0 * c.bond_threshold}) {
      const auto out = contact<D>(c, dx, dv, alpha);
      EXPECT_NEAR(dot(out.f, e), expected, 1e-12 * c.bond_force) << "sample " << k;
      EXPECT_LE(norm(out.f), c.bond_force * (1.0 + 1e-14)) << "sample " << k;
      EXPECT_LE(norm(minus(out.f, scaled(e, dot(out.f, e)))), 1e-14 * c.bond_force);
      EXPECT_LT(out.energy, 0.0) << "sample " << k;
    }
    // no strength: never bonded, whatever the plastic strain
    mps::ContactLaw off = c;
    off.bond_force = 0.0;
    const auto out = contact<D>(off, dx, dv, 10.0);
    EXPECT_EQ(norm(out.f), 0.0) << "sample " << k;
  }
  // beyond the range a bonded pair feels nothing
  const Vec<D> e = random_unit<D>(rng);
  for (double extra : {1.0 + 1e-9, 1.001, 2.0}) {
    const auto out =
        contact<D>(c, scaled(e, c.distance + extra * c.bond_range), random_vec<D>(rng), 1.0);
    EXPECT_EQ(norm(out.f), 0.0) << "range multiple " << extra;
    EXPECT_EQ(out.energy, 0.0) << "range multiple " << extra;
  }
}

TEST(Contact, AdhesionOnlyOnceBondedAndWithinItsRange)
{
  check_bonding<2>(51);
  check_bonding<3>(52);
}

// Inside the contact distance a bonded pair feels the penalty alone (the cohesion starts at
// r = d_c), so touching bonded and unbonded pairs push equally, damping and friction included.
TEST(Contact, BondedPairInContactFeelsThePenaltyAlone)
{
  std::mt19937 rng(61);
  const auto c = copper_contact(3);
  for (int k = 0; k < 20; ++k) {
    const Vec<3> dx = scaled(random_unit<3>(rng), (0.5 + 0.02 * k) * c.distance);
    const Vec<3> dv = random_vec<3>(rng, 1.0);
    const auto free = contact<3>(c, dx, dv, 0.0);
    const auto bonded = contact<3>(c, dx, dv, 1.0);
    EXPECT_EQ(norm(minus(free.f, bonded.f)), 0.0) << "sample " << k;
  }
}

// The energy of a bonded pair is continuous at r = d_c: outside, E = -F R / 2 (1 - s/R)^2 tends
// to -F R / 2; inside, where only the penalty acts, the cohesion keeps that constant (a jump
// there would make the tallied energy no potential of the force: a bonded pair closing from
// d_c + R to below d_c would gain F R / 2 of kinetic energy with no change of potential).
TEST(Contact, BondedEnergyIsContinuousAtTheContactDistance)
{
  const auto c = copper_contact(3);
  const Vec<3> e = {1.0, 0.0, 0.0};
  const double inside =
      contact<3>(c, scaled(e, c.distance * (1.0 - 1e-12)), zero_vec<3>(), 1.0).energy;
  const double outside = contact<3>(c, scaled(e, c.distance), zero_vec<3>(), 1.0).energy;
  EXPECT_NEAR(inside, outside, 1e-6 * c.bond_force * c.bond_range);
}

// Without damping and friction the velocities must not be read: LAMMPS sends ghost velocities
// only with comm_modify vel yes, so a ghost's may be stale or uninitialised (a NaN there once
// turned 0 * v_n into a NaN force and crashed decks.fixed_group.pairwise.plastic_no.np2 at
// random). With NaN velocities the force must be that at rest, bonded or not.
TEST(Contact, VelocitiesAreNotReadWithoutDampingOrFriction)
{
  auto c = copper_contact(3);
  c.damping = 0.0;
  c.friction = 0.0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Vec<3> dv = {nan, nan, nan};
  for (double alpha : {0.0, 1.0})
    for (double x : {0.5, 0.99, 1.2}) {
      const Vec<3> dx = {x * c.distance, 0.0, 0.0};
      const auto moving = contact<3>(c, dx, dv, alpha);
      const auto rest = contact<3>(c, dx, zero_vec<3>(), alpha);
      for (int a = 0; a < 3; a++) EXPECT_EQ(moving.f.v[a], rest.f.v[a]) << "r/d_c " << x;
      EXPECT_EQ(moving.energy, rest.energy);
    }
}
