/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "mps_formulation.h"

#include "mps_pairwise.h"
#include "mps_tensor.h"

using namespace LAMMPS_NS;

std::unique_ptr<MPSFormulation> MPSFormulation::create(LAMMPS *lmp, const MPSModel &m)
{
  if (m.settings.tensor()) return std::unique_ptr<MPSFormulation>(new MPSTensor(lmp, m));
  return std::unique_ptr<MPSFormulation>(new MPSPairwise(lmp, m));
}
