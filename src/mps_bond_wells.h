/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_BOND_WELLS_H
#define LMP_MPS_BOND_WELLS_H

#include "lmptype.h"
#include "mps_exact_sum.h"

#include "kernel/math/exact_sum.h"

#include <mpi.h>

namespace LAMMPS_NS {

// The cohesive wells of the pairs that bonded, less those that unbonded (compute pair
// mps/elastoplastic [8]): a pair takes its well, -F R / 2 at most, into the potential energy the
// moment it bonds, while no force changes (kernel/interaction/contact.h), so the run conserves
// kinetic + potential + plastic work + these wells. Each rank keeps its own exact sum; the
// global total is reduced at the force evaluation after one that changed it (a flag of the
// step's status reduction), so a run pays the collective only when pairs bond.
class MPSBondWells {
 public:
  // the wells of one contact evaluation at timestep step: a setup evaluates the last step again
  // (its plastic state is not committed yet) and sees the same pairs bond, so a second
  // evaluation of a step replaces that step's wells instead of adding to them
  void record(bigint step, const mps::ExactSum &wells)
  {
    if (step != last_step) {
      before += last;
      last_step = step;
    }
    last = wells;
    if (last.value() != 0.0) changed = true;
  }
  bool pending() const { return changed; }
  // collective: the exact sum over the ranks (the same bits on any number of ranks)
  void reduce(MPI_Comm world)
  {
    mps::ExactSum mine = before;
    mine += last;
    sum = mps_exact_sum(world, mine);
    changed = false;
  }
  double total() const { return sum; } // the last reduced value, on every rank

 private:
  mps::ExactSum before, last; // of the timesteps before the last one, and of the last one
  bigint last_step = -1;
  bool changed = false;
  double sum = 0.0;
};

} // namespace LAMMPS_NS

#endif
