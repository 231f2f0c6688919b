/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_FAMILIES_H
#define LMP_MPS_FAMILIES_H

#include "pointers.h"

#include "mps_channel.h"

#include "kernel/discretisation/family_loops.h"
#include "kernel/material/material_file.h"
#include "kernel/math/small_matrix.h"
#include "kernel/discretisation/weight.h"

#include <vector>

namespace LAMMPS_NS {

class FixMPSPlastic;
class FixMPSReference;
class MPSBodies;
class MPSFormulation;

// The families of pair_style mps/elastoplastic in local indices, a part of the pair style.
// FixMPSReference keeps the families by atom ID with their reference positions; this part
// builds them at the first setup (and for the atoms created since), maps them to local indices
// (closest image) at every neighbour-list rebuild with their weights, drops bonds stretched
// beyond the reach, and detaches particles that can no longer carry stress (a degenerate
// family, the failure strain, erosion). Owns the per-atom volume, the fixed-group flags and the
// initial metric of the weights once the reference has moved (MPSReferenceUpdate moves it).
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
    bool updating;      // the reference moves (pair_style keyword update)
    // axisymmetric: particles within re of their mirror images across the axis x = 0 take them
    // as partners (IDs -tag in FixMPSReference, codes ~j in the cache)
    bool axis;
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
  // map to local indices, weights, formulation geometry, detachment, fixed-group flags
  void refresh(MPSFormulation &formulation);
  // detach the owned particles flagged (erosion), as a refresh does
  void erode(const std::vector<char> &flags, MPSFormulation &formulation);
  // refreshes since the pair style was set up: the frozen particles' coefficients of an earlier
  // evaluation are valid while it stays the same
  bigint generation() const { return refreshes; }
  // whether owned atom i reached the failure strain of fix mps/plastic in its trial state
  // (it is detached at the next step)
  bool failing(int i) const;

  // with an updated reference: whether the last map found a bond beyond the reach (the
  // reference must move at this force evaluation; collective at the map)
  bool outgrown() const { return outgrown_bonds; }
  // how far a family reaches: break * re, grown with the stretch when the reference is updated
  double reach() const;
  // the initial metric: fref^-1 of the owned and ghost atoms (for the weights and a family search
  // in the initial configuration), and the length of dx at atom k pulled back through it
  void prepare_metric();
  double pulled_back(int k, const double *dx) const;
  bool metric_invertible(int k) const { return fref_invertible[k]; }
  // flags the owned and ghost atoms without bonds (detached: they join no family), forwarded
  const double *flag_unbonded();
  // the smallest reference distance to a partner of owned atom i (INFINITY: no partner)
  double nearest_partner(int i) const;

  // the codes are the rows of FixMPSReference's partner IDs, mapped in place
  mps::FamilyView<float, tagint> view() const;
  // the local code of partner slot c of owned atom i (index j, or ~j for a mirror image)
  int code(int i, int c) const;
  bool periodic() const;
  bool axis() const { return cfg.axis; }
  // atom->x, x0 and the coefficient rows are contiguous (LAMMPS's 2D arrays)
  template <bool PERIODIC, bool AXIS = false>
  mps::Positions<PERIODIC, AXIS, true> positions() const;
  // body(positions) with the periodicity of the box and the mirror axis as template arguments
  template <class Body> void with_positions(Body &&body) const
  {
    if (cfg.axis) {
      if (periodic())
        body(positions<true, true>());
      else
        body(positions<false, true>());
    } else if (periodic()) {
      body(positions<true>());
    } else {
      body(positions<false>());
    }
  }
  bool empty(int i) const { return offset[i] == offset[i + 1]; }
  int size(int i) const { return offset[i + 1] - offset[i]; }
  // per owned atom: 0 moving, 1 fixed, 2 fixed with a fixed family (the coefficients need not
  // be computed again)
  const unsigned char *frozen() const { return frozen_flags; }
  const double *volume() const { return volumes; } // m / rho, owned and ghost
  double memory_usage() const;

 private:
  MPSForwarder *courier;
  Config cfg{};
  FixMPSReference *ref = nullptr;
  const FixMPSPlastic *plastic = nullptr;
  class NeighList *list_family = nullptr;

  int nmax_offset = 0, nmax_atom = 0, capacity = 0;
  int *offset = nullptr;    // [nlocal + 1]
  float *weight = nullptr;  // w(|X_ij|), fixed while the family is
  double *length = nullptr; // |X_ij| (bond_lengths only)
  double *detach = nullptr; // 1: detach (owned and ghost, the detach channel)
  double *volumes = nullptr;
  unsigned char *frozen_flags = nullptr;
  bigint stamp = -1; // -1: stale
  bigint refreshes = 0;
  bigint overstretched = 0; // bonds beyond the reach at the last map (updated reference)
  bool outgrown_bonds = false;
  bool fresh = false; // built in this run's setup: a degenerate family stops the run
  bigint detached_in_run = 0, detach_warning_at = 1;
  std::vector<char> had_bonds;
  std::vector<char> born_flags;               // owned atoms given a family by the last build
  const std::vector<char> *eroding = nullptr; // owned atoms to detach at this refresh
  std::vector<mps::Mat<3>> fref_inverse;      // the initial metric, owned and ghost atoms
  std::vector<char> fref_invertible;

  void map();
  void release_list_pages();
  void check_ghost_molecules();
  int geometry(MPSFormulation &formulation);
  double initial_distance(int i, int code, const double *dx) const;
  bool joins(int i, int j, bool mirror) const;
  void warn_detached(bigint count, tagint first, const double *at);
  void mark_frozen();
  MPSChannel detach_channel() { return {"detach flags", nullptr, detach, 0, 1}; }
};

} // namespace LAMMPS_NS

#endif
