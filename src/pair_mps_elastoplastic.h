/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(mps/elastoplastic,PairMPSElastoplastic);
// clang-format on
#else

#ifndef LMP_PAIR_MPS_ELASTOPLASTIC_H
#define LMP_PAIR_MPS_ELASTOPLASTIC_H

#include "pair.h"

#include "kernel/elastic.h"
#include "kernel/hardening.h"
#include "kernel/material_file.h"
#include "kernel/small_matrix.h"
#include "kernel/weight.h"

#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixMPSReference;
class FixMPSPlastic;

// Internal forces of MPS elastic(-plastic) solids. Every particle keeps the family it had in
// the reference configuration (FixMPSReference); each step runs two gather passes over the
// families of the owned atoms: pass 1 computes per-particle quantities (deformation gradient
// or volumetric strain) and the force coefficients, which are forwarded to ghosts; pass 2
// computes the forces of owned atoms only. No force is scattered to ghosts, so the forces do
// not depend on newton_pair or on the number of ranks.
class PairMPSElastoplastic : public Pair {
 public:
  enum class Formulation { pairwise, tensor };

  PairMPSElastoplastic(class LAMMPS *);
  ~PairMPSElastoplastic() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void init_list(int, class NeighList *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;

  // Read by compute mps/strain and fix mps/plastic.
  Formulation formulation() const { return form; }
  mps::Kinematics kinematics() const { return kin; }
  // Deformation gradient and Cauchy stress of owned atom i (3x3 row-major) at the positions of
  // the last force evaluation. tensor: the F and tau / J of that evaluation; pairwise: the
  // least-squares F of the family, and the virial stress of the pair forces on i over the
  // current volume J V_i (computed on demand: the pairwise force loop pays nothing for them).
  void deformation_gradient(int i, double *F) const;
  void cauchy_stress(int i, double *sigma) const;
  double volumetric_strain(int i) const { return theta[i]; }
  int partners(int i) const; // size of owned atom i's family (0: detached, a free particle)
  int material_of_type(int t) const { return type_material[t]; }
  const mps::Material &material(int m) const { return materials[m]; }
  // Stable time step at the positions and velocities of the last force evaluation on a step
  // that is a multiple of fix mps/dt's interval (without the fix: of LIMIT_CHECK_EVERY), or of
  // a setup: the smallest over particles of step_factor l0 / (c + |v|) times (tensor) the
  // particle's smallest principal stretch, with that particle's ID and stretch. Collective.
  struct StepLimit {
    double dt;
    double stretch;
    tagint tag;
  };
  StepLimit stable_step() const;

 private:
  struct MaterialLaw {
    mps::Material data;
    mps::ElasticConstants elastic;
    double bulk_pairwise; // lambda + 2 mu / d for the pairwise model in space dimension d
    enum class Flow { none, curve, johnson_cook } flow;
    mps::TabulatedHardening curve;
    mps::JohnsonCookHardening jc;
  };

  static constexpr double DEFAULT_RE = 1.5; // in particle spacings (doc/validation.md)
  static constexpr double DEFAULT_HOURGLASS = 0.5;
  static constexpr double DEFAULT_BREAK = 1.5;

  Formulation form;
  mps::Kinematics kin;
  mps::WeightKind weight_kind;
  double re_factor; // re as a multiple of the particle spacing (0: re_length in force)
  double re_length; // re as a length
  double alpha_hourglass;
  double break_factor; // family bonds longer than break_factor * re are dropped
  // families are rebuilt on the current configuration when some |F - I| exceeds this (0: never)
  double update_threshold;
  bigint nupdates; // reference updates since the pair style was defined
  bool have_contact;

  std::unique_ptr<class MPSContact> contact_model; // contact between bodies
  std::vector<mps::Material> materials;
  std::vector<MaterialLaw> laws;
  int *type_material; // index into materials, -1 if unset
  int *type_body;     // body id, 0 if unset
  double *type_spacing;
  std::vector<double> type_wave_speed; // c of the time-step estimate, per type
  StepLimit local_limit;               // stable_step() of the owned particles
  // min(1, 2 / omega_max of the particles at the first setup over min l0 / c): every estimate
  // is scaled by it (-1: not measured yet)
  double step_factor;
  double setup_estimate; // min l0 / (c + v_max) of the last init
  bool measuring;        // measure_linear_limit() is evaluating perturbed forces
  static constexpr int LINEAR_LIMIT_ITERATIONS = 40;
  static constexpr double LINEAR_LIMIT_MARGIN = 1.01;
  static constexpr int LIMIT_CHECK_EVERY = 10;
  static constexpr double PRINT_PRECISION = 1e-5; // relative rounding of a printed estimate
  int limit_every;                                // steps between two computations of local_limit
  bool limit_due;                                 // computed at this force evaluation
  bool adaptive_step;                             // fix mps/dt sets the time step
  bool warned_step;                               // the time step exceeded the estimate in this run
  // c + |v| of atom i, the speed of the time-step estimate
  inline double signal_speed(int i) const;
  void check_step();
  void measure_linear_limit();
  void internal_forces(bool ev, bool vir);
  double **re_pair; // family radius per type pair

  FixMPSReference *fixref;
  FixMPSPlastic *plastic; // null: purely elastic, no plastic state and no plastic branch
  class NeighList *list_family;

  // Family cache in local indices, refreshed whenever neighbour lists are rebuilt.
  int nmax_cache;
  int *cache_offset; // [nlocal+1]
  int *cache_j;      // local index of the partner (closest image)
  float *cache_w;    // weight w(|X_ij|), fixed while the family is: no sqrt or division per step
  double *cache_r0;  // |X_ij| (pairwise formulation only)
  int cache_capacity;
  bigint cache_stamp;  // neighbor->ncalls at the last refresh, -1 = stale
  bool families_fresh; // built in this run's setup: a degenerate family is an input error

  // Per-atom fields (owned atoms unless noted).
  int nmax_atom;
  double *volume;     // owned and ghost
  double *n0;         // reference number density
  double **shape_inv; // A_i (tensor), 3x3 row-major
  double *hg_stiffness;
  double **defgrad;
  double **kirchhoff;
  double *theta;
  double **coef; // force coefficients, owned and ghost (forward communicated)
  int ncoef;
  int comm_first, comm_count; // the columns of coef the next forward_comm sends
  bool keep_fields;           // tensor: store F and tau per atom (compute mps/strain, update)
  // particles the deck holds fixed (keyword fixed): their own forces, and the stresses of those
  // whose whole family is fixed, are not computed
  std::string fixed_group;
  int fixed_groupbit;
  bigint nfixed;
  double sort_binsize = 0.0;                         // the atom sort bin this style set (0: none)
  bigint detached_in_run = 0, detach_warning_at = 1; // detached particles, next warning at
  std::vector<char> had_bonds;                       // per owned atom, during a refresh
  unsigned char *frozen; // per owned atom: 0 moving, 1 fixed, 2 fixed with a fixed family
  bool frozen_valid;     // the kept coefficients of the frozen particles match the local order

  bool needs_refresh() const;
  bool failure_pending() const;
  void collective_error(tagint bad_tag, const std::string &message);
  void grow_atom_arrays();
  void build_families();
  void refresh_cache();
  void map_families();
  int family_geometry(bool fresh);
  void read_material_file(const std::string &file);
  void print_laws();
  void check_particle_volumes();
  void warn_detached(bigint count, tagint first, const double *at);
  void detached_state(int i);
  void forward_spare_column();
  bool update_due(double max_distortion2) const;
  void update_reference();

  void select_hardening();
  template <int D, bool EFLAG, bool VFLAG, bool PERIODIC, bool PLASTIC> void compute_tensor();
  template <bool PLASTIC>
  bool tensor_stress(int i, const MaterialLaw &law, const mps::Mat<3> &F3, mps::Mat<3> &tau,
                     double &W);
  template <int D, bool EFLAG, bool VFLAG, bool PERIODIC, bool PLASTIC> void compute_pairwise();
  template <int D> void tally_half_virial(int i, const double *dx, const double *fij);
  template <int D, bool PERIODIC> void reference_vector(int i, int j, double *X) const;
  template <int D> void least_squares_gradient(int i, double *F) const;
  double initial_distance(int i, int j, const double *dx) const;
  void invert_fref();
  bool joins_family(int i, int j, bool updating) const;
  template <int D> double material_jacobian(int i, const mps::Mat<D> &F) const;
  std::vector<mps::Mat<3>> fref_inverse; // scratch of a family refresh, owned and ghost atoms
  std::vector<char> fref_invertible;
  template <int D> void pairwise_virial_stress(int i, double *sigma) const;
};

} // namespace LAMMPS_NS

#endif
#endif
