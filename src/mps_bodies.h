/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_BODIES_H
#define LMP_MPS_BODIES_H

#include "atom.h"

namespace LAMMPS_NS {

// Which body a particle belongs to, a part of pair_style mps/elastoplastic: by type (pair_coeff
// I I file material body N, the default) or by molecule ID (pair_style keyword bodies molecule,
// so that any number of particles share one type per material). Families never cross bodies;
// contact acts between any two. Atoms of molecule ID 0 form one body in the molecule mode.
class MPSBodies {
 public:
  MPSBodies(const Atom *a, const int *const &types, bool molecule)
      : atom(a), type_body(types), by_molecule(molecule)
  {
  }

  // the body of local atom i (owned or ghost): its molecule ID, or its type's body
  tagint of(int i) const
  {
    return by_molecule ? atom->molecule[i] : static_cast<tagint>(type_body[atom->type[i]]);
  }
  bool same(int i, int j) const { return of(i) == of(j); }
  // whether particles of types ti and tj can belong to one body (be family partners)
  bool may_share(int ti, int tj) const { return by_molecule || type_body[ti] == type_body[tj]; }
  // whether they can belong to different bodies (touch)
  bool may_differ(int ti, int tj) const { return by_molecule || type_body[ti] != type_body[tj]; }
  bool molecule() const { return by_molecule; }
  int type_body_of(int t) const { return type_body[t]; }

 private:
  const Atom *atom;
  const int *const &type_body; // the pair style's, reallocated with the type count
  bool by_molecule;
};

} // namespace LAMMPS_NS

#endif
