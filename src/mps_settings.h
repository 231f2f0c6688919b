/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_SETTINGS_H
#define LMP_MPS_SETTINGS_H

#include "kernel/material/elastic.h"
#include "kernel/discretisation/weight.h"

#include <cstdint>
#include <string>

namespace LAMMPS_NS {

class LAMMPS;

// The arguments of `pair_style mps/elastoplastic FORMULATION KINEMATICS [keyword value ...]`.
struct MPSSettings {
  enum class Formulation { pairwise, tensor };
  static constexpr double DEFAULT_RE = 1.5; // in particle spacings (doc/validation.md)
  static constexpr double DEFAULT_HOURGLASS = 0.5;
  static constexpr double DEFAULT_BREAK = 1.5;

  Formulation form = Formulation::tensor;
  mps::Kinematics kin = mps::Kinematics::three_d;
  mps::WeightKind weight = mps::WeightKind::standard;
  double re_factor = DEFAULT_RE; // re as a multiple of the particle spacing (0: re_length)
  double re_length = 0.0;        // re as a length
  double hourglass = DEFAULT_HOURGLASS;
  double break_factor = DEFAULT_BREAK; // family bonds longer than break_factor * re are dropped
  // families are rebuilt on the current configuration when some |F - I| exceeds this (0: never)
  double update = 0.0;
  std::string fixed_group; // particles the deck holds fixed (keyword fixed)
  // bodies: by type (pair_coeff I I file material body N) or one per molecule ID
  enum class Bodies { type, molecule } bodies = Bodies::type;
  // a body in free flight (never touched, moving rigidly, far from every other body) carries
  // no stress: its internal forces are not computed until another body comes within reach
  bool skip_free_flight = true;
  // erosion: a particle whose smallest principal stretch falls below this, or that inverts, is
  // detached instead of stopping the run (0: never; tensor only)
  double erode = 0.0;
  std::string text; // the arguments as given (what the measured step factor belongs to)

  // The settings of a pair_style command, from the defaults (a re-issued pair_style does not
  // inherit the previous one's keywords); errors name the keyword.
  static MPSSettings parse(LAMMPS *lmp, int narg, char **arg);
  // What a measured step factor belongs to: these arguments and each type's material and
  // spacing (FNV-1a, the same on every rank and build). type_material and type_spacing are
  // indexed 1..ntypes.
  uint64_t key(const class MPSMaterials &materials, const int *type_material,
               const double *type_spacing, int ntypes) const;
  bool tensor() const { return form == Formulation::tensor; }
  const char *formulation_name() const { return tensor() ? "tensor" : "pairwise"; }
};

} // namespace LAMMPS_NS

#endif
