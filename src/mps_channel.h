/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_CHANNEL_H
#define LMP_MPS_CHANNEL_H

namespace LAMMPS_NS {

// One forward communication of per-atom values from the owned atoms to their ghosts: `count`
// columns from `first` of the rows `rows`, or one value per atom of `values`. The part that owns
// the values names the channel; the pair style, LAMMPS's partner for forward_comm, carries it.
struct MPSChannel {
  const char *name;
  double **rows = nullptr;
  double *values = nullptr;
  int first = 0;
  int count = 1;
};

class MPSForwarder {
 public:
  virtual void forward(const MPSChannel &channel) = 0;

 protected:
  ~MPSForwarder() = default;
};

} // namespace LAMMPS_NS

#endif
