/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(mps/plastic,FixMPSPlastic);
// clang-format on
#else

#ifndef LMP_FIX_MPS_PLASTIC_H
#define LMP_FIX_MPS_PLASTIC_H

#include "fix.h"

namespace LAMMPS_NS {

// Plastic state of MPS solids. Not implemented yet: the style is registered so that decks
// fail with a clear message instead of "Unrecognized fix style".
class FixMPSPlastic : public Fix {
 public:
  FixMPSPlastic(class LAMMPS *, int, char **);
  int setmask() override { return 0; }
};

}    // namespace LAMMPS_NS

#endif
#endif
