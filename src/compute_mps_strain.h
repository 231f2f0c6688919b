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

#include <vector>

namespace LAMMPS_NS {

// Per-atom Green-Lagrange strain E = (F^T F - I)/2, its volumetric part tr(E) and von Mises
// equivalent, the plastic state of fix mps/plastic and the Cauchy stress, in column groups
// chosen by keyword (both formulations: the pair style provides F and the stress), the size
// of each particle's family (0: detached), in axisymmetry the hoop strain and stress, and the
// stable time step each particle's own estimate allows.
class ComputeMPSStrain : public Compute {
 public:
  ComputeMPSStrain(class LAMMPS *, int, char **);
  ~ComputeMPSStrain() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;
  // whether the particles' stable steps are a column (the pair style keeps them then)
  bool reports_step() const;

 private:
  enum class Group { strain, volumetric, vonmises, plastic, stress, partners, contact, hoop, step };
  std::vector<Group> groups;
  class PairMPSElastoplastic *pair;
  class FixMPSPlastic *plastic;
  int nmax;
  double **values;
  static int width(Group g, int dim);
};

} // namespace LAMMPS_NS

#endif
#endif
