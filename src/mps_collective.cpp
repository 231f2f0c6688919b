/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "mps_collective.h"

#include "comm.h"
#include "error.h"
#include "lammps.h"

#include <climits>

using namespace LAMMPS_NS;

// in tagint (64 bits with LAMMPS_BIGBIG): the lowest ID, then the lowest rank that offered it
MPSLowest LAMMPS_NS::mps_lowest_tag(LAMMPS *lmp, tagint tag)
{
  const tagint mine = tag > 0 ? tag : MAXTAGINT;
  tagint lowest = 0;
  MPI_Allreduce(&mine, &lowest, 1, MPI_LMP_TAGINT, MPI_MIN, lmp->world);
  if (lowest == MAXTAGINT) return {0, 0};
  const int me = mine == lowest ? lmp->comm->me : INT_MAX;
  int rank = 0;
  MPI_Allreduce(&me, &rank, 1, MPI_INT, MPI_MIN, lmp->world);
  return {lowest, rank};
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
