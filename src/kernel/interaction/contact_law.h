// The resolved contact law of a pair of types: the constants of its normal law (chosen by
// keyword, contact_normal.h), damping, Coulomb friction and adhesion with its bonding rule.
#pragma once

namespace mps {

struct ContactLaw {
  int normal = 0;          // the normal law: its position in NormalLaws (contact_normal.h)
  double distance = 0.0;   // contact distance d_c: particles closer than this repel
  double stiffness = 0.0;  // k_n, force per overlap (per unit thickness in 2D)
  double damping = 0.0;    // gamma_n = 2 zeta sqrt(m_eff k_n), force per normal speed
  double friction = 0.0;   // Coulomb coefficient
  double slip_speed = 1.0; // regularisation of Coulomb friction below this sliding speed
  double bond_force = 0.0; // peak cohesive force of a bonded pair (0: no adhesion)
  double bond_range = 0.0; // separation beyond d_c over which the cohesion softens to zero
  // the bonding criterion: a pair bonds once the larger of its two particles' values in column
  // bond_column of the plastic state (plastic_state.h) reaches bond_threshold
  int bond_column = 0;
  double bond_threshold = 0.0;
};

// Whether an interface pair is bonded, from the larger of its particles' criterion values.
inline bool bonded(const ContactLaw &c, double indicator)
{
  return c.bond_force > 0.0 && indicator >= c.bond_threshold;
}

} // namespace mps
