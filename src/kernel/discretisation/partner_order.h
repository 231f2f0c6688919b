// The order in which a particle's partners are summed: by atom ID, and the periodic images of one
// atom (a box shorter than twice the cutoff holds several) by their coordinates, which differ by
// whole box lengths. A total order on the partners themselves, so any decomposition, neighbour
// list or sort of the atoms gives the same sequence and the same bits.
#pragma once

#include <algorithm>

namespace mps {

template <class Tag>
inline void order_partners(const Tag *tag, const double *const *x, int *first, int *last)
{
  std::sort(first, last, [&](int a, int b) {
    if (tag[a] != tag[b]) return tag[a] < tag[b];
    for (int k = 0; k < 3; k++)
      if (x[a][k] != x[b][k]) return x[a][k] < x[b][k];
    return false;
  });
}

} // namespace mps
