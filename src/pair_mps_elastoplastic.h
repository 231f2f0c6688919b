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

#include "mps_bodies.h"
#include "mps_bond_wells.h"
#include "mps_channel.h"
#include "mps_settings.h"
#include "mps_step_estimator.h"
#include "mps_step_status.h"

#include "kernel/material/elastic.h"
#include "kernel/material/material_file.h"
#include "kernel/discretisation/weight.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixMPSReference;
class FixMPSPlastic;
class MPSContact;
class MPSFamilies;
class MPSFormulation;
class MPSFreeFlight;
class MPSMaterials;
class MPSReferenceUpdate;
struct MPSPass;
struct MPSPassReport;

// Internal forces of MPS elastic(-plastic) solids, and contact between bodies. Every particle
// keeps the family it had in the reference configuration (FixMPSReference); each step runs two
// gather passes over the families of the owned atoms: pass 1 computes per-particle quantities
// (deformation gradient or volumetric strain) and the force coefficients, which are forwarded
// to ghosts; pass 2 computes the forces of owned atoms only. No force is scattered to ghosts,
// so the forces do not depend on newton_pair or on the number of ranks. This class is the
// LAMMPS plumbing and the order of the step; the work is done by its parts (doc/architecture.md):
// MPSSettings, MPSMaterials, MPSFamilies, MPSReferenceUpdate, MPSFormulation (MPSTensor,
// MPSPairwise), MPSContact and MPSStepEstimator.
class PairMPSElastoplastic : public Pair, public MPSForwarder {
 public:
  using Formulation = MPSSettings::Formulation;
  using StepLimit = MPSStepEstimator::Limit;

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
  void *extract(const char *name, int &dim) override;
  void forward(const MPSChannel &channel) override;

  // Read by compute mps/strain, fix mps/plastic and fix mps/dt.
  Formulation formulation() const { return set.form; }
  mps::Kinematics kinematics() const { return set.kin; }
  // Deformation gradient and Cauchy stress of owned atom i (3x3 row-major) at the positions of
  // the last force evaluation. tensor: the F and tau / J of that evaluation; pairwise: the
  // least-squares F of the family, and the virial stress of the pair forces on i over the
  // current volume J V_i (computed on demand: the pairwise force loop pays nothing for them).
  void deformation_gradient(int i, double *F) const;
  void cauchy_stress(int i, double *sigma) const;
  int partners(int i) const; // size of owned atom i's family (0: detached, a free particle)
  // the stable step owned atom i offered at the last force evaluation that computed the
  // running estimate (kept when a compute mps/strain reports it; INFINITY: none)
  double particle_step(int i) const;
  // owned atom i's touching and bonded contact pairs at the last force evaluation
  void contact_pairs(int i, int &touching, int &bonded) const;
  int material_of_type(int t) const { return type_material[t]; }
  const mps::Material &material(int m) const;
  // Stable time step at the positions and velocities of the last force evaluation on a step
  // that is a multiple of fix mps/dt's interval (without the fix: of every 10th step), or of
  // a setup: the smallest over particles of step_factor l0 / (c + |v|) times (tensor) the
  // particle's smallest principal stretch; and (collective) the particle that sets it, with its
  // stretch.
  double stable_dt() const { return estimator.stable_dt(); }
  StepLimit limiting_particle() const { return estimator.limiting_particle(); }
  // Read by fix mps/heat and compute mps/strain.
  const MPSBodies &bodies() const { return *body_map; }
  double spacing_of_type(int t) const { return type_spacing[t]; }
  double family_radius(int ti, int tj) const { return re_pair[ti][tj]; }
  mps::WeightKind weight_kind() const { return set.weight; }
  const double *particle_volumes() const; // m / rho, owned and ghost
  const MPSContact *contact() const { return have_contact ? contact_model.get() : nullptr; }

 private:
  MPSSettings set;
  std::unique_ptr<MPSMaterials> materials;
  std::unique_ptr<MPSContact> contact_model; // contact between bodies
  std::unique_ptr<MPSFamilies> families;
  std::unique_ptr<MPSReferenceUpdate> reference;
  std::unique_ptr<MPSFormulation> form;
  std::unique_ptr<MPSBodies> body_map; // from the settings and type_body, at init_style
  std::unique_ptr<MPSFreeFlight> flight;
  MPSStepEstimator estimator;
  bool have_contact = false;
  bigint neroded = 0; // particles eroded (keyword erode) since the pair style was defined
  // the status of the last force evaluation (its failure flag detaches at this one)
  MPSStepStatus last_status;
  // the families' generation whose frozen coefficients the last evaluation left (-1: none)
  bigint kept_generation = -1;
  uint64_t step_key = 0; // the settings and materials the step factor belongs to
  // coincident particles of different bodies that the last contact evaluation found (raised at
  // the next status reduction, or when the run ends)
  tagint coincident_tag = 0;
  MPSBondWells wells; // compute pair [8]
  std::string coincident_message;

  int *type_material = nullptr; // index into the materials, -1 if unset
  int *type_body = nullptr;     // body id, 0 if unset
  double *type_spacing = nullptr;
  double **re_pair = nullptr; // family radius per type pair

  FixMPSReference *fixref = nullptr;
  FixMPSPlastic *plastic = nullptr; // null: purely elastic, no plastic state and no plastic branch
  class NeighList *list_family = nullptr;
  int fixed_groupbit = 0;
  bigint nfixed = 0;
  double sort_binsize = 0.0;           // the atom sort bin this style set (0: none)
  const MPSChannel *sending = nullptr; // the channel of the forward_comm under way

  double initial_radius(int i) const;
  void print_laws();
  void internal_forces(int eflag, int vflag);
  MPSStepStatus reduce_status(const MPSPassReport &report);
  void erode(MPSPassReport &report, MPSStepStatus &status, MPSPass &pass, int eflag, int vflag);
  void raise_coincident();
  void contact_forces(bool eflag, bool vflag);
  void build_families();
};

} // namespace LAMMPS_NS

#endif
#endif
