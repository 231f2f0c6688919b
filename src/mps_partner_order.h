/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_PARTNER_ORDER_H
#define LMP_MPS_PARTNER_ORDER_H

#include "lmptype.h"

#include <vector>

namespace LAMMPS_NS {

class NeighList;

// The partners of the owned atoms in a full neighbour list, each atom's in atom-ID order (periodic
// images of one atom by position: mps::order_partners), as offset[i] .. offset[i + 1] into
// partner (local indices; offset has nlocal + 1 entries). A sum over them runs in the same order
// on any decomposition, so its result does not depend on it.
void mps_partners_by_id(const NeighList *list, const tagint *tag, const double *const *x,
                        int nlocal, std::vector<int> &offset, std::vector<int> &partner);

} // namespace LAMMPS_NS

#endif
