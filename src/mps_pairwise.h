/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_PAIRWISE_H
#define LMP_MPS_PAIRWISE_H

#include "mps_formulation.h"

namespace LAMMPS_NS {

// The pairwise formulation, the paper's model (src/kernel/pairwise.h): per particle the
// volumetric strain from the bond strains and, with fix mps/plastic, the radial return of its
// deviatoric bond extensions (src/kernel/pairwise_plasticity.h); central pair forces from both
// ends' coefficients. Owns the number densities, theta and the coefficients per particle; the
// bonds' plastic extensions live with the families (FixMPSReference pair values).
class MPSPairwise : public MPSFormulation {
 public:
  MPSPairwise(LAMMPS *lmp, const MPSModel &m);
  ~MPSPairwise() override;

  int forward_width() const override { return 2; }
  void grow(int nmax) override;
  void geometry(std::vector<char> &ok) override;
  MPSPassReport particles(const MPSPass &pass) override;
  void forces(const MPSPass &pass) override;
  // the least-squares F of the family, and the virial stress of the pair forces on i over its
  // current volume J V_i: computed on demand, the force loop pays nothing for them
  void deformation_gradient(int i, double *F) const override;
  void cauchy_stress(int i, double *sigma) const override;
  double memory_usage() const override;

 private:
  // coefficient columns: c_vol, c_dev; with plasticity also theta and the return fraction delta
  enum Column : int { c_vol = 0, c_dev = 1, plastic_theta = 2, plastic_delta = 3 };
  int ncoef;
  int nmax = 0;
  double *n0 = nullptr;    // reference number density
  double *theta = nullptr; // volumetric strain
  double **coef = nullptr; // owned and ghost

  template <int D, bool EFLAG, bool PERIODIC, bool PLASTIC>
  MPSPassReport particle_pass(const MPSPass &pass);
  template <int D, bool VFLAG, bool PERIODIC, bool PLASTIC> void force_pass(const MPSPass &pass);
  template <int D> void least_squares_gradient(int i, double *F) const;
  template <int D> void virial_stress(int i, double *sigma) const;
  void detached_state(int i);
};

} // namespace LAMMPS_NS

#endif
