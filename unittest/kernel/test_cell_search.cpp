// The per-point radius search of src/kernel/discretisation/cell_search.h against brute force: random points in
// 3D and in a plane (a grid one cell thick), radii from zero to beyond the cloud, a cell edge
// far below the radii (the grid then coarsens itself), and coincident points; every pair within
// a point's radius is visited exactly once from that point, and no other.

#include "kernel/discretisation/cell_search.h"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>
#include <vector>

namespace {

using Pairs = std::multiset<std::pair<int, int>>;

Pairs brute_force(const std::vector<std::vector<double>> &p, const std::vector<double> &rho)
{
  Pairs pairs;
  for (size_t a = 0; a < p.size(); a++)
    for (size_t b = 0; b < p.size(); b++) {
      if (a == b || !(rho[a] > 0.0)) continue;
      double r2 = 0.0;
      for (int d = 0; d < 3; d++) r2 += (p[b][d] - p[a][d]) * (p[b][d] - p[a][d]);
      if (r2 <= rho[a] * rho[a]) pairs.emplace(static_cast<int>(a), static_cast<int>(b));
    }
  return pairs;
}

Pairs searched(const std::vector<std::vector<double>> &p, const std::vector<double> &rho,
               double cell)
{
  std::vector<const double *> x;
  for (const auto &q : p) x.push_back(q.data());
  Pairs pairs;
  mps::search_within(static_cast<int>(p.size()), x.data(), rho.data(), cell,
                     [&](int a, int b, const double *dx) {
                       for (int d = 0; d < 3; d++) EXPECT_DOUBLE_EQ(dx[d], p[b][d] - p[a][d]);
                       pairs.emplace(a, b);
                     });
  return pairs;
}

void check(int n, bool planar, double cell, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), r(0.0, 0.6);
  std::vector<std::vector<double>> p(n, std::vector<double>(3));
  std::vector<double> rho(n);
  for (int a = 0; a < n; a++) {
    for (int d = 0; d < 3; d++) p[a][d] = (planar && d == 2) ? 0.25 : u(gen);
    rho[a] = a % 7 == 0 ? 0.0 : (a % 11 == 0 ? 5.0 : r(gen));
  }
  p[n - 1] = p[0]; // coincident points are partners of each other
  const Pairs expected = brute_force(p, rho), found = searched(p, rho, cell);
  EXPECT_EQ(found, expected);
  EXPECT_GT(expected.size(), static_cast<size_t>(n));
}

} // namespace

TEST(CellSearch, MatchesBruteForceIn3d)
{
  check(400, false, 0.2, 1);
}

TEST(CellSearch, MatchesBruteForceInAPlane)
{
  check(400, true, 0.15, 2);
}

TEST(CellSearch, CoarsensATooFineGrid)
{
  check(200, false, 1e-4, 3);
}

TEST(CellSearch, NothingToSearch)
{
  std::vector<double> rho;
  int visits = 0;
  mps::search_within(0, nullptr, rho.data(), 1.0, [&](int, int, const double *) { visits++; });
  EXPECT_EQ(visits, 0);
}
