// Virial of a pair force visited from both ends: each visit tallies half of -dx (x) f_ij, in
// LAMMPS's order xx yy zz xy xz yz. Pure kernel: no LAMMPS dependency.
#pragma once

namespace mps {

template <int D> inline void half_pair_virial(const double *dx, const double *fij, double *v)
{
  const double fx = fij[0], fy = fij[1], fz = D == 3 ? fij[D - 1] : 0.0;
  const double delx = -dx[0], dely = -dx[1], delz = D == 3 ? -dx[D - 1] : 0.0;
  v[0] = 0.5 * delx * fx;
  v[1] = 0.5 * dely * fy;
  v[2] = 0.5 * delz * fz;
  v[3] = 0.5 * delx * fy;
  v[4] = 0.5 * delx * fz;
  v[5] = 0.5 * dely * fz;
}

} // namespace mps
