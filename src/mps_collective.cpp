/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "mps_collective.h"

#include "comm.h"
#include "error.h"
#include "lammps.h"

#include <climits>

using namespace LAMMPS_NS;

MPSLowest LAMMPS_NS::mps_lowest_tag(LAMMPS *lmp, tagint tag)
{
  int mine[2] = {tag > 0 ? static_cast<int>(tag) : INT_MAX, lmp->comm->me}, first[2];
  MPI_Allreduce(mine, first, 1, MPI_2INT, MPI_MINLOC, lmp->world);
  return {first[0] == INT_MAX ? 0 : static_cast<tagint>(first[0]), first[1]};
}

void LAMMPS_NS::mps_collective_error(LAMMPS *lmp, tagint bad_tag, const std::string &message)
{
  const auto first = mps_lowest_tag(lmp, bad_tag);
  if (first.tag == 0) return;
  std::string text = lmp->comm->me == first.rank ? message : std::string();
  int len = static_cast<int>(text.size());
  MPI_Bcast(&len, 1, MPI_INT, first.rank, lmp->world);
  text.resize(len);
  MPI_Bcast(&text[0], len, MPI_CHAR, first.rank, lmp->world);
  lmp->error->all(FLERR, text);
}
