// Weight functions: values, support, positivity and monotonic decrease, for both kinds.
#include "kernel/discretisation/weight.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using mps::weight;
using mps::WeightKind;

namespace {

const double re = 2.1e-3; // a typical support: 2.1 l0 with l0 = 1 mm
const WeightKind kinds[] = {WeightKind::standard, WeightKind::cubic};

} // namespace

TEST(Weight, StandardValues)
{
  // w = re/r - 1
  EXPECT_DOUBLE_EQ(weight<WeightKind::standard>(re / 2, re), 1.0);
  EXPECT_DOUBLE_EQ(weight<WeightKind::standard>(re / 4, re), 3.0);
  EXPECT_DOUBLE_EQ(weight<WeightKind::standard>(re / 10, re), 9.0);
  // re/r - 1 cancels near the cutoff: compare absolutely there
  EXPECT_NEAR(weight<WeightKind::standard>(0.8 * re, re), 0.25, 1e-15);
}

TEST(Weight, CubicValues)
{
  // w = (1 - r/re)^3
  EXPECT_DOUBLE_EQ(weight<WeightKind::cubic>(0.0, re), 1.0);
  EXPECT_DOUBLE_EQ(weight<WeightKind::cubic>(re / 2, re), 0.125);
  EXPECT_DOUBLE_EQ(weight<WeightKind::cubic>(re / 4, re), 27.0 / 64.0);
  EXPECT_NEAR(weight<WeightKind::cubic>(0.9 * re, re), 1e-3, 1e-17);
}

TEST(Weight, ZeroAtAndBeyondCutoff)
{
  const double inf = std::numeric_limits<double>::infinity();
  for (WeightKind k : kinds) {
    EXPECT_EQ(weight(k, re, re), 0.0);
    EXPECT_EQ(weight(k, std::nextafter(re, inf), re), 0.0);
    EXPECT_EQ(weight(k, 1.5 * re, re), 0.0);
    EXPECT_EQ(weight(k, 1e6 * re, re), 0.0);
  }
}

TEST(Weight, PositiveInsideSupport)
{
  for (WeightKind k : kinds)
    for (int n = 1; n < 1000; ++n) {
      const double r = re * n / 1000.0;
      EXPECT_GT(weight(k, r, re), 0.0) << "r/re = " << r / re;
    }
  // and just inside the cutoff
  for (WeightKind k : kinds) EXPECT_GT(weight(k, re * (1.0 - 1e-9), re), 0.0);
}

TEST(Weight, StrictlyDecreasingInsideSupport)
{
  for (WeightKind k : kinds) {
    double prev = weight(k, re * 1e-3, re);
    for (int n = 2; n <= 1000; ++n) {
      const double r = re * n / 1000.0;
      const double w = weight(k, r, re);
      EXPECT_LT(w, prev) << "r/re = " << r / re;
      prev = w;
    }
  }
}

TEST(Weight, DimensionlessInRadiusOverCutoff)
{
  // w depends on r / re only, so the weights do not change with the unit system.
  for (WeightKind k : kinds)
    for (double s : {1e-6, 1e3})
      for (double q : {0.1, 0.37, 0.5, 0.93})
        EXPECT_NEAR(weight(k, s * q * re, s * re), weight(k, q * re, re),
                    1e-12 * weight(k, q * re, re));
}

TEST(Weight, RuntimeKindMatchesTemplate)
{
  for (double q : {0.05, 0.3, 0.7, 0.999, 1.0, 2.0}) {
    EXPECT_EQ(weight(WeightKind::standard, q * re, re), weight<WeightKind::standard>(q * re, re));
    EXPECT_EQ(weight(WeightKind::cubic, q * re, re), weight<WeightKind::cubic>(q * re, re));
  }
}

TEST(Weight, CubicIsSmoothAtCutoffStandardIsNot)
{
  // cubic: w and w' vanish at re; standard: w' = -re/r^2 -> -1/re (a kink at the cutoff).
  const double h = 1e-6 * re;
  const double slope_cubic = (weight<WeightKind::cubic>(re - h, re) - 0.0) / h;
  const double slope_standard = (weight<WeightKind::standard>(re - h, re) - 0.0) / h;
  EXPECT_LT(std::fabs(slope_cubic) * re, 1e-9);
  EXPECT_NEAR(slope_standard * re, 1.0, 1e-5);
}
