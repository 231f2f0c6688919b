/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_CHANNEL_H
#define LMP_MPS_CHANNEL_H

namespace LAMMPS_NS {

// One forward communication of per-atom values from the owned atoms to their ghosts: `count`
// columns from `first` of the rows `rows`, or one value per atom of `values`. The part that owns
// the values names the channel; a style that is LAMMPS's partner for forward_comm (the pair
// style, fix mps/heat) carries it with mps_pack_channel and mps_unpack_channel.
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

// a style's pack_forward_comm and unpack_forward_comm for the channel under way
inline int mps_pack_channel(const MPSChannel &ch, int n, const int *list, double *buf)
{
  int m = 0;
  for (int ii = 0; ii < n; ii++) {
    const int i = list[ii];
    if (ch.rows)
      for (int k = 0; k < ch.count; k++) buf[m++] = ch.rows[i][ch.first + k];
    else
      buf[m++] = ch.values[i];
  }
  return m;
}

inline void mps_unpack_channel(const MPSChannel &ch, int n, int first, const double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    if (ch.rows)
      for (int k = 0; k < ch.count; k++) ch.rows[i][ch.first + k] = buf[m++];
    else
      ch.values[i] = buf[m++];
  }
}

} // namespace LAMMPS_NS

#endif
