/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_COLLECTIVE_H
#define LMP_MPS_COLLECTIVE_H

#include "lmptype.h"

#include <string>

namespace LAMMPS_NS {

class LAMMPS;

// Raise on every rank the error that one rank found about atom bad_tag (0: none found here):
// the lowest offending ID wins, so the message does not depend on the decomposition, and no
// rank is left waiting in a collective while another stops.
void mps_collective_error(LAMMPS *lmp, tagint bad_tag, const std::string &message);

// The lowest atom ID offered over all ranks (0 offered: none) and the rank that offered it.
struct MPSLowest {
  tagint tag; // 0: none
  int rank;
};
MPSLowest mps_lowest_tag(LAMMPS *lmp, tagint tag);

} // namespace LAMMPS_NS

#endif
