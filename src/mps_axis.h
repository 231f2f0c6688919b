/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_AXIS_H
#define LMP_MPS_AXIS_H

namespace LAMMPS_NS {

class LAMMPS;

// What the axisymmetric kinematics asks of a deck (pair_style mps/elastoplastic tensor
// axisymmetric): a 2D box whose x = r axis starts at the axis x = 0 and is not periodic,
// per-atom masses (each particle is a ring, of mass rho 2 pi R A), and every atom at x > 0.
// Stops with an error naming the box bound, the atom style or the lowest atom ID at x <= 0, on
// every rank (collective).
void mps_check_axisymmetric_deck(LAMMPS *lmp);

// The planar measure of a particle of volume V at radius x: V itself, or in axisymmetry its
// section's area V / (2 pi x), from which the spacing l0 follows
inline double mps_planar_measure(bool axis, double volume, double x)
{
  return axis ? volume / (2.0 * 3.14159265358979323846 * x) : volume;
}

} // namespace LAMMPS_NS

#endif
