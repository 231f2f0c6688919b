/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "compute_mps_strain.h"

#include "pair_mps_elastoplastic.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

// Column layout. 2D: exx eyy exy evol evm [sxx syy sxy szz]; 3D: exx eyy ezz exy exz eyz evol evm
// [sxx syy szz sxy sxz syz].
ComputeMPSStrain::ComputeMPSStrain(LAMMPS *lmp, int narg, char **arg)
    : Compute(lmp, narg, arg), pair(nullptr), with_stress(false), nmax(0), values(nullptr)
{
  for (int iarg = 3; iarg < narg; iarg++) {
    if (strcmp(arg[iarg], "stress") == 0)
      with_stress = true;
    else
      error->all(FLERR, "Unknown compute mps/strain keyword '{}'", arg[iarg]);
  }
  peratom_flag = 1;
  const int dim = domain->dimension;
  size_peratom_cols = (dim == 2 ? 5 : 8) + (with_stress ? (dim == 2 ? 4 : 6) : 0);
}

ComputeMPSStrain::~ComputeMPSStrain()
{
  memory->destroy(values);
}

void ComputeMPSStrain::init()
{
  pair = dynamic_cast<PairMPSElastoplastic *>(force->pair_match("mps/elastoplastic", 1));
  if (!pair) error->all(FLERR, "compute mps/strain requires pair_style mps/elastoplastic");
  if (pair->formulation() != PairMPSElastoplastic::Formulation::tensor)
    error->all(FLERR, "compute mps/strain needs the tensor formulation (pairwise is not "
                      "implemented yet)");
}

void ComputeMPSStrain::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    memory->destroy(values);
    nmax = atom->nmax;
    memory->create(values, nmax, size_peratom_cols, "mps/strain:values");
    array_atom = values;
  }
  const int dim = domain->dimension;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    double *v = values[i];
    for (int c = 0; c < size_peratom_cols; c++) v[c] = 0.0;
    if (!(mask[i] & groupbit)) continue;
    const double *F = pair->deformation_gradient(i);
    double E[3][3];
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        double s = 0.0;
        for (int k = 0; k < 3; k++) s += F[3 * k + a] * F[3 * k + b];
        E[a][b] = 0.5 * (s - (a == b ? 1.0 : 0.0));
      }
    const double tr = E[0][0] + E[1][1] + E[2][2];
    double dev2 = 0.0;
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        const double d = E[a][b] - (a == b ? tr / 3.0 : 0.0);
        dev2 += d * d;
      }
    const double evm = std::sqrt(2.0 / 3.0 * dev2);
    int c = 0;
    if (dim == 2) {
      v[c++] = E[0][0];
      v[c++] = E[1][1];
      v[c++] = E[0][1];
    } else {
      v[c++] = E[0][0];
      v[c++] = E[1][1];
      v[c++] = E[2][2];
      v[c++] = E[0][1];
      v[c++] = E[0][2];
      v[c++] = E[1][2];
    }
    v[c++] = tr;
    v[c++] = evm;
    if (with_stress) {
      const double *t = pair->kirchhoff_stress(i);
      const double J = dim == 2 ? F[0] * F[4] - F[1] * F[3]
                                : F[0] * (F[4] * F[8] - F[5] * F[7]) -
                                      F[1] * (F[3] * F[8] - F[5] * F[6]) +
                                      F[2] * (F[3] * F[7] - F[4] * F[6]);
      const double r = 1.0 / J;
      if (dim == 2) {
        v[c++] = t[0] * r;
        v[c++] = t[4] * r;
        v[c++] = t[1] * r;
        v[c++] = t[8] * r;
      } else {
        v[c++] = t[0] * r;
        v[c++] = t[4] * r;
        v[c++] = t[8] * r;
        v[c++] = t[1] * r;
        v[c++] = t[2] * r;
        v[c++] = t[5] * r;
      }
    }
  }
}

double ComputeMPSStrain::memory_usage()
{
  return (double)nmax * size_peratom_cols * sizeof(double);
}
