/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_FREE_FLIGHT_H
#define LMP_MPS_FREE_FLIGHT_H

#include "pointers.h"

#include <vector>

namespace LAMMPS_NS {

class FixMPSReference;
class MPSBodies;

// Bodies in free flight, a part of pair_style mps/elastoplastic (keyword free_flight skip): a
// body whose families were just built carries no stress, and while it moves rigidly (in
// axisymmetry: along the axis) and no
// other body comes within contact reach it stays so, so its internal forces (zero to round-off)
// are not computed. A body is asleep from its birth (the first setup, or its insertion) if all
// its particles have one velocity; it wakes, for good, at the first step at which one of them
// moves otherwise (a fix pushed it), at the setup of a run that finds it no longer a rigid
// translation of its reference (displace_atoms or set between runs; fix deform), or when a
// neighbour-list rebuild finds a particle of another body within the contact list's cutoff
// (reach + skin: no contact can begin before the next rebuild). The flags, per body, are kept
// by FixMPSReference (restart files).
class MPSFreeFlight : protected Pointers {
 public:
  explicit MPSFreeFlight(LAMMPS *lmp) : Pointers(lmp) {}
  void init(bool enabled, const MPSBodies *bodies, FixMPSReference *ref, const double *type_spacing,
            bool axisymmetric);
  // the bodies of the owned atoms flagged in born (their families were just built) fall asleep
  // if they move rigidly (collective)
  void born(const std::vector<char> &born);
  // wake the bodies that move non-rigidly, and (touching: per owned atom, its count of contact
  // partners within the list's cutoff; null between rebuilds) those near another body; then
  // flags the owned atoms of sleeping bodies (collective)
  void check(const std::vector<int> *contact_offset);
  // per owned atom: 1 while its body sleeps (null: none of this rank's sleeps)
  const unsigned char *idle() const { return any_idle ? idle_flags.data() : nullptr; }
  bigint sleeping_bodies() const; // on every rank

 private:
  bool on = false, any_idle = false;
  bool axis = false; // axisymmetric: only a translation along the axis is rigid
  const MPSBodies *bodies = nullptr;
  FixMPSReference *ref = nullptr;
  const double *spacing = nullptr; // l0 per type
  std::vector<unsigned char> idle_flags;
  void size_table(); // the body table covers every body key (collective)
  int moved_between_runs(std::vector<unsigned char> &wake) const;
};

} // namespace LAMMPS_NS

#endif
