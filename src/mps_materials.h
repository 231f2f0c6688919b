/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_MATERIALS_H
#define LMP_MPS_MATERIALS_H

#include "pointers.h"

#include "kernel/material/material_law.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixMPSPlastic;

// The materials of pair_style mps/elastoplastic: read from the material files of pair_coeff
// (several files may be combined; a name means one material), and resolved at init into the
// laws the force loops use (mps::MaterialLaw: elastic constants of the kinematics, hardening).
class MPSMaterials : protected Pointers {
 public:
  explicit MPSMaterials(LAMMPS *lmp) : Pointers(lmp) {}

  // Read a material file on rank 0 (LAMMPS potential search path), parse it on every rank so
  // that an error is raised everywhere with the same file and line.
  void read_file(const std::string &file);
  // index of the material called name (-1: none)
  int find(const std::string &name) const;
  // The laws for kinematics kin in dimension dim; with fix mps/plastic (null: elastic) each takes
  // its material's hardening law, or the one the fix names for all.
  void resolve(mps::Kinematics kin, int dim, const FixMPSPlastic *plastic);
  // The log line of law m's plasticity (empty if elastic).
  std::string describe_flow(int m) const;

  std::vector<mps::Material> materials;
  std::vector<mps::MaterialLaw> laws;

 private:
  mps::Hardening::Law hardening_of(const mps::Material &m, const std::string &override_name) const;
};

} // namespace LAMMPS_NS

#endif
