/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(mps/strain,ComputeMPSStrain);
// clang-format on
#else

#ifndef LMP_COMPUTE_MPS_STRAIN_H
#define LMP_COMPUTE_MPS_STRAIN_H

#include "compute.h"

namespace LAMMPS_NS {

// Per-atom Green-Lagrange strain E = (F^T F - I)/2 of the tensor formulation, its volumetric
// part tr(E) and von Mises equivalent, and optionally the Cauchy stress tau / J.
class ComputeMPSStrain : public Compute {
 public:
  ComputeMPSStrain(class LAMMPS *, int, char **);
  ~ComputeMPSStrain() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  class PairMPSElastoplastic *pair;
  bool with_stress;
  int nmax;
  double **values;
};

} // namespace LAMMPS_NS

#endif
#endif
