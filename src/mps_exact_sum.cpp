/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "mps_exact_sum.h"

#include <cstdint>

using namespace LAMMPS_NS;

void LAMMPS_NS::mps_exact_reduce(MPI_Comm world, mps::ExactSum &sum, mps::ExactSum &total)
{
  total.clear();
  // normalised digits are below 2^32: no sum over up to 2^31 ranks overflows an int64
  MPI_Allreduce(sum.words().data(), total.words().data(), mps::ExactSum::WORDS, MPI_INT64_T,
                MPI_SUM, world);
}

double LAMMPS_NS::mps_exact_sum(MPI_Comm world, mps::ExactSum &sum)
{
  mps::ExactSum total;
  mps_exact_reduce(world, sum, total);
  return total.value();
}
