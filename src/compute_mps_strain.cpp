/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "compute_mps_strain.h"

#include "fix_mps_plastic.h"
#include "pair_mps_elastoplastic.h"

#include "kernel/material/kinematics.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

// Columns follow the keywords: strain (2D exx eyy exy, 3D exx eyy ezz exy exz eyz), volumetric,
// vonmises, plastic (eps_p T), stress (2D sxx syy sxy szz, 3D sxx syy szz sxy sxz syz), partners
// (family size; 0: a detached particle), contact (touching and bonded pairs with other bodies),
// hoop (axisymmetric: the hoop strain E_tt and stress sigma_tt), step (the particle's stable
// step).
// Without any of the three strain keywords the columns start with strain volumetric vonmises.
ComputeMPSStrain::ComputeMPSStrain(LAMMPS *lmp, int narg, char **arg)
    : Compute(lmp, narg, arg), pair(nullptr), plastic(nullptr), nmax(0), values(nullptr)
{
  bool strain_chosen = false;
  for (int iarg = 3; iarg < narg; iarg++) {
    Group g;
    if (strcmp(arg[iarg], "strain") == 0)
      g = Group::strain;
    else if (strcmp(arg[iarg], "volumetric") == 0)
      g = Group::volumetric;
    else if (strcmp(arg[iarg], "vonmises") == 0)
      g = Group::vonmises;
    else if (strcmp(arg[iarg], "plastic") == 0)
      g = Group::plastic;
    else if (strcmp(arg[iarg], "stress") == 0)
      g = Group::stress;
    else if (strcmp(arg[iarg], "partners") == 0)
      g = Group::partners;
    else if (strcmp(arg[iarg], "contact") == 0)
      g = Group::contact;
    else if (strcmp(arg[iarg], "hoop") == 0)
      g = Group::hoop;
    else if (strcmp(arg[iarg], "step") == 0)
      g = Group::step;
    else
      error->all(FLERR, "Unknown compute mps/strain keyword '{}'", arg[iarg]);
    for (Group h : groups)
      if (h == g) error->all(FLERR, "compute mps/strain keyword '{}' given twice", arg[iarg]);
    strain_chosen |= g == Group::strain || g == Group::volumetric || g == Group::vonmises;
    groups.push_back(g);
  }
  if (!strain_chosen)
    groups.insert(groups.begin(), {Group::strain, Group::volumetric, Group::vonmises});
  peratom_flag = 1;
  size_peratom_cols = 0;
  for (Group g : groups) size_peratom_cols += width(g, domain->dimension);
}

ComputeMPSStrain::~ComputeMPSStrain()
{
  memory->destroy(values);
}

int ComputeMPSStrain::width(Group g, int dim)
{
  switch (g) {
  case Group::strain:
    return dim == 2 ? 3 : 6;
  case Group::plastic:
  case Group::contact:
  case Group::hoop:
    return 2;
  case Group::stress:
    return dim == 2 ? 4 : 6;
  default:
    return 1;
  }
}

void ComputeMPSStrain::init()
{
  pair = dynamic_cast<PairMPSElastoplastic *>(force->pair_match("mps/elastoplastic", 1));
  if (!pair) error->all(FLERR, "compute mps/strain requires pair_style mps/elastoplastic");
  plastic = nullptr;
  for (Group g : groups)
    if (g == Group::hoop && !mps::is_axisymmetric(pair->kinematics()))
      error->all(FLERR, "compute mps/strain keyword 'hoop' needs pair_style mps/elastoplastic "
                        "tensor axisymmetric");
  for (Group g : groups)
    if (g == Group::plastic) {
      const auto fixes = modify->get_fix_by_style("^mps/plastic$");
      if (fixes.empty())
        error->all(FLERR, "compute mps/strain keyword 'plastic' requires fix mps/plastic");
      plastic = dynamic_cast<FixMPSPlastic *>(fixes.front());
    }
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
  // component order of the symmetric tensors: diagonal first, then xy xz yz
  static constexpr int pairs2[4][2] = {{0, 0}, {1, 1}, {0, 1}, {2, 2}};
  static constexpr int pairs3[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  for (int i = 0; i < atom->nlocal; i++) {
    double *v = values[i];
    for (int c = 0; c < size_peratom_cols; c++) v[c] = 0.0;
    if (!(mask[i] & groupbit)) continue;
    double F[9];
    pair->deformation_gradient(i, F);
    double E[3][3];
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        double s = 0.0;
        for (int k = 0; k < 3; k++) s += F[3 * k + a] * F[3 * k + b];
        E[a][b] = 0.5 * (s - (a == b ? 1.0 : 0.0));
      }
    const double tr = E[0][0] + E[1][1] + E[2][2];
    int c = 0;
    for (Group g : groups) switch (g) {
      case Group::strain:
        if (dim == 2)
          for (int k = 0; k < 3; k++) v[c++] = E[pairs2[k][0]][pairs2[k][1]];
        else
          for (int k = 0; k < 6; k++) v[c++] = E[pairs3[k][0]][pairs3[k][1]];
        break;
      case Group::volumetric:
        v[c++] = tr;
        break;
      case Group::vonmises: {
        double dev2 = 0.0;
        for (int a = 0; a < 3; a++)
          for (int b = 0; b < 3; b++) {
            const double d = E[a][b] - (a == b ? tr / 3.0 : 0.0);
            dev2 += d * d;
          }
        v[c++] = std::sqrt(2.0 / 3.0 * dev2);
        break;
      }
      case Group::plastic:
        // the state of the step just computed (committed at its end_of_step)
        v[c++] = plastic->trial[i][mps::plastic::alpha];
        v[c++] = plastic->trial[i][mps::plastic::temperature];
        break;
      case Group::stress: {
        double s[9];
        pair->cauchy_stress(i, s);
        if (dim == 2)
          for (int k = 0; k < 4; k++) v[c++] = s[3 * pairs2[k][0] + pairs2[k][1]];
        else
          for (int k = 0; k < 6; k++) v[c++] = s[3 * pairs3[k][0] + pairs3[k][1]];
        break;
      }
      case Group::partners:
        v[c++] = pair->partners(i);
        break;
      case Group::contact: {
        int touching, bonded;
        pair->contact_pairs(i, touching, bonded);
        v[c++] = touching;
        v[c++] = bonded;
        break;
      }
      case Group::hoop: {
        double s[9];
        pair->cauchy_stress(i, s);
        v[c++] = E[2][2];
        v[c++] = s[8];
        break;
      }
      case Group::step: {
        // a particle that offered none (detached, never computed) bounds nothing: 0
        const double dt = pair->particle_step(i);
        v[c++] = std::isfinite(dt) ? dt : 0.0;
        break;
      }
      }
  }
}

bool ComputeMPSStrain::reports_step() const
{
  for (Group g : groups)
    if (g == Group::step) return true;
  return false;
}

double ComputeMPSStrain::memory_usage()
{
  return (double)nmax * size_peratom_cols * sizeof(double);
}
