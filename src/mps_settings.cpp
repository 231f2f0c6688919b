/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "mps_settings.h"

#include "mps_materials.h"

#include "error.h"
#include "lammps.h"
#include "utils.h"

using namespace LAMMPS_NS;

MPSSettings MPSSettings::parse(LAMMPS *lmp, int narg, char **arg)
{
  Error *error = lmp->error;
  if (narg < 2)
    utils::missing_cmd_args(FLERR, "pair_style mps/elastoplastic",
                            error); // formulation and kinematics are required
  MPSSettings s;
  for (int k = 0; k < narg; k++) s.text += std::string(k ? " " : "") + arg[k];
  const std::string f = arg[0];
  if (f == "tensor")
    s.form = Formulation::tensor;
  else if (f == "pairwise")
    s.form = Formulation::pairwise;
  else
    error->all(FLERR,
               "Unknown pair_style mps/elastoplastic formulation '{}': use tensor or pairwise", f);
  const std::string k = arg[1];
  if (!mps::KinematicsTable::with_name(k, [&](auto t) { s.kin = decltype(t)::type::id; }))
    error->all(FLERR, "Unknown pair_style mps/elastoplastic kinematics '{}': use {}", k,
               mps::KinematicsTable::choices());

  for (int iarg = 2; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg)
      error->all(FLERR, "pair_style mps/elastoplastic keyword '{}' needs a value", key);
    if (key == "re") {
      s.re_factor = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      s.re_length = 0.0;
      if (s.re_factor <= 1.0)
        error->all(FLERR, "pair_style mps/elastoplastic re must exceed 1 particle spacing");
    } else if (key == "re/length") {
      s.re_length = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      s.re_factor = 0.0;
      if (s.re_length <= 0.0)
        error->all(FLERR, "pair_style mps/elastoplastic re/length must be > 0");
    } else if (key == "weight") {
      const std::string w = arg[iarg + 1];
      if (w == "standard")
        s.weight = mps::WeightKind::standard;
      else if (w == "cubic")
        s.weight = mps::WeightKind::cubic;
      else
        error->all(FLERR, "Unknown pair_style mps/elastoplastic weight '{}'", w);
    } else if (key == "hourglass") {
      s.hourglass = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (s.hourglass < 0.0)
        error->all(FLERR, "pair_style mps/elastoplastic hourglass must be >= 0");
    } else if (key == "break") {
      s.break_factor = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (s.break_factor < 1.0)
        error->all(FLERR, "pair_style mps/elastoplastic break must be >= 1");
    } else if (key == "fixed") {
      s.fixed_group = arg[iarg + 1];
    } else if (key == "update") {
      s.update = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (s.update < 0.0)
        error->all(FLERR, "pair_style mps/elastoplastic update must be >= 0 (0: never)");
    } else if (key == "bodies") {
      const std::string b = arg[iarg + 1];
      if (b == "type")
        s.bodies = Bodies::type;
      else if (b == "molecule")
        s.bodies = Bodies::molecule;
      else
        error->all(FLERR, "Unknown pair_style mps/elastoplastic bodies '{}': use type or molecule",
                   b);
    } else if (key == "erode") {
      s.erode = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (s.erode < 0.0 || s.erode >= 1.0)
        error->all(FLERR, "pair_style mps/elastoplastic erode must lie in [0, 1), got {}", s.erode);
    } else if (key == "free_flight") {
      const std::string b = arg[iarg + 1];
      if (b == "skip")
        s.skip_free_flight = true;
      else if (b == "compute")
        s.skip_free_flight = false;
      else
        error->all(FLERR,
                   "Unknown pair_style mps/elastoplastic free_flight '{}': use skip or compute", b);
    } else {
      error->all(FLERR, "Unknown pair_style mps/elastoplastic keyword '{}'", key);
    }
  }
  if (s.update > 0.0 && !s.tensor())
    error->all(FLERR, "pair_style mps/elastoplastic update needs the tensor formulation (the "
                      "pairwise bonds measure strain from their reference length)");
  if (mps::is_axisymmetric(s.kin) && !s.tensor())
    error->all(FLERR, "pair_style mps/elastoplastic pairwise does not support axisymmetric (its "
                      "bonds have no hoop strain): use tensor axisymmetric");
  if (s.erode > 0.0 && !s.tensor())
    error->all(FLERR, "pair_style mps/elastoplastic erode needs the tensor formulation");
  if (s.update > 0.0 && !mps::supports_updated_reference(s.kin))
    error->all(FLERR, "pair_style mps/elastoplastic update is not available with {}",
               mps::kinematics_name(s.kin));
  if (!s.tensor() && s.hourglass != DEFAULT_HOURGLASS)
    error->warning(FLERR, "pair_style mps/elastoplastic: hourglass has no effect with pairwise");
  return s;
}

uint64_t MPSSettings::key(const MPSMaterials &materials, const int *type_material,
                          const double *type_spacing, int ntypes) const
{
  uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void *data, size_t n) {
    const auto *b = static_cast<const unsigned char *>(data);
    for (size_t k = 0; k < n; k++) h = (h ^ b[k]) * 1099511628211ull;
  };
  mix(text.data(), text.size());
  for (int t = 1; t <= ntypes; t++) {
    const auto &name = materials.materials[type_material[t]].name;
    mix(name.data(), name.size());
    mix(&type_spacing[t], sizeof(double));
  }
  return h;
}
