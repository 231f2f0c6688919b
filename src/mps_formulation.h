/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_FORMULATION_H
#define LMP_MPS_FORMULATION_H

#include "pointers.h"

#include "mps_channel.h"
#include "mps_settings.h"
#include "mps_tally.h"

#include "kernel/material/material_law.h"
#include "kernel/math/exact_sum.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace LAMMPS_NS {

class FixMPSPlastic;
class FixMPSReference;
class MPSFamilies;
class MPSStepEstimator;

// body(f1, f2, ...) with each runtime flag as std::true_type or std::false_type: one
// instantiation of a loop per combination, chosen once per pass
template <class Body> inline void mps_dispatch(Body &&body)
{
  body();
}
template <class Body, class... Flags>
inline void mps_dispatch(Body &&body, bool first, Flags... rest)
{
  if (first)
    mps_dispatch([&](auto... t) { body(std::true_type{}, t...); }, rest...);
  else
    mps_dispatch([&](auto... t) { body(std::false_type{}, t...); }, rest...);
}

// What a formulation works on: the pair style's parts, set at init_style.
struct MPSModel {
  MPSSettings settings;
  const std::vector<mps::MaterialLaw> *laws;
  const int *type_material;
  const MPSFamilies *families;
  const MPSStepEstimator *estimator;
  FixMPSReference *ref;
  FixMPSPlastic *plastic; // null: elastic
  MPSForwarder *courier;
  bool keep_fields; // tensor: keep F and tau per atom (compute mps/strain, reference update)
  bool keep_steps;  // keep each particle's stable step (compute mps/strain step)
};

// What one force evaluation asks of a formulation's passes.
struct MPSPass {
  MPSTally tally;
  bool eflag = false, vflag = false;
  bool reuse = false;      // the coefficients of the frozen particles are those of the last pass
  bool skip_fixed = false; // no forces on the particles of the fixed group
  bool limit_due = false;  // offer each particle's stable step (MPSStepEstimator)
  const unsigned char *idle = nullptr; // per owned atom, 1: in free flight, not computed
  bool idle_particle(int i) const { return idle && idle[i]; }
};

// What the per-particle pass found on this rank: the running step estimate (when due), the
// largest |F_ab - delta_ab|^2 (with an updated reference) and the lowest atom that cannot go on.
struct MPSPassReport {
  double dt = INFINITY;
  double stretch = 1.0;
  tagint limit_tag = 0;
  double max_distortion2 = 0.0;
  tagint bad = 0;
  std::string message;
  int eroded = 0; // particles flagged for erosion (settings erode), on this rank
};

// One way of turning the families' motion into forces, a part of pair_style mps/elastoplastic.
// Virtual only per pass: inside each, the loops are templates over the dimension, the energy
// and virial flags, periodicity and plasticity (one instantiation per combination, so a scene
// pays only for what it uses).
class MPSFormulation : protected Pointers {
 public:
  MPSFormulation(LAMMPS *lmp, const MPSModel &m) : Pointers(lmp), model(m) {}
  ~MPSFormulation() override = default;

  // doubles per atom the widest forward communication sends
  virtual int forward_width() const = 0;
  virtual void grow(int nmax) = 0;
  // per-particle reference geometry after a family refresh; ok[i]: i's family can carry stress
  virtual void geometry(std::vector<char> &ok) = 0;
  // pass 1: per-particle stress and force coefficients of the owned particles, and whatever the
  // formulation communicates before the forces (pass.reuse: keep the coefficients of the
  // particles whose whole family is fixed)
  virtual MPSPassReport particles(const MPSPass &pass) = 0;
  // the coefficients to the ghosts, then pass 2: forces on the owned atoms
  virtual void forces(const MPSPass &pass) = 0;
  // F (3x3 row-major) and the Cauchy stress of owned atom i at the last force evaluation
  virtual void deformation_gradient(int i, double *F) const = 0;
  virtual void cauchy_stress(int i, double *sigma) const = 0;
  // the material deformation gradients the reference update takes (null: not kept)
  virtual const double *const *kept_deformation() const { return nullptr; }
  // The energy the formulation stores in the reference about to be replaced and not in the
  // material state (the hourglass penalty's: an update makes the current configuration its
  // rest state), per owned atom, handed to fix mps/plastic as dissipated work and heat; returns
  // this rank's sum.
  virtual mps::ExactSum release_reference_energy() { return {}; }
  // the largest stiffness index (mps::family_stiffness) of the owned particles' families as the
  // last refresh left them (0: the formulation's step limit does not depend on it)
  virtual double largest_family_stiffness() const { return 0.0; }
  // per owned atom, 1: eroded by the last pass 1 (settings erode; empty: none)
  virtual const std::vector<char> &eroding() const { return no_erosion; }
  // with keep_steps: the stable step owned atom i offered at the last force evaluation that
  // computed the running estimate (INFINITY: none, e.g. a detached particle)
  double particle_step(int i) const
  {
    return i < static_cast<int>(steps.size()) ? steps[i] : INFINITY;
  }
  virtual double memory_usage() const = 0;

  static std::unique_ptr<MPSFormulation> create(LAMMPS *lmp, const MPSModel &m);

 protected:
  MPSModel model;
  std::vector<char> no_erosion;
  std::vector<double> steps; // keep_steps: per owned atom, the step it offered
  // at a pass that computes the running estimate: start the per-particle record
  void start_steps(const MPSPass &pass, int nlocal)
  {
    if (model.keep_steps && pass.limit_due) steps.assign(nlocal, INFINITY);
  }
  // particle i offered stretch s over its scale and signal speed (keep_steps only)
  void record_step(int i, double scale, double speed, double s)
  {
    if (!steps.empty()) steps[i] = std::min(steps[i], s * scale / speed);
  }
};

} // namespace LAMMPS_NS

#endif
