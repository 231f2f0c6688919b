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
    law.flow = mps::MaterialLaw::Flow::none;
    if (plastic) {
      const bool want_jc =
          plastic->hardening == FixMPSPlastic::Hardening::johnson_cook ||
          (plastic->hardening == FixMPSPlastic::Hardening::automatic && m.has_johnson_cook);
      if (want_jc) {
        if (!m.has_johnson_cook)
          error->all(FLERR,
                     "fix mps/plastic hardening johnson_cook: material '{}' has no "
                     "johnson_cook line",
                     m.name);
        law.flow = mps::MaterialLaw::Flow::johnson_cook;
        law.jc.p = m.jc;
        law.jc.T_ref = m.reference_temperature;
        law.jc.T_melt = m.melting_temperature;
      } else {
        if (m.curve.empty())
          error->all(FLERR,
                     "fix mps/plastic: material '{}' has neither a 'curve' nor a "
                     "'johnson_cook' line",
                     m.name);
        law.flow = mps::MaterialLaw::Flow::curve;
        law.curve = mps::TabulatedHardening(m.curve, m.youngs);
      }
    }
    laws.push_back(law);
  }
}

std::string MPSMaterials::describe_flow(int m) const
{
  const auto &law = laws[m];
  if (law.flow == mps::MaterialLaw::Flow::curve)
    return fmt::format(
        "    J2 plasticity, tabulated hardening from {} curve points, yield {:.6g}\n",
        law.curve.sigma.size(), law.curve.sigma[0]);
  if (law.flow == mps::MaterialLaw::Flow::johnson_cook)
    return fmt::format(
        "    J2 plasticity, Johnson-Cook A {:.6g} B {:.6g} n {:.6g} C {:.6g} m {:.6g} "
        "rate0 {:.6g} T_ref {:.6g} T_melt {:.6g}, Taylor-Quinney {:.3g}\n",
        law.jc.p.A, law.jc.p.B, law.jc.p.n, law.jc.p.C, law.jc.p.m, law.jc.p.rate0, law.jc.T_ref,
        law.jc.T_melt, law.data.taylor_quinney);
  return std::string();
}
