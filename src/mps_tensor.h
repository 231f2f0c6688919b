/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_TENSOR_H
#define LMP_MPS_TENSOR_H

#include "mps_formulation.h"

namespace LAMMPS_NS {

// The tensor (corrected MPS) formulation (src/kernel/tensor.h): per particle the deformation
// gradient from the family, the stress of the material law (neo-Hookean, or J2 with the state
// of fix mps/plastic), and the force coefficients B = V P A - k F and k, forwarded to the
// ghosts; then the pair forces of the owned atoms. Owns the inverse shape tensors, hourglass
// stiffnesses, the coefficients and (when something reads them) F and tau per particle.
class MPSTensor : public MPSFormulation {
 public:
  MPSTensor(LAMMPS *lmp, const MPSModel &m);
  ~MPSTensor() override;

  int forward_width() const override { return ncoef; }
  void grow(int nmax) override;
  void geometry(std::vector<char> &ok) override;
  MPSPassReport particles(const MPSTally &tally, bool eflag, bool reuse) override;
  void forces(const MPSTally &tally, bool vflag, bool skip_fixed) override;
  void deformation_gradient(int i, double *F) const override;
  void cauchy_stress(int i, double *sigma) const override;
  const double *const *kept_deformation() const override { return defgrad; }
  double memory_usage() const override;

 public:
  const std::vector<char> &eroding() const override { return eroded; }

 private:
  int ncoef; // D * D + 1: B row-major, then k
  int nmax = 0;
  double **shape_inv = nullptr; // A_i, 3x3 row-major
  double *hg_stiffness = nullptr;
  double **defgrad = nullptr;   // material F (keep_fields only)
  double **kirchhoff = nullptr; // tau (keep_fields only)
  double **coef = nullptr;      // owned and ghost
  std::vector<char> eroded;     // owned: flagged by the last pass 1 (settings erode)

  template <int D, bool EFLAG, bool PERIODIC, bool PLASTIC, bool PLANE_STRESS>
  MPSPassReport particle_pass(const MPSTally &tally, bool reuse);
  template <int D, bool VFLAG, bool PERIODIC>
  void force_pass(const MPSTally &tally, bool skip_fixed);
  void detached_state(int i);
  template <int D> static bool crushed(const mps::Mat<D> &F, double s);
  template <int D> double material_jacobian(int i, const mps::Mat<D> &F) const;
};

} // namespace LAMMPS_NS

#endif
