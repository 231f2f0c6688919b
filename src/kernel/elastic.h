// Isotropic elastic constants for the three kinematic modes, and the wave speeds they imply.
#pragma once

#include <cmath>

namespace mps {

enum class Kinematics { plane_stress, plane_strain, three_d };

inline const char *kinematics_name(Kinematics k)
{
  switch (k) {
  case Kinematics::plane_stress:
    return "plane_stress";
  case Kinematics::plane_strain:
    return "plane_strain";
  default:
    return "3d";
  }
}

// Dimension of the constitutive law: plane stress is a 2D law, plane strain embeds in 3D.
inline int law_dimension(Kinematics k)
{
  return k == Kinematics::plane_stress ? 2 : 3;
}
inline int space_dimension(Kinematics k)
{
  return k == Kinematics::three_d ? 3 : 2;
}

struct ElasticConstants {
  double lambda; // first Lame constant of the law in force (plane-stress lambda* in plane stress)
  double mu;     // shear modulus
  double bulk;   // bulk modulus of the law's dimension: lambda + 2 mu / law_dimension
  double c_p;    // P-wave speed sqrt((lambda + 2 mu) / rho)
  double c_s;    // S-wave speed sqrt(mu / rho)
  double c_bar;  // bar speed sqrt(E / rho)
};

// The paper's eq. 2 (nu E / ((1+nu)(1-nu))) is the plane-stress lambda; plane strain and 3D use
// nu E / ((1+nu)(1-2 nu)).
inline ElasticConstants elastic_constants(double E, double nu, double rho, Kinematics k)
{
  ElasticConstants c{};
  c.mu = E / (2.0 * (1.0 + nu));
  if (k == Kinematics::plane_stress)
    c.lambda = nu * E / ((1.0 + nu) * (1.0 - nu));
  else
    c.lambda = nu * E / ((1.0 + nu) * (1.0 - 2.0 * nu));
  c.bulk = c.lambda + 2.0 * c.mu / law_dimension(k);
  c.c_p = std::sqrt((c.lambda + 2.0 * c.mu) / rho);
  c.c_s = std::sqrt(c.mu / rho);
  c.c_bar = std::sqrt(E / rho);
  return c;
}

} // namespace mps
