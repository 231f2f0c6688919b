/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_CONTACT_H
#define LMP_MPS_CONTACT_H

#include "pointers.h"

#include "mps_tally.h"

#include "kernel/interaction/bonding.h"
#include "kernel/interaction/contact.h"
#include "kernel/material/material_file.h"
#include "kernel/math/exact_sum.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// Contact between bodies, a part of pair_style mps/elastoplastic: the settings of every
// `pair_coeff I J contact ...` line, the law (mps::ContactLaw, src/kernel/contact.h) each type
// pair resolves to at init_one, the contact partners of the owned atoms in atom-ID order
// (deterministic sums on any decomposition), and the force loop over them.
class MPSContact : protected Pointers {
 public:
  // pair_coeff I J contact keywords
  struct Settings {
    bool set = false;
    int normal = 0;             // the normal law (mps::NormalLaws; keyword normal)
    double range = 1.0;         // contact distance / mean spacing
    double stiffness = 1.0;     // k_n / (E* l0^(d-2)), E* the harmonic mean of the moduli
    double zeta = 0.0;          // normal damping ratio
    double friction = 0.0;      // Coulomb coefficient
    double slip = 1.0;          // m/s
    double strength = 0.0;      // cohesive strength (Pa), 0: no adhesion
    bool tensile = false;       // strength: the smaller tensile strength of the two materials
    int criterion = 0;          // the bonding criterion (mps::BondingCriteria), instability
    double criterion_arg = 0.0; // its number, if it takes one
    double bond_range = 0.5;    // cohesive range / mean spacing
  };

  // the pairs the force loop saw, each counted once
  struct Counts {
    double touching = 0.0; // closer than the contact distance
    double bonded = 0.0;   // bonded by adhesion
    // the cohesive wells of the pairs that bonded in this evaluation, less those that unbonded:
    // the potential energy takes a well -F R / 2 (at most) the moment a pair bonds, which no
    // force feels (kernel/interaction/contact.h)
    mps::ExactSum wells;
  };

  explicit MPSContact(class LAMMPS *);
  ~MPSContact() override;

  void allocate(int ntypes);
  // pair_coeff ILO:IHI JLO:JHI contact ARGS; returns through setflag the type pairs it set
  void parse(int ilo, int ihi, int jlo, int jhi, int narg, char **arg, int **setflag);
  const Settings &settings(int i, int j) const { return table[i][j]; }
  // Every pair of types that can belong to different bodies needs its settings (else an error
  // naming the pair); sets needs_velocity and adhesion. Returns whether any pair is in contact.
  bool init(const class MPSBodies &bodies);
  // The law of types i and j (materials mi, mj, spacings li, lj) in dimension dim; logs it and
  // returns the reach of the pair (contact distance, plus the cohesive range with adhesion).
  double resolve(int i, int j, const mps::Material &mi, const mps::Material &mj, double li,
                 double lj, int dim);
  // contact partners of the owned atoms from a full list (its pairs of one body are dropped),
  // sorted by atom ID
  void refresh(class NeighList *list);
  // Forces on the owned atoms. interface_state (owned and ghost, or null without adhesion): the
  // plastic state rows (mps::plastic) the bonding criteria read; committed_state: the same rows
  // of the step before (whether a pair was bonded then). Returns the lowest atom ID of a pair
  // whose particles coincide (0: none), with the message for it.
  template <int D, bool EFLAG, bool VFLAG>
  tagint compute(const double *const *interface_state, const double *const *committed_state,
                 const MPSTally &t, Counts &counts, std::string &message) const;
  // The columns of the plastic state the criteria of the run read (forwarded to the ghosts):
  // the first and how many, from the criteria's own columns (set by init_one)
  int criterion_first() const { return column_first; }
  int criterion_count() const
  {
    return column_last >= column_first ? column_last - column_first + 1 : 0;
  }
  // whether pair_coeff I J's criterion needs a law with thermal softening (instability)
  bool needs_thermal_softening(int i, int j) const;
  // whether the pair of local atoms i and j (different bodies) is bonded, from their state rows
  bool bonded(const double *const *interface_state, int i, int j) const;
  // A body just created must not overlap another: the lowest ID of a newborn owned atom (born)
  // closer than the contact distance to a particle of another body (0: none), with the message
  tagint newborn_overlap(const std::vector<char> &born, std::string &message) const;
  // owned atom i's partners of other bodies within the contact distance, and its bonded pairs,
  // at the positions and states of the last force evaluation
  void count_pairs(const double *const *interface_state, int i, int &touching, int &bonds) const;
  const mps::ContactLaw &law_of(int itype, int jtype) const { return law[itype][jtype]; }
  // the contact partners of the last refresh: owned atom i has offset[i + 1] - offset[i]
  const std::vector<int> &partner_offsets() const { return offset; }

  bool needs_velocity = false; // damping or friction: ghost velocities
  bool adhesion = false;       // some pair bonds
  bool axis = false;           // axisymmetric bodies: forces per ring

 private:
  int ntypes = 0;
  Settings **table = nullptr;
  mps::ContactLaw **law = nullptr;
  const class MPSBodies *bodies = nullptr;
  std::vector<int> offset, partner; // partners of owned atom i: offset[i] .. [i+1]
  int column_first = 0, column_last = -1;
  void parse_criterion(Settings &c, int &iarg, int narg, char **arg);
  void next_criterion_number(Settings &c, int &iarg, int narg, char **arg, const std::string &name);
  // the larger of the two particles' values in the criterion's column of the plastic state
  static double criterion_value(const double *const *state, const mps::ContactLaw &lw, int i, int j)
  {
    const int col = lw.bond_column;
    return state[i][col] > state[j][col] ? state[i][col] : state[j][col];
  }
};

} // namespace LAMMPS_NS

#endif
