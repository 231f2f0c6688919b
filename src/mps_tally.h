/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_TALLY_H
#define LMP_MPS_TALLY_H

#include "kernel/discretisation/virial.h"

namespace LAMMPS_NS {

// Where the force loops of pair_style mps/elastoplastic (both formulations and contact) tally
// energy and virial: the pair style's accumulators and flags.
struct MPSTally {
  int eflag_global, eflag_atom, vflag_global, vflag_atom;
  double *energy; // eng_vdwl
  double *eatom;
  double *virial; // [6]
  double **vatom;

  void particle_energy(int i, double e) const
  {
    if (eflag_global) *energy += e;
    if (eflag_atom) eatom[i] += e;
  }
  // each pair is visited from both ends: half the pair virial per visit
  template <int D> void pair_virial(int i, const double *dx, const double *fij) const
  {
    double v[6];
    mps::half_pair_virial<D>(dx, fij, v);
    if (vflag_global)
      for (int n = 0; n < 6; n++) virial[n] += v[n];
    if (vflag_atom)
      for (int n = 0; n < 6; n++) vatom[i][n] += v[n];
  }
};

} // namespace LAMMPS_NS

#endif
