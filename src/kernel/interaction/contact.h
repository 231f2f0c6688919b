// Contact between particles of different bodies, composed from small parts in the manner of
// LAMMPS's GRANULAR sub-models: the normal law (contact_normal.h), damping, Coulomb friction and
// adhesion (a cohesive force once the bonding rule holds, bonding.h). All act along the line of
// centres or in the tangent plane of the pair; forces are on particle i, with e = x_ij / r
// pointing from i to j and dv = v_j - v_i.
#pragma once

#include "kernel/interaction/contact_law.h"
#include "kernel/interaction/contact_normal.h"

#include <cmath>

namespace mps {

// Linear-softening cohesion of a bonded pair: peak force at r = d_c, zero at d_c + range. The
// energy is the work of that force from r to the end of the range: -F R / 2 at d_c, and the
// same constant inside d_c, where the penalty alone acts, so that it is continuous.
inline double cohesive_force(const ContactLaw &c, double r, double &energy)
{
  const double s = r - c.distance;
  if (c.bond_force <= 0.0 || s >= c.bond_range) {
    energy = 0.0;
    return 0.0;
  }
  if (s < 0.0) {
    energy = -0.5 * c.bond_force * c.bond_range;
    return 0.0;
  }
  const double fr = 1.0 - s / c.bond_range;
  energy = -0.5 * c.bond_force * c.bond_range * fr * fr;
  return c.bond_force * fr;
}

// Total contact force on i. indicator: the larger of the two particles' values of the bonding
// criterion (bonded()). dv enters the force only with damping or friction.
template <int D>
inline void contact_force(const ContactLaw &c, const double *dx, const double *dv, double r,
                          double indicator, double *f, double &energy)
{
  double e[D];
  for (int a = 0; a < D; a++) e[a] = dx[a] / r;
  double en = 0.0;
  double fn = normal_force(c, r, en); // repulsive magnitude
  energy = en;
  if (bonded(c, indicator)) {
    double ec;
    fn -= cohesive_force(c, r, ec);
    energy += ec;
  }
  double vn = 0.0;
  for (int a = 0; a < D; a++) vn += dv[a] * e[a];
  const bool touching = r < c.distance;
  // damping only while touching (r < d_c), so it cannot hold bodies together once they have
  // parted (while touching, it can exceed the penalty of a fast separation); without damping
  // the velocities do not enter at all (0 * vn is NaN for a NaN velocity)
  const double fd = touching && c.damping > 0.0 ? c.damping * vn : 0.0;
  for (int a = 0; a < D; a++) f[a] = (-fn + fd) * e[a];
  if (touching && c.friction > 0.0 && fn > 0.0) {
    double vt[D], vt2 = 0.0;
    for (int a = 0; a < D; a++) {
      vt[a] = dv[a] - vn * e[a];
      vt2 += vt[a] * vt[a];
    }
    const double scale = c.friction * fn / std::fmax(std::sqrt(vt2), c.slip_speed);
    for (int a = 0; a < D; a++) f[a] += scale * vt[a];
  }
}

// The contact of two rings of an axisymmetric section, from the planar force f (per unit length)
// and energy e of the pair: the rings touch along a circle of radius rbar = (xi + xj) / 2, so both
// scale by 2 pi rbar; the circle's length changes with x_i, which adds -dE/dx_i = -pi e along x.
template <int D> inline void ring_contact(double xi, double xj, double *f, double &e)
{
  const double length = 3.14159265358979323846 * (xi + xj);
  for (int a = 0; a < D; a++) f[a] *= length;
  f[0] -= 3.14159265358979323846 * e;
  e *= length;
}

} // namespace mps
