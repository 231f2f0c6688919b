/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "mps_materials.h"

#include "fix_mps_plastic.h"

#include "comm.h"
#include "error.h"
#include "update.h"

#include <cstdio>

using namespace LAMMPS_NS;

void MPSMaterials::read_file(const std::string &file)
{
  std::string text;
  int ok = 1;
  if (comm->me == 0) {
    const std::string path = utils::get_potential_file_path(file);
    FILE *fp = path.empty() ? nullptr : fopen(path.c_str(), "rb");
    if (!fp) {
      ok = 0;
    } else {
      char buf[4096];
      size_t n;
      while ((n = fread(buf, 1, sizeof(buf), fp)) > 0) text.append(buf, n);
      fclose(fp);
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, world);
  if (!ok) error->all(FLERR, "Cannot open material file {}", file);
  int len = static_cast<int>(text.size());
  MPI_Bcast(&len, 1, MPI_INT, 0, world);
  text.resize(len);
  MPI_Bcast(&text[0], len, MPI_CHAR, 0, world);

  std::vector<mps::Material> parsed;
  try {
    parsed = mps::parse_material_file(text, file, update->unit_style);
  } catch (mps::MaterialFileError &e) {
    error->all(FLERR, "Material file error: {}", e.what());
  }
  for (auto &m : parsed) {
    bool known = false;
    for (auto &old : materials)
      if (old.name == m.name) {
        known = true;
        if (old.density != m.density || old.youngs != m.youngs || old.poisson != m.poisson)
          error->all(FLERR, "Material '{}' defined differently in {} and an earlier file", m.name,
                     file);
      }
    if (!known) materials.push_back(m);
  }
}

int MPSMaterials::find(const std::string &name) const
{
  for (size_t m = 0; m < materials.size(); m++)
    if (materials[m].name == name) return static_cast<int>(m);
  return -1;
}

void MPSMaterials::resolve(mps::Kinematics kin, int dim, const FixMPSPlastic *plastic)
{
  laws.clear();
  for (auto &m : materials) {
    mps::MaterialLaw law;
    law.data = m;
    law.elastic = mps::elastic_constants(m.youngs, m.poisson, m.density, kin);
    law.bulk_pairwise = law.elastic.lambda + 2.0 * law.elastic.mu / dim;
    if (plastic) law.hardening = hardening_of(m, plastic->hardening);
    laws.push_back(law);
  }
}

// The hardening law of material m: the one fix mps/plastic names (override), else the one its
// block names, else the only one it gives data for.
mps::Hardening::Law MPSMaterials::hardening_of(const mps::Material &m,
                                               const std::string &override_name) const
{
  std::string name = override_name.empty() ? m.hardening : override_name;
  const auto given = mps::Hardening::given(m.hardening_data);
  if (name.empty()) {
    if (given.empty())
      error->all(FLERR,
                 "fix mps/plastic: material '{}' (file {}, line {}) gives no hardening law: add "
                 "the lines of one of {}",
                 m.name, m.file, m.line, mps::Hardening::choices());
    if (given.size() > 1) {
      std::string list;
      for (const auto &g : given) list += (list.empty() ? "" : ", ") + g;
      error->all(FLERR,
                 "fix mps/plastic: material '{}' (file {}, line {}) gives the data of several "
                 "hardening laws ({}): choose one with 'hardening NAME' in its block, or for "
                 "every material with 'fix mps/plastic hardening NAME'",
                 m.name, m.file, m.line, list);
    }
    name = given[0];
  }
  if (!mps::Hardening::gives(m.hardening_data, name))
    error->all(FLERR,
               "fix mps/plastic hardening {}: material '{}' (file {}, line {}) has no {} data",
               name, m.name, m.file, m.line, name);
  return mps::Hardening::make(name, m.hardening_data, m);
}

std::string MPSMaterials::describe_flow(int m) const
{
  const auto &law = laws[m];
  return law.plastic() ? "    J2 plasticity, " + law.describe() + "\n" : std::string();
}
