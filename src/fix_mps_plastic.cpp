/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "fix_mps_plastic.h"

#include "error.h"

using namespace LAMMPS_NS;

FixMPSPlastic::FixMPSPlastic(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  error->all(FLERR, "fix mps/plastic is not implemented yet: the pair style is elastic only");
}
