/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_STEP_STATUS_H
#define LMP_MPS_STEP_STATUS_H

#include <cmath>
#include <mpi.h>

namespace LAMMPS_NS {

// What one force evaluation of pair_style mps/elastoplastic found on the owned particles, made
// global by one MPI_Allreduce (MPI_MAX) per evaluation: the flags of the rare events (each then
// pays for its own collectives: the error, the erosion, the warning) and the two values the step
// needs everywhere.
struct MPSStepStatus {
  double distortion2 = 0.0;    // largest |F_ab - delta_ab|^2 (an updated reference moves above it)
  double eroding = 0.0;        // particles flagged for erosion (keyword erode)
  double failed = 0.0;         // a bonded particle reached the failure strain: detach it next step
  double inverted = 0.0;       // a particle cannot go on (its error is raised)
  double coincident = 0.0;     // the contact of the last evaluation found coincident particles
  double step_exceeded = 0.0;  // the time step exceeds a particle's running estimate
  double minus_dt = -INFINITY; // minus the running step estimate (when it was due)
  double wells = 0.0;          // the contact of the last evaluation bonded or unbonded pairs

  void reduce(MPI_Comm world)
  {
    MPI_Allreduce(MPI_IN_PLACE, &distortion2, FIELDS, MPI_DOUBLE, MPI_MAX, world);
  }

 private:
  static constexpr int FIELDS = 8;
};
static_assert(sizeof(MPSStepStatus) == 8 * sizeof(double), "MPSStepStatus: doubles only");

} // namespace LAMMPS_NS

#endif
