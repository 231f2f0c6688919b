/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_REFERENCE_UPDATE_H
#define LMP_MPS_REFERENCE_UPDATE_H

#include "pointers.h"

#include <vector>

namespace LAMMPS_NS {

class FixMPSReference;
class MPSBodies;
class MPSFamilies;
class MPSFormulation;
class MPSStepEstimator;

// The updated reference of pair_style mps/elastoplastic (keyword update), a part of the pair
// style: when some |F - I| exceeds the threshold (or a bond outgrew the families' reach), the
// reference configuration moves to the current one. Each particle's material deformation
// gradient becomes its fref, and the families are found again in the initial metric (each end
// pulled back by its own fref) by their own search, each particle as far as its stretch needs,
// within the reach; the reach, and the ghost cutoff, grow with the largest stretch (up to four
// times break * re, applied at the next step by FixMPSReference). Warns once per run when a
// particle's stretch exceeds the reach, and logs each update.
class MPSReferenceUpdate : protected Pointers {
 public:
  struct Config {
    double threshold; // keyword update: the largest |F_ab - delta_ab| before the reference moves
    double break_factor;
    double re_max; // the largest family radius within a body
    double **re_pair;
    const MPSBodies *bodies;
    const double *type_spacing;
    bool axis; // axisymmetric: the families take mirror images across the axis
  };

  explicit MPSReferenceUpdate(LAMMPS *lmp) : Pointers(lmp) {}
  void init(const Config &config, FixMPSReference *ref, MPSFamilies *families,
            const MPSStepEstimator *estimator);
  void start_run() { warned = false; }

  // whether the reference moves now, from the largest |F - I|^2 over all ranks
  bool due(double distortion2) const;
  // move it: defgrad holds each owned particle's material deformation gradient (3x3 row-major)
  void apply(const double *const *defgrad, MPSFormulation &formulation);
  bigint count() const { return updates; } // since the pair style was defined
  // the energy the updates released from the replaced references (hourglass penalty), summed
  // over the ranks, since the pair style was defined
  double released() const { return released_energy; }

 private:
  Config cfg{};
  FixMPSReference *ref = nullptr;
  MPSFamilies *families = nullptr;
  const MPSStepEstimator *estimator = nullptr;
  bool warned = false; // the stretch warning spoke in this run
  bigint updates = 0;
  double released_energy = 0.0;

  void warn_reach(const double *const *defgrad);
  void material_families(const double *unbonded, std::vector<int> &offsets,
                         std::vector<tagint> &ids);
  void grow_reach_with_stretch();
  void log_update();
};

} // namespace LAMMPS_NS

#endif
