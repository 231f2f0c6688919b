/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_TENSOR_H
#define LMP_MPS_TENSOR_H

#include "mps_formulation.h"
#include "mps_transition.h"

namespace LAMMPS_NS {

// The tensor (corrected MPS) formulation (src/kernel/discretisation/tensor.h): per particle the
// deformation gradient from the family, the stress of the material law (neo-Hookean, or J2 with
// the state of fix mps/plastic), and the force coefficients B = V P A - k F and k, forwarded to
// the ghosts; then the pair forces of the owned atoms (in axisymmetry with the mirror images of
// the partners near the axis, and each ring's hoop force). Owns the inverse shape tensors,
// hourglass stiffnesses, the coefficients and (when something reads them) F and tau per particle.
class MPSTensor : public MPSFormulation {
 public:
  MPSTensor(LAMMPS *lmp, const MPSModel &m);
  ~MPSTensor() override;

  int forward_width() const override { return ncoef; }
  void grow(int nmax) override;
  void geometry(std::vector<char> &ok) override;
  MPSPassReport particles(const MPSPass &pass) override;
  void forces(const MPSPass &pass) override;
  void deformation_gradient(int i, double *F) const override;
  void cauchy_stress(int i, double *sigma) const override;
  const double *const *kept_deformation() const override { return defgrad; }
  const std::vector<char> &eroding() const override { return eroded; }
  double largest_family_stiffness() const override;
  mps::ExactSum release_reference_energy() override;
  double memory_usage() const override;

 private:
  int ncoef; // D * D + 1: B row-major, then k; axisymmetric: then k F (4)
  int nmax = 0;
  double **shape_inv = nullptr; // A_i, 3x3 row-major
  double *hg_stiffness = nullptr;
  double *family_stiffness = nullptr; // mps::family_stiffness of each owned particle
  double **defgrad = nullptr;         // material F (keep_fields only)
  double **kirchhoff = nullptr;       // tau (keep_fields only)
  double **coef = nullptr;            // owned and ghost
  double *hoop = nullptr;             // axisymmetric: the radial hoop force of each owned ring
  std::vector<char> eroded;           // owned: flagged by the last pass 1 (settings erode)
  MPSTransition transition;           // the correction where the spacing changes in a body

  // pass 1 for kinematics Kin (mps::KinematicsTable)
  template <class Kin, bool EFLAG, bool PERIODIC, bool PLASTIC>
  MPSPassReport particle_pass(const MPSPass &pass);
  template <int D, bool VFLAG, bool PERIODIC, bool AXIS> void force_pass(const MPSPass &pass);
  void detached_state(int i);
  template <int D> static bool crushed(const mps::Mat<D> &F, double s);
  // F fref of particle i (fref: the reference's own deformation; identity without updates), and
  // the largest |F_ab - delta_ab|^2 of the pass
  mps::Mat<3> material_gradient(int i, const mps::Mat<3> &F, double &max_distortion2) const;
  template <int D> void report_inverted(int i, const mps::Mat<D> &F, MPSPassReport &r) const;
  template <int D, bool PERIODIC, bool AXIS> mps::ExactSum release_pass();
  // the inverse shape tensor of particle i, and its hourglass energy at F
  template <int D> mps::Mat<D> inverse_shape(int i) const;
  template <int D>
  double hourglass_energy(int i, const mps::Mat<D> &A, const mps::Mat<D> &F, double sum_wx2) const;
};

} // namespace LAMMPS_NS

#endif
