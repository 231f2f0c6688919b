// The order in which a particle's partners are summed (kernel/discretisation/partner_order.h):
// by atom ID, and periodic images of one atom by their coordinates, whatever order the
// neighbour list gave them in. Sorting on the ID alone left two images of one atom in the list's
// order, which depends on the decomposition: the sum over them then changed in its last bits.
#include "kernel/discretisation/partner_order.h"

#include <gtest/gtest.h>

#include <vector>

TEST(PartnerOrder, PeriodicImagesOfOneAtomTakeOneOrder)
{
  // local atoms: 0 the particle, 1-2 two images of atom 7 (a box 4 wide), 3 atom 5, 4 atom 9
  const long tags[] = {1, 7, 7, 5, 9};
  const double xs[5][3] = {{0, 0, 0}, {1.5, 0, 0}, {-2.5, 0, 0}, {0.5, 0.5, 0}, {0, 1, 0}};
  const double *x[5] = {xs[0], xs[1], xs[2], xs[3], xs[4]};
  std::vector<int> a = {1, 2, 3, 4}, b = {4, 2, 3, 1}, c = {2, 1, 4, 3};
  mps::order_partners(tags, x, a.data(), a.data() + a.size());
  mps::order_partners(tags, x, b.data(), b.data() + b.size());
  mps::order_partners(tags, x, c.data(), c.data() + c.size());
  const std::vector<int> expect = {3, 2, 1, 4}; // atom 5, atom 7 at -2.5 then at 1.5, atom 9
  EXPECT_EQ(a, expect);
  EXPECT_EQ(b, expect);
  EXPECT_EQ(c, expect);
}

TEST(PartnerOrder, ImagesDifferingInTheLastAxis)
{
  const int tags[] = {3, 3, 3};
  const double xs[3][3] = {{1, 2, 4}, {1, 2, -4}, {1, -2, 0}};
  const double *x[3] = {xs[0], xs[1], xs[2]};
  std::vector<int> a = {0, 1, 2}, b = {2, 0, 1};
  mps::order_partners(tags, x, a.data(), a.data() + 3);
  mps::order_partners(tags, x, b.data(), b.data() + 3);
  EXPECT_EQ(a, (std::vector<int>{2, 1, 0}));
  EXPECT_EQ(b, a);
}
