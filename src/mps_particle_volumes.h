/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_PARTICLE_VOLUMES_H
#define LMP_MPS_PARTICLE_VOLUMES_H

#include "kernel/material/material_file.h"

#include <vector>

namespace LAMMPS_NS {

class LAMMPS;

// At the first setup, before the neighbour lists: stop on every rank when the particle
// volumes m / rho of a type add up to more than 1.5 times its bounding box grown by l0 (the
// density given as the mass), naming the type, its mass and the rule (collective).
void mps_check_particle_volumes(LAMMPS *lmp, bool axisymmetric,
                                const std::vector<mps::Material> &materials,
                                const int *type_material, const double *type_spacing);

} // namespace LAMMPS_NS

#endif
