/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "mps_axis.h"

#include "mps_collective.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "lammps.h"

using namespace LAMMPS_NS;

void LAMMPS_NS::mps_check_axisymmetric_deck(LAMMPS *lmp)
{
  Domain *domain = lmp->domain;
  Atom *atom = lmp->atom;
  Error *error = lmp->error;
  if (domain->xperiodic)
    error->all(FLERR, "Pair style mps/elastoplastic axisymmetric: x is the radius, it cannot be "
                      "periodic (boundary f or s in x; y, the axis, may be periodic)");
  if (domain->boxlo[0] != 0.0)
    error->all(
        FLERR,
        "Pair style mps/elastoplastic axisymmetric: the axis is x = 0, so the box must "
        "start there (its lower x bound is {:.6g}; boundary f or fs in x keeps it, fs letting "
        "the rim move out)",
        domain->boxlo[0]);
  if (!atom->rmass_flag)
    error->all(FLERR, "Pair style mps/elastoplastic axisymmetric needs per-atom masses (each "
                      "particle is a ring of mass rho 2 pi R l0^2): an atom style with them "
                      "(sphere), or 'fix property/atom rmass', and 'set ... mass'");
  tagint bad = 0;
  double at = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (!(atom->x[i][0] > 0.0) && (bad == 0 || atom->tag[i] < bad)) {
      bad = atom->tag[i];
      at = atom->x[i][0];
    }
  mps_collective_error(lmp, bad,
                       fmt::format("Pair style mps/elastoplastic axisymmetric: atom {} lies at x "
                                   "= {:.6g}, on or across the axis: every particle is a ring "
                                   "at x = r > 0 (start the lattice at x = l0/2)",
                                   bad, at));
  bad = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (!(atom->rmass[i] > 0.0) && (bad == 0 || atom->tag[i] < bad)) bad = atom->tag[i];
  mps_collective_error(lmp, bad,
                       fmt::format("Pair style mps/elastoplastic axisymmetric: atom {} has no "
                                   "mass: set each ring's mass, rho 2 pi x l0^2 ('set ... mass "
                                   "v_name' with an atom-style variable)",
                                   bad));
}
