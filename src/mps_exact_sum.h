/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_EXACT_SUM_H
#define LMP_MPS_EXACT_SUM_H

#include "kernel/math/exact_sum.h"

#include <mpi.h>

namespace LAMMPS_NS {

// The exact sum over the ranks of the ranks' exact sums (collective): the same bits on any
// decomposition (kernel/math/exact_sum.h). sum is normalised in place.
double mps_exact_sum(MPI_Comm world, mps::ExactSum &sum);
// the same, leaving the total's words in total (on every rank)
void mps_exact_reduce(MPI_Comm world, mps::ExactSum &sum, mps::ExactSum &total);

} // namespace LAMMPS_NS

#endif
