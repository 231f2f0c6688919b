/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "mps_particle_volumes.h"

#include "mps_axis.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "lammps.h"

#include <cmath>
#include <vector>

using namespace LAMMPS_NS;

// The particles of a type, as the families are built from them, cannot fill more than the box
// around them grown by one spacing on each axis. A mass far too large (the density given as the
// mass, without the l0^d factor) would make l0, re and the ghost cutoff larger than the body, and
// LAMMPS would stop later in its neighbour bins ("box size << cutoff") without naming the cause:
// catch it here, before the neighbour lists, on every rank. A block of particles with the right
// mass fills exactly that region, a jittered or curved body less; factor 1.5 leaves room for odd
// packings.
void LAMMPS_NS::mps_check_particle_volumes(LAMMPS *lmp, bool axisymmetric,
                                           const std::vector<mps::Material> &mat,
                                           const int *type_material, const double *type_spacing)
{
  Atom *atom = lmp->atom;
  MPI_Comm world = lmp->world;
  const int ntypes = atom->ntypes, dim = lmp->domain->dimension;
  std::vector<double> volume_sum(ntypes + 1, 0.0), lo(3 * (ntypes + 1), INFINITY),
      hi(3 * (ntypes + 1), -INFINITY);
  std::vector<bigint> count(ntypes + 1, 0);
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[t];
    volume_sum[t] +=
        mps_planar_measure(axisymmetric, m / mat[type_material[t]].density, atom->x[i][0]);
    count[t]++;
    for (int a = 0; a < dim; a++) {
      lo[3 * t + a] = MIN(lo[3 * t + a], atom->x[i][a]);
      hi[3 * t + a] = MAX(hi[3 * t + a], atom->x[i][a]);
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, volume_sum.data(), ntypes + 1, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(MPI_IN_PLACE, count.data(), ntypes + 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(MPI_IN_PLACE, lo.data(), 3 * (ntypes + 1), MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(MPI_IN_PLACE, hi.data(), 3 * (ntypes + 1), MPI_DOUBLE, MPI_MAX, world);
  for (int t = 1; t <= ntypes; t++) {
    if (count[t] == 0) continue;
    const double l0 = type_spacing[t];
    double region = 1.0;
    for (int a = 0; a < dim; a++) region *= hi[3 * t + a] - lo[3 * t + a] + l0;
    if (volume_sum[t] <= 1.5 * region) continue;
    const auto &m = mat[type_material[t]];
    lmp->error->all(
        FLERR,
        "Type {} (material {}): the particle volumes m/rho of its {} particles add up to "
        "{:.6g}, {:.3g} times the {:.6g} of the region they occupy (their bounding box "
        "grown by l0 = (m/rho)^(1/{}) = {:.6g}): the {} too large. The mass of a particle "
        "is rho * l0^{} (rho {:.6g} from the material file, l0 the lattice spacing), not "
        "the density",
        t, m.name, count[t], volume_sum[t], volume_sum[t] / region, region, dim, l0,
        atom->rmass ? "per-atom masses are" : fmt::format("mass {:.6g} is", atom->mass[t]), dim,
        m.density);
  }
}
