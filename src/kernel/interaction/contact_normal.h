// Normal laws of contact: the repulsion of two particles of different bodies closer than the
// contact distance d_c, as a magnitude (positive = repulsive) and a stored energy. A normal law
// is a struct with name (its keyword, pair_coeff ... contact normal NAME) and force(law, r,
// energy); adding one is a struct and a line in NormalLaws.
#pragma once

#include "kernel/interaction/contact_law.h"
#include "kernel/model_table.h"

#include <cmath>

namespace mps {

// Repulsion f = k d_c (d_c / r - 1) for r < d_c: linear at small overlap, and unbounded as
// r -> 0, so no impact speed pushes particles through each other. Returns the magnitude
// (positive = repulsive) and the stored energy.
inline double penalty_force(const ContactLaw &c, double r, double &energy)
{
  if (r >= c.distance) {
    energy = 0.0;
    return 0.0;
  }
  const double dc = c.distance;
  energy = c.stiffness * dc * (dc * std::log(dc / r) - (dc - r));
  return c.stiffness * dc * (dc / r - 1.0);
}

struct PenaltyNormal {
  static constexpr const char *name = "penalty";
  static double force(const ContactLaw &c, double r, double &energy)
  {
    return penalty_force(c, r, energy);
  }
};

// Hooke's linear spring f = k (d_c - r), energy k (d_c - r)^2 / 2: the small-overlap limit of the
// penalty, as in granular contact. It is bounded as r -> 0, so a fast enough impact can push
// particles through each other: for soft, slow contact only.
struct HookeNormal {
  static constexpr const char *name = "hooke";
  static double force(const ContactLaw &c, double r, double &energy)
  {
    if (r >= c.distance) {
      energy = 0.0;
      return 0.0;
    }
    const double overlap = c.distance - r;
    energy = 0.5 * c.stiffness * overlap * overlap;
    return c.stiffness * overlap;
  }
};

using NormalLaws = ModelTable<PenaltyNormal, HookeNormal>;

// the normal force magnitude and energy of the pair's law
inline double normal_force(const ContactLaw &c, double r, double &energy)
{
  return NormalLaws::with_index(c.normal,
                                [&](auto law) { return decltype(law)::type::force(c, r, energy); });
}

} // namespace mps
