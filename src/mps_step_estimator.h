/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_STEP_ESTIMATOR_H
#define LMP_MPS_STEP_ESTIMATOR_H

#include "pointers.h"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace LAMMPS_NS {

// The stable time step of pair_style mps/elastoplastic: the setup estimate min l0 / (c + v),
// the linear limit 2 / omega_max measured once on the particles as set up (it scales every
// estimate), the running estimate the force loops offer particle by particle, the warning when
// the time step exceeds it, and what fix mps/dt reads (doc/stability.md).
class MPSStepEstimator : protected Pointers {
 public:
  struct Limit {
    double dt;
    double stretch; // smallest principal stretch of the particle that sets dt
    tagint tag;
  };

  explicit MPSStepEstimator(LAMMPS *lmp) : Pointers(lmp) {}

  // c of each type (the fastest wave the discrete model carries) and the spacings l0 per type
  void init(std::vector<double> wave_speed, const double *type_spacing);
  // at a run's setup: the estimate with the fastest particle, whether fix mps/dt sets the step,
  // and how often the running estimate is computed; the log lines, and the warning after them
  std::string start_run();
  void warn_at_start();
  double lattice_step(int type) const { return spacing[type] / wave_speed[type]; }

  // whether the force loops compute the running estimate at this force evaluation
  bool begin_evaluation();
  bool due() const { return limit_due; }
  // the limit the force loops offer for a particle of type t moving at v: scale(t) over the
  // signal speed c + |v| (times the particle's stretch)
  double scale(int type) const { return step_factor * spacing[type]; }
  double signal_speed(const double *v, int type) const
  {
    return wave_speed[type] + std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  }
  // the running estimate of the owned particles, and the smallest over all ranks (from the
  // pair style's status reduction)
  void set_local(const Limit &l) { local = l; }
  void set_global(double dt) { global_dt = dt; }
  // the smallest over all ranks: what fix mps/dt sets the step from
  double stable_dt() const { return global_dt; }
  // that estimate with its particle: the lowest atom ID among those that set it, and its
  // stretch (collective)
  Limit limiting_particle() const;
  // whether this evaluation should warn that the time step exceeds the estimate local_dt of the
  // owned particles (once per run, without fix mps/dt), and the warning (collective)
  bool step_exceeded(double local_dt) const;
  void warn_step();

  // 2 / omega_max by power iteration on the internal forces evaluate() adds to f, moving only
  // the particles moving(i) names; sets the scale of every estimate (collective). The scale is
  // kept with the key of the settings and materials it was measured for (restart files keep
  // both: FixMPSReference), and measured again only for another key.
  bool measured() const { return step_factor >= 0.0; }
  void adopt(double factor, double family_reference)
  {
    step_factor = factor;
    family_ref = family_reference;
    measured_limit = -1.0;
  }
  void measure(const std::function<void()> &evaluate, const std::function<bool(int)> &moving);
  bool measuring() const { return in_measurement; }
  double step_scale() const { return step_factor; }
  double spacing_of(int type) const { return spacing[type]; }
  // the largest stiffness index of the families (mps::family_stiffness) the step factor was
  // measured on (kept with it; <= 0: none)
  double family_reference() const { return family_ref; }
  // at the measurement: the largest over the ranks of the owned families' largest q (collective)
  double take_family_reference(double local_q);
  // the measured 2 / omega_max itself (-1: not measured in this pair style, e.g. adopted from a
  // restart file)
  const double *linear_limit() const { return &measured_limit; }

 private:
  static constexpr int LINEAR_LIMIT_ITERATIONS = 40;
  static constexpr double LINEAR_LIMIT_MARGIN = 1.01;
  static constexpr int LIMIT_CHECK_EVERY = 10;
  static constexpr double PRINT_PRECISION = 1e-5; // relative rounding of a printed estimate

  std::vector<double> wave_speed;   // c per type
  const double *spacing = nullptr;  // l0 per type
  Limit local = {INFINITY, 1.0, 0}; // of the owned particles
  double global_dt = INFINITY;
  // min(1, 2 / omega_max of the particles at the first setup over min l0 / c): every estimate
  // is scaled by it (-1: not measured yet)
  double step_factor = -1.0;
  double family_ref = -1.0;
  double measured_limit = -1.0;
  double setup_estimate = 0.0; // min l0 / (c + v_max) of the last run's setup
  double setup_vmax = 0.0;
  bool in_measurement = false;
  int limit_every = 1;   // force evaluations between two running estimates
  bool limit_due = true; // computed at this force evaluation
  bool adaptive = false; // fix mps/dt sets the time step
  bool warned = false;   // the time step exceeded the estimate in this run
  bool above_at_start = false;
};

} // namespace LAMMPS_NS

#endif
