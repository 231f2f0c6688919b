// Isotropic elastic constants of a kinematics (kinematics.h), and the wave speeds they imply.
#pragma once

#include "kernel/material/kinematics.h"

#include <cmath>

namespace mps {

struct ElasticConstants {
  double lambda; // first Lame constant of the law in force (plane-stress lambda* in plane stress)
  double mu;     // shear modulus
  double bulk;   // bulk modulus of the law's dimension: lambda + 2 mu / law_dimension
  double c_p;    // P-wave speed sqrt((lambda + 2 mu) / rho)
  double c_s;    // S-wave speed sqrt(mu / rho)
  double c_bar;  // bar speed sqrt(E / rho)
};

inline ElasticConstants elastic_constants(double E, double nu, double rho, Kinematics k)
{
  ElasticConstants c{};
  c.mu = E / (2.0 * (1.0 + nu));
  c.lambda = KinematicsTable::with_id(k, [&](auto t) { return decltype(t)::type::lambda(E, nu); });
  c.bulk = c.lambda + 2.0 * c.mu / law_dimension(k);
  c.c_p = std::sqrt((c.lambda + 2.0 * c.mu) / rho);
  c.c_s = std::sqrt(c.mu / rho);
  c.c_bar = std::sqrt(E / rho);
  return c;
}

} // namespace mps
