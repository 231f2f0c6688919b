/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "mps_partner_order.h"

#include "neigh_list.h"

#include "kernel/discretisation/partner_order.h"

using namespace LAMMPS_NS;

void LAMMPS_NS::mps_partners_by_id(const NeighList *list, const tagint *tag, const double *const *x,
                                   int nlocal, std::vector<int> &offset, std::vector<int> &partner)
{
  std::vector<int> first(nlocal, -1);
  for (int ii = 0; ii < list->inum; ii++) first[list->ilist[ii]] = ii;
  offset.assign(nlocal + 1, 0);
  partner.clear();
  for (int i = 0; i < nlocal; i++) {
    offset[i] = static_cast<int>(partner.size());
    if (first[i] < 0) continue;
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) partner.push_back(jlist[jj] & NEIGHMASK);
    mps::order_partners(tag, x, partner.data() + offset[i], partner.data() + partner.size());
  }
  offset[nlocal] = static_cast<int>(partner.size());
}
