/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_FAMILIES_H
#define LMP_MPS_FAMILIES_H

#include "pointers.h"

#include "mps_channel.h"

#include "kernel/family_loops.h"
#include "kernel/material_file.h"
#include "kernel/small_matrix.h"
#include "kernel/weight.h"

#include <vector>

namespace LAMMPS_NS {

class FixMPSPlastic;
class FixMPSReference;
class MPSBodies;
class MPSFormulation;

// The families of pair_style mps/elastoplastic in local indices, a part of the pair style.
// FixMPSReference keeps the families by atom ID with their reference positions; this part
// builds them at the first setup, maps them to local indices (closest image) at every
// neighbour-list rebuild with their weights, drops bonds stretched beyond break * re, detaches
// particles that can no longer carry stress, and moves the reference to the current
// configuration (keyword update), rebuilding the families in the material metric with a reach
// that follows the stretch. Owns the per-atom volume and the fixed-group flags.
class MPSFamilies : protected Pointers {
 public:
  struct Config {
    mps::WeightKind weight;
    double break_factor;
    double **re_pair;           // family radius per type pair
    const MPSBodies *bodies;    // which body each particle belongs to
    const double *type_spacing; // l0 per type
    const int *type_material;   // material per type
    const std::vector<mps::Material> *materials;
    int fixed_groupbit; // particles held fixed (0: none)
    bool bond_lengths;  // keep |X_ij| per bond (pairwise formulation)
    double re_max;      // the largest family radius within a body
    double update;      // pair_style keyword update (0: total Lagrangian)
  };

  MPSFamilies(LAMMPS *lmp, MPSForwarder *courier);
  ~MPSFamilies() override;

  void init(const Config &config, FixMPSReference *ref, const FixMPSPlastic *plastic);
  void set_list(class NeighList *list) { list_family = list; }
  void start_run();
  void grow(int nmax); // per-atom arrays, owned and ghost

  // families from the particles as they are now (every partner of the same body within re):
  // of every atom, or (newborn) of the atoms created since the last build (pending), among
  // themselves; born() flags the owned atoms that got one (collective)
  void build(bool newborn = false);
  // whether some atom awaits its family (fix deposit, create_atoms; collective)
  bool newborn_pending() const;
  const std::vector<char> &born() const { return born_flags; }
  // whether the local indices must be mapped again (a neighbour-list rebuild, new atoms)
  bool stale() const;
  // with a failure strain: a bonded particle reached it (collective)
  bool failure_pending() const;
  // map to local indices, weights, formulation geometry, detachment, fixed-group flags
  void refresh(MPSFormulation &formulation);
  // detach the owned particles flagged (erosion), as a refresh does
  void erode(const std::vector<char> &flags, MPSFormulation &formulation);
  // reference to the current configuration; defgrad: each particle's material deformation
  // gradient (3x3 row-major), which becomes its fref
  void update_reference(const double *const *defgrad, MPSFormulation &formulation);
  // the smallest reference distance to a partner of owned atom i (INFINITY: no partner)
  double nearest_partner(int i) const;
  // how far a family reaches: break * re, grown with the stretch when the reference is updated
  double reach() const;

  mps::FamilyView<float> view() const { return {offset, partner, weight, length}; }
  bool periodic() const;
  template <bool PERIODIC> mps::Positions<PERIODIC> positions() const;
  // body(positions) with the periodicity of the box as a template argument
  template <class Body> void with_positions(Body &&body) const
  {
    if (periodic())
      body(positions<true>());
    else
      body(positions<false>());
  }
  bool empty(int i) const { return offset[i] == offset[i + 1]; }
  int size(int i) const { return offset[i + 1] - offset[i]; }
  double memory_usage() const;

  double *volume = nullptr;        // m / rho, owned and ghost
  unsigned char *frozen = nullptr; // 0 moving, 1 fixed, 2 fixed with a fixed family
  // per owned atom, 1: its body is in free flight, not computed (MPSFreeFlight; null: none)
  const unsigned char *idle = nullptr;
  bool coefficients_kept = false; // the frozen particles' coefficients match the local order
  bool fresh = false;             // built in this run's setup: a degenerate family stops the run
  // updated reference: a bond is stretched beyond the reach, so the reference must move at this
  // force evaluation (collective)
  bool update_requested = false;

 private:
  MPSForwarder *courier;
  Config cfg{};
  FixMPSReference *ref = nullptr;
  const FixMPSPlastic *plastic = nullptr;
  class NeighList *list_family = nullptr;

  int nmax_offset = 0, nmax_atom = 0, capacity = 0;
  int *offset = nullptr;    // [nlocal + 1]
  int *partner = nullptr;   // local index of the partner (closest image)
  float *weight = nullptr;  // w(|X_ij|), fixed while the family is
  double *length = nullptr; // |X_ij| (bond_lengths only)
  double *detach = nullptr; // 1: detach (owned and ghost, the detach channel)
  bigint stamp = -1;        // -1: stale
  bigint overstretched = 0; // bonds beyond the reach at the last map (updated reference)
  bigint detached_in_run = 0, detach_warning_at = 1;
  std::vector<char> had_bonds;
  std::vector<char> born_flags;               // owned atoms given a family by the last build
  const std::vector<char> *eroding = nullptr; // owned atoms to detach at this refresh
  std::vector<mps::Mat<3>> fref_inverse;      // scratch of a refresh, owned and ghost atoms
  std::vector<char> fref_invertible;

  void map();
  void check_ghost_molecules();
  void material_families(std::vector<int> &offsets, std::vector<tagint> &ids);
  void grow_reach_with_stretch();
  double pulled_back(int k, const double *dx) const;
  int geometry(MPSFormulation &formulation);
  void invert_fref();
  double initial_distance(int i, int j, const double *dx) const;
  bool joins(int i, int j) const;
  void warn_detached(bigint count, tagint first, const double *at);
  void mark_frozen();
  MPSChannel detach_channel() { return {"detach flags", nullptr, detach, 0, 1}; }
};

} // namespace LAMMPS_NS

#endif
