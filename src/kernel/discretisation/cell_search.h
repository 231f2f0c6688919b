/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef MPS_KERNEL_CELL_SEARCH_H
#define MPS_KERNEL_CELL_SEARCH_H

#include <algorithm>
#include <cmath>
#include <vector>

namespace mps {

// The points within a radius of their own around each point, by a uniform grid of cells: for
// every point a with rho[a] > 0, visit(a, b, dx) for every b != a with |x_b - x_a| <= rho[a],
// dx = x_b - x_a. A neighbour list has one cutoff for all points; here a point stretched along
// some direction searches as far as its stretch needs, and the others stay cheap. cell: the
// edge of a cell (the smallest radius of interest), grown if the grid would hold far more cells
// than points.
template <class Visit>
void search_within(int n, const double *const *x, const double *rho, double cell, Visit &&visit)
{
  if (n <= 0) return;
  double lo[3], hi[3];
  for (int d = 0; d < 3; d++) lo[d] = hi[d] = x[0][d];
  for (int a = 1; a < n; a++)
    for (int d = 0; d < 3; d++) {
      lo[d] = std::min(lo[d], x[a][d]);
      hi[d] = std::max(hi[d], x[a][d]);
    }
  long long count[3];
  auto cells = [&]() {
    for (int d = 0; d < 3; d++) count[d] = static_cast<long long>((hi[d] - lo[d]) / cell) + 1;
    return count[0] * count[1] * count[2];
  };
  while (cells() > 8LL * n + 64) cell *= 1.5;

  auto index = [&](int d, double v) {
    const long long c = static_cast<long long>((v - lo[d]) / cell);
    return std::min(std::max(c, 0LL), count[d] - 1);
  };
  std::vector<int> head(static_cast<size_t>(count[0] * count[1] * count[2]), -1), next(n, -1);
  for (int a = n - 1; a >= 0; a--) {
    const long long c =
        (index(2, x[a][2]) * count[1] + index(1, x[a][1])) * count[0] + index(0, x[a][0]);
    next[a] = head[c];
    head[c] = a;
  }

  for (int a = 0; a < n; a++) {
    const double r = rho[a];
    if (!(r > 0.0)) continue;
    long long from[3], to[3];
    for (int d = 0; d < 3; d++) {
      from[d] = index(d, x[a][d] - r);
      to[d] = index(d, x[a][d] + r);
    }
    for (long long cz = from[2]; cz <= to[2]; cz++)
      for (long long cy = from[1]; cy <= to[1]; cy++)
        for (long long cx = from[0]; cx <= to[0]; cx++)
          for (int b = head[(cz * count[1] + cy) * count[0] + cx]; b >= 0; b = next[b]) {
            if (b == a) continue;
            const double dx[3] = {x[b][0] - x[a][0], x[b][1] - x[a][1], x[b][2] - x[a][2]};
            if (dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2] <= r * r) visit(a, b, dx);
          }
  }
}

} // namespace mps

#endif
