/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(MPS_REFERENCE,FixMPSReference);
// clang-format on
#else

#ifndef LMP_FIX_MPS_REFERENCE_H
#define LMP_FIX_MPS_REFERENCE_H

#include "fix.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace LAMMPS_NS {

// Internal fix created by pair_style mps/elastoplastic: the reference configuration of every
// particle (position X0) and its family (partners within re at setup, by atom ID). The data
// move with their atoms between ranks, reach ghosts by border communication, and are written
// to and read from restart files.
class FixMPSReference : public Fix {
 public:
  FixMPSReference(class LAMMPS *, int, char **);
  ~FixMPSReference() override;
  int setmask() override;
  void pre_exchange() override;
  void setup_pre_exchange() override { pre_exchange(); }
  void post_run() override;
  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_border(int, int *, double *) override;
  int unpack_border(int, int, double *) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

  // Set up families: the partners of owned atom i are the IDs ids[offset[i]..offset[i+1]) (in
  // any order, repeats allowed: periodic images of one partner), for every atom or (newborn)
  // only for the atoms created since (pending)
  void build(const std::vector<int> &offset, const std::vector<tagint> &ids, bool newborn = false);
  // The same in place, without a list of all IDs beside the rows: start_build makes room for
  // families of up to `largest` partners (collective), the caller writes the n IDs of atom i
  // into partner[i] and calls finish_row(i, n), and finish_build ends it (collective).
  void start_build(int largest, bool newborn);
  void finish_row(int i, int n);
  void finish_build();
  // an atom created after the families were built (fix deposit, create_atoms) has none yet
  bool pending(int i) const { return npartner[i] < 0; }
  int family_size(int i) const { return npartner[i] > 0 ? npartner[i] : 0; }
  // Drop partner slot k of atom i (a broken bond).
  void drop_partner(int i, int k);
  // Reserve n values per partner (bond state that moves with the family), zero-initialised.
  void set_pair_values(int n);
  // Copy pair value `from` to `to` for every bond of the owned atoms (commit a trial state).
  void copy_pair_value(int from, int to);
  // Grow the reach of the families (and the ghost cutoff, reach + skin) to r at the next
  // neighbour-list rebuild, which is forced at the next step (collective: same r on all ranks)
  void grow_reach(double r);
  // the reach with a growth not yet applied (what the ghosts of the next run must cover)
  double reach_with_pending() const { return reach > reach_wanted ? reach : reach_wanted; }
  // Keep fref, the deformation of each atom's reference configuration from the initial one
  // (identity until the families are rebuilt on the current configuration).
  void enable_fref();
  // Keep the vectors b of the correction where the spacing changes in a body (MPSTransition),
  // per owned atom: NaN until solved for the families the atom has now.
  void enable_transition();

  bool built;     // families exist (from setup or a restart file)
  int maxpartner; // global maximum family size
  int *npartner;  // family size per atom (-1: pending, created after the build)
  // per atom, maxpartner slots: the partner IDs, or once MPSFamilies has mapped the row
  // (coded[i]) the partners' local codes (index j, or ~j for a mirror image), in place: the
  // row is the pair style's family cache, and one 4-byte slot serves both. A coded row is
  // read back as IDs through the tags its local slots had when it was coded (slot_tag), so
  // it stays valid however the atoms are exchanged, sorted or deleted before the next map.
  tagint **partner;
  unsigned char *coded;
  std::vector<tagint> slot_tag;
  // the ID of partner slot k of atom i, in either state of the row
  tagint partner_id(int i, int k) const
  {
    const tagint p = partner[i][k];
    if (!coded[i]) return p;
    return p < 0 ? -slot_tag[~p] : slot_tag[p];
  }
  double **x0;         // reference positions (owned and ghost atoms)
  bigint nbroken;      // bonds dropped on this rank since the start
  double prd0[3];      // box lengths when the families were made (minimum image of X0_j - X0_i)
  int npairvalues;     // values per partner
  double **pairvalues; // [atom][partner slot * npairvalues + value]
  double **fref;       // [atom][9] row-major, owned and ghost atoms; null unless enabled
  // with fref, per owned atom: the stiffness index (mps::family_stiffness) of its family as
  // first built, which bounds the step of its later references (-1: not taken yet)
  double *family_q0;
  double **transition; // [atom][3], owned atoms; null unless enabled
  // updated reference: the distance within which every partner is an owned atom or a ghost
  // (0 until grown: the pair style's break * re)
  double reach;
  // free flight (MPSFreeFlight), per body key: 0 unborn, 1 asleep, 2 awake; the velocity of
  // an asleep body (3 per key). Global, the same on every rank.
  std::vector<unsigned char> flight_state;
  std::vector<double> flight_velocity;
  // the pair style's measured step factor (MPSStepEstimator, -1: none yet) and the key of the
  // settings and materials it was measured for
  double step_factor;
  double family_reference; // the step estimator's, kept with step_factor
  uint64_t step_key;
  // what the pair style checks when a run ends (an error its last force evaluation found)
  std::function<void()> at_end_of_run;

 private:
  void set_maxpartner(int);
  int nextra_values() const { return fref ? 9 : 0; } // per atom, to ghosts too
  // per owned atom: fref and family_q0, the vector b
  int nowned_values() const { return (fref ? 10 : 0) + (transition ? 3 : 0); }
  double reach_wanted; // applied at the next rebuild (0: none pending)
};

} // namespace LAMMPS_NS

#endif
#endif
