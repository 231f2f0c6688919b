// The exact sum of kernel/math/exact_sum.h: the same bits in any order and any split into
// partial sums (what makes the reported sums rank independent), exact where a double sum is not,
// across the whole range of doubles, and NaN once an addend is not finite.
#include "kernel/math/exact_sum.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace {

double exact(const std::vector<double> &v)
{
  mps::ExactSum s;
  for (const double x : v) s.add(x);
  return s.value();
}

// values of every sign and of magnitudes over 30 decades, as plastic works of particles are
std::vector<double> spread(int n, unsigned seed)
{
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0), decade(-15.0, 15.0);
  std::vector<double> v(n);
  for (auto &x : v) x = mantissa(gen) * std::pow(10.0, decade(gen));
  return v;
}

} // namespace

TEST(ExactSum, OrderDoesNotChangeTheBits)
{
  auto v = spread(5000, 7);
  const double first = exact(v);
  double plain_min = INFINITY, plain_max = -INFINITY;
  std::mt19937 gen(11);
  for (int k = 0; k < 20; k++) {
    std::shuffle(v.begin(), v.end(), gen);
    EXPECT_EQ(exact(v), first) << "permutation " << k;
    double plain = 0.0;
    for (const double x : v) plain += x;
    plain_min = std::min(plain_min, plain);
    plain_max = std::max(plain_max, plain);
  }
  // the plain sum does depend on the order: the test would catch an exact sum that is not
  EXPECT_LT(plain_min, plain_max);
}

// Ranks add their words as integers: any split into partial sums gives the same bits.
TEST(ExactSum, PartialSumsAddUpToTheSameBits)
{
  const auto v = spread(3000, 3);
  const double whole = exact(v);
  for (int parts : {2, 3, 7, 64}) {
    mps::ExactSum total;
    auto &t = total.words();
    for (int p = 0; p < parts; p++) {
      mps::ExactSum part;
      for (size_t i = p; i < v.size(); i += parts) part.add(v[i]);
      const auto &w = part.words();
      for (int k = 0; k < mps::ExactSum::WORDS; k++) t[k] += w[k];
    }
    EXPECT_EQ(total.value(), whole) << parts << " parts";
  }
}

// A running total made of earlier sums (operator+= of a sum) has the bits of the whole.
TEST(ExactSum, AddingSumsKeepsTheBits)
{
  const auto v = spread(4000, 5);
  const double whole = exact(v);
  mps::ExactSum total, part;
  for (size_t i = 0; i < v.size(); i++) {
    part.add(v[i]);
    if (i % 97 == 96) {
      total += part;
      part.clear();
    }
  }
  total += part;
  EXPECT_EQ(total.value(), whole);
}

TEST(ExactSum, ExactWhereDoublesRound)
{
  EXPECT_EQ(exact({1e16, 1.0, -1e16}), 1.0);
  EXPECT_EQ(exact({1e300, 1e-300, -1e300}), 1e-300);
  // the doubles nearest 0.1, 0.2 and 0.3 leave exactly 2^-55 (the plain sum gives 2^-54)
  EXPECT_EQ(exact({0.1, 0.2, -0.3}), std::ldexp(1.0, -55));
  // ten times the double nearest 0.1 is exactly 1 + 2^-54 + 2^-56..., which rounds to 1
  std::vector<double> tenth(10, 0.1);
  EXPECT_EQ(exact(tenth), 1.0);
  EXPECT_EQ(exact({}), 0.0);
  EXPECT_EQ(exact({-2.5, -0.25}), -2.75);
}

TEST(ExactSum, WholeRangeOfDoubles)
{
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double huge = std::numeric_limits<double>::max();
  EXPECT_EQ(exact({tiny, tiny, tiny}), 3 * tiny);
  EXPECT_EQ(exact({huge, -huge, tiny}), tiny);
  EXPECT_EQ(exact({huge}), huge);
  EXPECT_EQ(exact({-huge, 0.5 * huge}), -0.5 * huge);
  // many addends of one sign: the carries of the digits are taken up
  mps::ExactSum s;
  for (int k = 0; k < 3000000; k++) s.add(0.75);
  EXPECT_EQ(s.value(), 2250000.0);
}

TEST(ExactSum, NotFiniteGivesNaN)
{
  EXPECT_TRUE(std::isnan(exact({1.0, INFINITY})));
  EXPECT_TRUE(std::isnan(exact({NAN, 2.0})));
}
