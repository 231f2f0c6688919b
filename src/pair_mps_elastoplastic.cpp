/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "pair_mps_elastoplastic.h"

#include "fix_mps_plastic.h"
#include "fix_mps_reference.h"
#include "mps_contact.h"
#include "kernel/hyperelastic.h"
#include "kernel/j2.h"
#include "kernel/pairwise.h"
#include "kernel/pairwise_plasticity.h"
#include "kernel/stable_step.h"
#include "kernel/tensor.h"
#include "kernel/virial.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "math_extra.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

using namespace LAMMPS_NS;
using mps::Mat;

static constexpr char FIX_ID[] = "MPS_REFERENCE";

// Call body with a runtime flag turned into std::true_type or std::false_type.
template <class Body> static void with_flag(bool flag, Body &&body)
{
  if (flag)
    body(std::true_type{});
  else
    body(std::false_type{});
}

PairMPSElastoplastic::PairMPSElastoplastic(LAMMPS *lmp)
    : Pair(lmp), form(Formulation::tensor), kin(mps::Kinematics::three_d),
      weight_kind(mps::WeightKind::standard), re_factor(DEFAULT_RE), re_length(0.0),
      alpha_hourglass(DEFAULT_HOURGLASS), break_factor(DEFAULT_BREAK), update_threshold(0.0),
      nupdates(0), have_contact(false), contact_model(new MPSContact(lmp)), type_material(nullptr),
      type_body(nullptr), type_spacing(nullptr), local_limit{INFINITY, 1.0, 0}, step_factor(-1.0),
      setup_estimate(0.0), measuring(false), limit_every(1), limit_due(true), adaptive_step(false),
      warned_step(false), re_pair(nullptr), fixref(nullptr), plastic(nullptr), list_family(nullptr),
      nmax_cache(0), cache_offset(nullptr), cache_j(nullptr), cache_w(nullptr), cache_r0(nullptr),
      cache_capacity(0), cache_stamp(-1), families_fresh(false), nmax_atom(0), volume(nullptr),
      n0(nullptr), shape_inv(nullptr), hg_stiffness(nullptr), defgrad(nullptr), kirchhoff(nullptr),
      theta(nullptr), coef(nullptr), ncoef(0), comm_first(0), comm_count(0), keep_fields(false),
      fixed_groupbit(0), nfixed(0), frozen(nullptr), frozen_valid(false)
{
  single_enable = 0;
  restartinfo = 0;
  // compute pair mps/elastoplastic: [1] touching contact pairs, [2] bonded contact pairs,
  // [3] detached particles (no bond left: fragments or failed particles), [4] reference updates
  nextra = 4;
  pvector = new double[nextra];
  pvector[0] = pvector[1] = pvector[2] = pvector[3] = 0.0;
  one_coeff = 0;
  manybody_flag = 1;
  centroidstressflag = CENTROID_NOTAVAIL;
  // no force lands on ghosts, so f dot r over owned and ghost atoms would miss the images of
  // periodic partners: the pair loops tally the virial themselves
  no_virial_fdotr_compute = 1;
}

PairMPSElastoplastic::~PairMPSElastoplastic()
{
  if (copymode) return;
  delete[] pvector;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(type_material);
    memory->destroy(type_body);
    memory->destroy(type_spacing);
    memory->destroy(re_pair);
  }
  memory->destroy(cache_offset);
  memory->destroy(frozen);
  memory->destroy(cache_j);
  memory->destroy(cache_w);
  memory->destroy(cache_r0);
  memory->destroy(volume);
  memory->destroy(n0);
  memory->destroy(shape_inv);
  memory->destroy(hg_stiffness);
  memory->destroy(defgrad);
  memory->destroy(kirchhoff);
  memory->destroy(theta);
  memory->destroy(coef);
  if (fixref && modify->get_fix_by_id(FIX_ID)) modify->delete_fix(FIX_ID);
  // the sort bin was ours, not the deck's: another pair style picks its own
  if (sort_binsize > 0.0 && atom->userbinsize == sort_binsize) atom->userbinsize = 0.0;
}

// The particles of a type, as the families are built from them, cannot fill more than the box
// around them grown by one spacing on each axis. A mass far too large (the density given as the
// mass, without the l0^d factor) would make l0, re and the ghost cutoff larger than the body, and
// LAMMPS would stop later in its neighbour bins ("box size << cutoff") without naming the cause:
// catch it here, before the neighbour lists, on every rank. A block of particles with the right
// mass fills exactly that region, a jittered or curved body less; factor 1.5 leaves room for odd
// packings.
void PairMPSElastoplastic::check_particle_volumes()
{
  const int ntypes = atom->ntypes, dim = domain->dimension;
  std::vector<double> volume_sum(ntypes + 1, 0.0), lo(3 * (ntypes + 1), INFINITY),
      hi(3 * (ntypes + 1), -INFINITY);
  std::vector<bigint> count(ntypes + 1, 0);
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[t];
    volume_sum[t] += m / materials[type_material[t]].density;
    count[t]++;
    for (int a = 0; a < dim; a++) {
      lo[3 * t + a] = MIN(lo[3 * t + a], atom->x[i][a]);
      hi[3 * t + a] = MAX(hi[3 * t + a], atom->x[i][a]);
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, volume_sum.data(), ntypes + 1, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(MPI_IN_PLACE, count.data(), ntypes + 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(MPI_IN_PLACE, lo.data(), 3 * (ntypes + 1), MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(MPI_IN_PLACE, hi.data(), 3 * (ntypes + 1), MPI_DOUBLE, MPI_MAX, world);
  for (int t = 1; t <= ntypes; t++) {
    if (count[t] == 0) continue;
    const double l0 = type_spacing[t];
    double region = 1.0;
    for (int a = 0; a < dim; a++) region *= hi[3 * t + a] - lo[3 * t + a] + l0;
    if (volume_sum[t] <= 1.5 * region) continue;
    const auto &m = materials[type_material[t]];
    error->all(FLERR,
               "Type {} (material {}): the particle volumes m/rho of its {} particles add up to "
               "{:.6g}, {:.3g} times the {:.6g} of the region they occupy (their bounding box "
               "grown by l0 = (m/rho)^(1/{}) = {:.6g}): the {} too large. The mass of a particle "
               "is rho * l0^{} (rho {:.6g} from the material file, l0 the lattice spacing), not "
               "the density",
               t, m.name, count[t], volume_sum[t], volume_sum[t] / region, region, dim, l0,
               atom->rmass ? "per-atom masses are" : fmt::format("mass {:.6g} is", atom->mass[t]),
               dim, m.density);
  }
}

/* ---------------------------------------------------------------------- */

void PairMPSElastoplastic::settings(int narg, char **arg)
{
  if (narg < 2)
    utils::missing_cmd_args(FLERR, "pair_style mps/elastoplastic",
                            error); // formulation and kinematics are required
  // a re-issued pair_style starts from the defaults, not from the previous settings
  weight_kind = mps::WeightKind::standard;
  re_factor = DEFAULT_RE;
  re_length = 0.0;
  alpha_hourglass = DEFAULT_HOURGLASS;
  break_factor = DEFAULT_BREAK;
  update_threshold = 0.0;
  fixed_group.clear();
  step_factor = -1.0; // measured again at the next setup

  const std::string f = arg[0];
  if (f == "tensor")
    form = Formulation::tensor;
  else if (f == "pairwise")
    form = Formulation::pairwise;
  else
    error->all(FLERR,
               "Unknown pair_style mps/elastoplastic formulation '{}': use tensor or pairwise", f);
  const std::string k = arg[1];
  if (k == "plane_strain")
    kin = mps::Kinematics::plane_strain;
  else if (k == "plane_stress")
    kin = mps::Kinematics::plane_stress;
  else if (k == "3d")
    kin = mps::Kinematics::three_d;
  else
    error->all(FLERR,
               "Unknown pair_style mps/elastoplastic kinematics '{}': use plane_strain, "
               "plane_stress or 3d",
               k);

  for (int iarg = 2; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg)
      error->all(FLERR, "pair_style mps/elastoplastic keyword '{}' needs a value", key);
    if (key == "re") {
      re_factor = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      re_length = 0.0;
      if (re_factor <= 1.0)
        error->all(FLERR, "pair_style mps/elastoplastic re must exceed 1 particle spacing");
    } else if (key == "re/length") {
      re_length = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      re_factor = 0.0;
      if (re_length <= 0.0) error->all(FLERR, "pair_style mps/elastoplastic re/length must be > 0");
    } else if (key == "weight") {
      const std::string w = arg[iarg + 1];
      if (w == "standard")
        weight_kind = mps::WeightKind::standard;
      else if (w == "cubic")
        weight_kind = mps::WeightKind::cubic;
      else
        error->all(FLERR, "Unknown pair_style mps/elastoplastic weight '{}'", w);
    } else if (key == "hourglass") {
      alpha_hourglass = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (alpha_hourglass < 0.0)
        error->all(FLERR, "pair_style mps/elastoplastic hourglass must be >= 0");
    } else if (key == "break") {
      break_factor = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (break_factor < 1.0) error->all(FLERR, "pair_style mps/elastoplastic break must be >= 1");
    } else if (key == "fixed") {
      fixed_group = arg[iarg + 1];
    } else if (key == "update") {
      update_threshold = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (update_threshold < 0.0)
        error->all(FLERR, "pair_style mps/elastoplastic update must be >= 0 (0: never)");
    } else {
      error->all(FLERR, "Unknown pair_style mps/elastoplastic keyword '{}'", key);
    }
  }
  if (update_threshold > 0.0 && form == Formulation::pairwise)
    error->all(FLERR, "pair_style mps/elastoplastic update needs the tensor formulation (the "
                      "pairwise bonds measure strain from their reference length)");
  if (update_threshold > 0.0 && kin == mps::Kinematics::plane_stress)
    error->all(FLERR, "pair_style mps/elastoplastic update is not available with plane_stress");
  if (form == Formulation::pairwise && alpha_hourglass != DEFAULT_HOURGLASS)
    error->warning(FLERR, "pair_style mps/elastoplastic: hourglass has no effect with pairwise");
}

/* ---------------------------------------------------------------------- */

void PairMPSElastoplastic::coeff(int narg, char **arg)
{
  if (!allocated) {
    allocated = 1;
    const int n = atom->ntypes;
    memory->create(setflag, n + 1, n + 1, "pair:setflag");
    memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
    memory->create(type_material, n + 1, "pair:type_material");
    memory->create(type_body, n + 1, "pair:type_body");
    memory->create(type_spacing, n + 1, "pair:type_spacing");
    memory->create(re_pair, n + 1, n + 1, "pair:re_pair");
    contact_model->allocate(n);
    for (int i = 0; i <= n; i++) {
      type_material[i] = -1;
      type_body[i] = 0;
      type_spacing[i] = 0.0;
      // Pair::init() would stop on an unset type with a message that does not name it: every
      // type counts as set, and init_style() names the type that has no material
      for (int j = 0; j <= n; j++) setflag[i][j] = i == j ? 1 : 0;
    }
  }
  if (narg < 3) utils::missing_cmd_args(FLERR, "pair_coeff", error);
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  if (strcmp(arg[2], "contact") == 0) {
    contact_model->parse(ilo, ihi, jlo, jhi, narg - 3, arg + 3, setflag);
    return;
  }

  // pair_coeff I I file material [body N]: type I is made of that material and part of body N
  if (ilo != jlo || ihi != jhi)
    error->all(FLERR,
               "pair_coeff {} {} {}: a material is assigned to types I I (the same range twice)",
               arg[0], arg[1], arg[2]);
  if (narg != 4 && narg != 6)
    error->all(FLERR, "pair_coeff I I file material [body N]: expected 4 or 6 arguments, got {}",
               narg);
  int body = 1;
  if (narg == 6) {
    if (strcmp(arg[4], "body") != 0)
      error->all(FLERR, "Unknown pair_coeff keyword '{}': expected 'body'", arg[4]);
    body = utils::inumeric(FLERR, arg[5], false, lmp);
    if (body < 1) error->all(FLERR, "pair_coeff body id must be >= 1, got {}", body);
  }
  read_material_file(arg[2]);
  const std::string name = arg[3];
  int imat = -1;
  for (size_t m = 0; m < materials.size(); m++)
    if (materials[m].name == name) imat = static_cast<int>(m);
  if (imat < 0) error->all(FLERR, "Material '{}' not found in material file {}", name, arg[2]);

  for (int i = ilo; i <= ihi; i++) {
    type_material[i] = imat;
    type_body[i] = body;
  }
}

// Read a material file on rank 0 (LAMMPS potential search path), parse it on every rank so
// that any error is raised everywhere with the same file and line.
void PairMPSElastoplastic::read_material_file(const std::string &file)
{
  std::string text;
  int ok = 1;
  std::string path;
  if (comm->me == 0) {
    path = utils::get_potential_file_path(file);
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
  // Materials of several files may be combined; a name must mean one material.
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

/* ---------------------------------------------------------------------- */

void PairMPSElastoplastic::init_style()
{
  if (strcmp(update->unit_style, "si") != 0)
    error->all(FLERR,
               "Pair style mps/elastoplastic requires units si (material files are SI), not "
               "units {}",
               update->unit_style);
  if (!atom->tag_enable) error->all(FLERR, "Pair style mps/elastoplastic requires atom IDs");
  if (atom->map_style == Atom::MAP_NONE)
    error->all(FLERR, "Pair style mps/elastoplastic requires an atom map: use 'atom_modify map "
                      "array' before the box is created");
  const int dim = domain->dimension;
  if (dim != mps::space_dimension(kin))
    error->all(FLERR, "Pair style mps/elastoplastic {} does not match dimension {}: use {}",
               mps::kinematics_name(kin), dim, dim == 2 ? "plane_strain or plane_stress" : "3d");

  const int ntypes = atom->ntypes;
  for (int t = 1; t <= ntypes; t++)
    if (type_material[t] < 0)
      error->all(FLERR,
                 "Atom type {} has no material: every type needs 'pair_coeff {} {} file material' "
                 "(pair style mps/elastoplastic)",
                 t, t, t);

  laws.clear();
  for (auto &m : materials) {
    MaterialLaw law;
    law.data = m;
    law.elastic = mps::elastic_constants(m.youngs, m.poisson, m.density, kin);
    law.bulk_pairwise = law.elastic.lambda + 2.0 * law.elastic.mu / dim;
    law.flow = MaterialLaw::Flow::none;
    laws.push_back(law);
  }

  auto plastic_fixes = modify->get_fix_by_style("^mps/plastic$");
  plastic = plastic_fixes.empty() ? nullptr : dynamic_cast<FixMPSPlastic *>(plastic_fixes[0]);
  if (plastic) select_hardening();

  // particle spacing per type from the particle volume m / rho
  std::vector<double> vmax(ntypes + 1, 0.0), all(ntypes + 1, 0.0);
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[t];
    vmax[t] = MAX(vmax[t], m / materials[type_material[t]].density);
  }
  MPI_Allreduce(vmax.data(), all.data(), ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  double remax = 0.0;
  for (int t = 1; t <= ntypes; t++) type_spacing[t] = std::pow(all[t], 1.0 / dim);
  detached_in_run = 0;
  detach_warning_at = 1;
  for (int i = 1; i <= ntypes; i++)
    for (int j = 1; j <= ntypes; j++) {
      const double l0 = MAX(type_spacing[i], type_spacing[j]);
      re_pair[i][j] = re_factor > 0.0 ? re_factor * l0 : re_length;
      if (type_body[i] == type_body[j]) remax = MAX(remax, re_pair[i][j]);
    }
  if (remax <= 0.0) error->all(FLERR, "Pair style mps/elastoplastic: no particle of any type");

  double l0min = 0.0;
  for (int t = 1; t <= ntypes; t++)
    if (type_spacing[t] > 0.0)
      l0min = (l0min == 0.0) ? type_spacing[t] : MIN(l0min, type_spacing[t]);
  if (comm->me == 0 && neighbor->skin > l0min)
    error->warning(FLERR,
                   "Neighbor skin {} exceeds the particle spacing {}: every rebuild and ghost "
                   "exchange then covers far more particles than needed (try 'neighbor {} "
                   "bin')",
                   neighbor->skin, l0min, 0.3 * l0min);

  // Families reach as far as break_factor * re: ghosts must cover that plus the skin.
  const double ghost_range = break_factor * remax + neighbor->skin;
  if (comm->cutghostuser < ghost_range) comm->cutghostuser = ghost_range;

  // LAMMPS sorts atoms in space (every 1000 steps by default) with bins of half the pair
  // cutoff, but same-body pairs report none (families are not on the perpetual list), which
  // turns sorting off. Half the family reach plus the skin is the bin LAMMPS would use, unless
  // the deck chose one with atom_modify sort (or switched sorting off).
  if (atom->sortfreq > 0 && (atom->userbinsize == 0.0 || atom->userbinsize == sort_binsize)) {
    sort_binsize = 0.5 * (remax + neighbor->skin);
    atom->userbinsize = sort_binsize;
  }

  have_contact = contact_model->init(type_body);
  if (contact_model->needs_velocity && !comm->ghost_velocity)
    error->all(FLERR, "pair mps/elastoplastic contact damping or friction needs ghost velocities: "
                      "use 'comm_modify vel yes'");
  if (contact_model->adhesion && !plastic)
    error->all(FLERR, "pair mps/elastoplastic contact adhesion needs fix mps/plastic (the bonding "
                      "criterion is the interface plastic strain)");
  if (have_contact) neighbor->add_request(this, NeighConst::REQ_FULL);

  auto *req = neighbor->add_request(this, NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL);
  // an updated reference finds its partners by their initial distance: those along stretched
  // directions lie beyond re now, but within the break distance
  req->set_cutoff(update_threshold > 0.0 ? break_factor * remax : remax);
  req->set_id(1);

  fixed_groupbit = 0;
  if (!fixed_group.empty()) {
    const int igroup = group->find(fixed_group);
    if (igroup < 0)
      error->all(FLERR, "pair_style mps/elastoplastic fixed: group '{}' does not exist",
                 fixed_group);
    fixed_groupbit = group->bitmask[igroup];
    nfixed = group->count(igroup);
  }
  frozen_valid = false;

  fixref = dynamic_cast<FixMPSReference *>(modify->get_fix_by_id(FIX_ID));
  if (!fixref)
    fixref =
        dynamic_cast<FixMPSReference *>(modify->add_fix(fmt::format("{} all {}", FIX_ID, FIX_ID)));
  cache_stamp = -1;
  // on the configuration the families are built from (later runs may compress the body)
  if (!fixref->built) check_particle_volumes();

  if (plastic && form == Formulation::pairwise) fixref->set_pair_values(2);
  if (update_threshold > 0.0) fixref->enable_fref();
  keep_fields = form == Formulation::tensor &&
                (fixref->fref || !modify->get_compute_by_style("^mps/strain$").empty());
  if (fixref->fref && (form == Formulation::pairwise || kin == mps::Kinematics::plane_stress))
    error->all(FLERR,
               "Pair style mps/elastoplastic {} {} cannot continue a run whose reference "
               "configuration was updated (pair_style ... update)",
               form == Formulation::pairwise ? "pairwise" : "tensor", mps::kinematics_name(kin));
  // the fastest wave the discrete model carries: c_P for tensor; for pairwise also
  // sqrt(mu (d+2) / rho), the stiffness of one bond's deviatoric term, which exceeds c_P below
  // nu ~ 0.3 (measured limits in doc/stability.md)
  type_wave_speed.assign(ntypes + 1, 0.0);
  for (int t = 1; t <= ntypes; t++) {
    const auto &law = laws[type_material[t]];
    type_wave_speed[t] = law.elastic.c_p;
    if (form == Formulation::pairwise)
      type_wave_speed[t] =
          MAX(law.elastic.c_p, std::sqrt(law.elastic.mu * (dim + 2) / law.data.density));
  }
  local_limit = {INFINITY, 1.0, 0};
  ncoef = form == Formulation::tensor ? dim * dim + 1 : (plastic ? 4 : 2);
  comm_count = form == Formulation::tensor ? ncoef : 2;
  comm_forward = comm_count;
  nmax_atom = 0;      // coef may need more columns: reallocate per-atom arrays
  cache_capacity = 0; // and the family cache (|X| is cached for pairwise only)
  print_laws();
}

void PairMPSElastoplastic::select_hardening()
{
  for (auto &law : laws) {
    const auto &m = law.data;
    const bool want_jc =
        plastic->hardening == FixMPSPlastic::Hardening::johnson_cook ||
        (plastic->hardening == FixMPSPlastic::Hardening::automatic && m.has_johnson_cook);
    if (want_jc) {
      if (!m.has_johnson_cook)
        error->all(FLERR,
                   "fix mps/plastic hardening johnson_cook: material '{}' has no "
                   "johnson_cook line",
                   m.name);
      law.flow = MaterialLaw::Flow::johnson_cook;
      law.jc.p = m.jc;
      law.jc.T_ref = m.reference_temperature;
      law.jc.T_melt = m.melting_temperature;
    } else {
      if (m.curve.empty())
        error->all(FLERR,
                   "fix mps/plastic: material '{}' has neither a 'curve' nor a "
                   "'johnson_cook' line",
                   m.name);
      law.flow = MaterialLaw::Flow::curve;
      law.curve = mps::TabulatedHardening(m.curve, m.youngs);
    }
  }
}

void PairMPSElastoplastic::print_laws()
{
  // the fastest particle, for the time-step estimate (collective: before rank 0 goes alone)
  double vmax = 0.0, vmax_all = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    const double *v = atom->v[i];
    vmax = MAX(vmax, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
  }
  MPI_Allreduce(&vmax, &vmax_all, 1, MPI_DOUBLE, MPI_MAX, world);
  double dtmin = INFINITY;
  for (int t = 1; t <= atom->ntypes; t++)
    if (type_spacing[t] > 0.0)
      dtmin = MIN(dtmin, type_spacing[t] / (type_wave_speed[t] + vmax_all));
  const auto dt_fixes = modify->get_fix_by_style("^mps/dt$");
  adaptive_step = !dt_fixes.empty();
  setup_estimate = dtmin;
  // the estimate costs 2.6 % of the instructions of a step (callgrind, paper's scene): computed
  // every step that fix mps/dt reads it, else every LIMIT_CHECK_EVERY steps for the warning
  limit_every = adaptive_step ? dt_fixes[0]->nevery : LIMIT_CHECK_EVERY;
  // a time step set to the printed estimate (6 digits) counts as at or above it: runs at the
  // estimate can gain energy (doc/stability.md)
  const bool above = update->dt > (1.0 - PRINT_PRECISION) * dtmin;
  warned_step = above; // no second warning from the run's checks (every rank)
  if (comm->me != 0) return;
  std::string s =
      fmt::format("pair mps/elastoplastic: {} formulation, {} kinematics, weight {}",
                  form == Formulation::tensor ? "tensor" : "pairwise", mps::kinematics_name(kin),
                  weight_kind == mps::WeightKind::standard ? "standard" : "cubic");
  if (form == Formulation::tensor) s += fmt::format(", hourglass {}", alpha_hourglass);
  s += fmt::format(", break {}", break_factor);
  if (update_threshold > 0.0) s += fmt::format(", update {}", update_threshold);
  if (fixed_groupbit)
    s += fmt::format(", fixed group {} ({} particles: their forces are not computed)", fixed_group,
                     nfixed);
  s += "\n";
  // explicit central differences are stable for dt < 2/omega_max. The particle-scale mode has
  // omega_max ~ 2 c / l0 (type_wave_speed); a moving particle shortens the limit further, as in
  // any CFL condition: dt < l0 / (c + |v|).
  for (int t = 1; t <= atom->ntypes; t++) {
    const auto &law = laws[type_material[t]];
    const double l0 = type_spacing[t];
    const double dt = l0 / type_wave_speed[t];
    s += fmt::format("  type {} body {} material {}: l0 {:.6g} re {:.6g} lambda {:.6g} mu {:.6g} "
                     "c_P {:.6g} c_S {:.6g} c_bar {:.6g} stable dt estimate {:.6g}\n",
                     t, type_body[t], law.data.name, l0, re_pair[t][t], law.elastic.lambda,
                     law.elastic.mu, law.elastic.c_p, law.elastic.c_s, law.elastic.c_bar, dt);
    if (law.flow == MaterialLaw::Flow::curve)
      s +=
          fmt::format("    J2 plasticity, tabulated hardening from {} curve points, yield {:.6g}\n",
                      law.curve.sigma.size(), law.curve.sigma[0]);
    else if (law.flow == MaterialLaw::Flow::johnson_cook)
      s += fmt::format(
          "    J2 plasticity, Johnson-Cook A {:.6g} B {:.6g} n {:.6g} C {:.6g} m {:.6g} "
          "rate0 {:.6g} T_ref {:.6g} T_melt {:.6g}, Taylor-Quinney {:.3g}\n",
          law.jc.p.A, law.jc.p.B, law.jc.p.n, law.jc.p.C, law.jc.p.m, law.jc.p.rate0, law.jc.T_ref,
          law.jc.T_melt, law.data.taylor_quinney);
  }
  s += fmt::format("  stable dt estimate {:.6g} with the fastest particle ({:.6g} m/s): "
                   "min over types of l0 / (c + v)\n",
                   dtmin, vmax_all);
  if (adaptive_step) s += "  the time step is set by fix mps/dt\n";
  if (sort_binsize > 0.0 && atom->userbinsize == sort_binsize)
    s += fmt::format("  atoms sorted in space every {} steps with bins of {:.6g} (half of re + "
                     "skin; atom_modify sort changes it)\n",
                     atom->sortfreq, sort_binsize);
  utils::logmesg(lmp, s);
  if (above && !adaptive_step)
    error->warning(FLERR,
                   "Time step {} exceeds the mps/elastoplastic stable estimate {} (l0 / (c + v) "
                   "with the fastest particle at {} m/s)",
                   update->dt, dtmin, vmax_all);
}

double PairMPSElastoplastic::init_one(int i, int j)
{
  // Same-body pairs interact through families, not the perpetual neighbour list.
  if (type_body[i] == type_body[j]) return 0.0;
  return contact_model->resolve(i, j, materials[type_material[i]], materials[type_material[j]],
                                type_spacing[i], type_spacing[j], domain->dimension);
}

void PairMPSElastoplastic::init_list(int id, NeighList *ptr)
{
  if (id == 1)
    list_family = ptr;
  else
    list = ptr;
}

/* ---------------------------------------------------------------------- */

void PairMPSElastoplastic::grow_atom_arrays()
{
  if (atom->nmax <= nmax_atom) return;
  nmax_atom = atom->nmax;
  memory->destroy(volume);
  memory->destroy(n0);
  memory->destroy(shape_inv);
  memory->destroy(hg_stiffness);
  memory->destroy(defgrad);
  memory->destroy(kirchhoff);
  memory->destroy(theta);
  memory->destroy(coef);
  // only what the formulation uses; F and tau of the tensor formulation only when something
  // reads them (compute mps/strain, a reference update)
  memory->create(volume, nmax_atom, "pair:volume");
  if (form == Formulation::tensor) {
    memory->create(shape_inv, nmax_atom, 9, "pair:shape_inv");
    memory->create(hg_stiffness, nmax_atom, "pair:hg_stiffness");
    if (keep_fields) {
      memory->create(defgrad, nmax_atom, 9, "pair:defgrad");
      memory->create(kirchhoff, nmax_atom, 9, "pair:kirchhoff");
    }
  } else {
    memory->create(n0, nmax_atom, "pair:n0");
    memory->create(theta, nmax_atom, "pair:theta");
  }
  // one more column for the plastic strain of ghosts when contact adhesion needs it
  memory->create(coef, nmax_atom, ncoef + 1, "pair:coef");
  cache_stamp = -1;
}

void PairMPSElastoplastic::build_families()
{
  neighbor->build_one(list_family);
  const int *type = atom->type;
  double **x = atom->x;
  fixref->build(list_family, [&](int i, int j) { return joins_family(i, j, false); });
  tagint bad = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (fixref->npartner[i] == 0 && (bad == 0 || atom->tag[i] < bad)) bad = atom->tag[i];
  std::string message;
  if (bad > 0) {
    const int t = type[atom->map(bad)];
    message = fmt::format("Atom {} has no family: no particle of its body lies within re = {:.6g} "
                          "(re from the spacing l0 = (m/rho)^(1/d) = {:.6g} of type {}: check "
                          "the mass)",
                          bad, re_pair[t][t], type_spacing[t], t);
  }
  collective_error(bad, message);

  // A partner closer than half the spacing is an overlap (two particles on one site) or a mass
  // that does not match the lattice, which sets l0, re and the volumes: both are input errors.
  bad = 0;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < fixref->npartner[i]; k++) {
      const int j = domain->closest_image(i, atom->map(fixref->partner[i][k]));
      const double r = std::sqrt(MathExtra::distsq3(x[i], x[j]));
      const double l0 = MIN(type_spacing[type[i]], type_spacing[type[j]]);
      if (r >= 0.5 * l0 || (bad > 0 && atom->tag[i] >= bad)) continue;
      bad = atom->tag[i];
      message = r == 0.0
                    ? fmt::format("Atoms {} and {} of body {} coincide (both at {:.6g} "
                                  "{:.6g} {:.6g}): remove one of them",
                                  bad, atom->tag[j], type_body[type[i]], x[i][0], x[i][1], x[i][2])
                    : fmt::format("Atoms {} and {} of body {} are {:.6g} apart, less than half "
                                  "the particle spacing l0 = (m/rho)^(1/d) = {:.6g}: the "
                                  "particles overlap, or the mass does not match the lattice "
                                  "(set 'mass', or the per-atom masses with 'set ... mass')",
                                  bad, atom->tag[j], type_body[type[i]], r, l0);
    }
  collective_error(bad, message);
}

inline double PairMPSElastoplastic::signal_speed(int i) const
{
  const double *v = atom->v[i];
  return type_wave_speed[atom->type[i]] + std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

PairMPSElastoplastic::StepLimit PairMPSElastoplastic::stable_step() const
{
  struct {
    double dt;
    int tag;
  } mine = {local_limit.dt, static_cast<int>(local_limit.tag)}, first;
  MPI_Allreduce(&mine, &first, 1, MPI_DOUBLE_INT, MPI_MINLOC, world);
  const double s = (mine.dt == first.dt && mine.tag == first.tag) ? local_limit.stretch : INFINITY;
  StepLimit all = {first.dt, 0.0, static_cast<tagint>(first.tag)};
  MPI_Allreduce(&s, &all.stretch, 1, MPI_DOUBLE, MPI_MIN, world);
  return all;
}

// Warn once per run when the time step exceeds the current estimate (compressed particles need
// smaller steps than the setup's l0 / (c + v)): checked every LIMIT_CHECK_EVERY steps until then.
void PairMPSElastoplastic::check_step()
{
  const int mine = update->dt > (1.0 - PRINT_PRECISION) * local_limit.dt ? 1 : 0;
  int any = 0;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, world);
  if (!any) return;
  const auto lim = stable_step();
  warned_step = true;
  if (comm->me == 0)
    error->warning(
        FLERR,
        "Step {}: the time step {:.6g} exceeds the mps/elastoplastic stable estimate {:.6g} "
        "set by atom {} (smallest principal stretch {:.4g}): use fix mps/dt or a "
        "smaller time step",
        update->ntimestep, update->dt, lim.dt, lim.tag, lim.stretch);
}

// Raise on every rank the error that one rank found about atom bad_tag (0: none found here):
// the lowest offending ID wins, so the message does not depend on the decomposition, and no
// rank is left waiting in a collective while another stops.
void PairMPSElastoplastic::collective_error(tagint bad_tag, const std::string &message)
{
  int mine[2] = {bad_tag > 0 ? static_cast<int>(bad_tag) : INT_MAX, comm->me}, first[2];
  MPI_Allreduce(mine, first, 1, MPI_2INT, MPI_MINLOC, world);
  if (first[0] == INT_MAX) return;
  std::string text = comm->me == first[1] ? message : std::string();
  int len = static_cast<int>(text.size());
  MPI_Bcast(&len, 1, MPI_INT, first[1], world);
  text.resize(len);
  MPI_Bcast(&text[0], len, MPI_CHAR, first[1], world);
  error->all(FLERR, text);
}

int PairMPSElastoplastic::partners(int i) const
{
  return fixref && fixref->built ? fixref->npartner[i] : 0;
}

// A detached particle flies on as a free particle: it can leave a fixed box ("Lost atoms") or
// spoil a measure of its body's extent, so say so, naming the lowest detached atom ID and its
// position. Once per run, then again each time the run's count has doubled (collective).
void PairMPSElastoplastic::warn_detached(bigint count, tagint first, const double *at)
{
  int mine[2] = {first > 0 ? static_cast<int>(first) : INT_MAX, comm->me}, lowest[2];
  MPI_Allreduce(mine, lowest, 1, MPI_2INT, MPI_MINLOC, world);
  double where[3] = {at[0], at[1], at[2]};
  MPI_Bcast(where, 3, MPI_DOUBLE, lowest[1], world);
  detached_in_run += count;
  if (detached_in_run < detach_warning_at) return;
  detach_warning_at = 2 * detached_in_run;
  if (comm->me == 0)
    error->warning(FLERR,
                   "Step {}: {} particle{} detached from {} body ({} in this run; atom {} at "
                   "{:.6g} {:.6g} {:.6g}): reached the failure strain or lost {} family. A "
                   "detached particle flies on freely and can leave a fixed box or spoil "
                   "measures of the body's extent (compute mps/strain partners finds them: "
                   "doc/fix_mps_plastic.rst)",
                   update->ntimestep, count, count > 1 ? "s" : "", count > 1 ? "their" : "its",
                   detached_in_run, lowest[0], where[0], where[1], where[2],
                   count > 1 ? "their" : "its");
}

// With a failure strain, a bonded particle that reached it is detached at the next step, not at
// the next neighbour-list rebuild (one reduction per step, paid only with the keyword).
bool PairMPSElastoplastic::failure_pending() const
{
  if (!plastic || plastic->failure_strain <= 0.0) return false;
  int mine = 0, all = 0;
  for (int i = 0; i < atom->nlocal && !mine; i++)
    mine = cache_offset[i + 1] > cache_offset[i] && plastic->state[i][6] >= plastic->failure_strain;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MAX, world);
  return all > 0;
}

bool PairMPSElastoplastic::needs_refresh() const
{
  return cache_stamp < 0 || neighbor->ago == 0 || nmax_cache < atom->nlocal + 1;
}

template <int D, bool PERIODIC>
inline void PairMPSElastoplastic::reference_vector(int i, int j, double *X) const
{
  double **x0 = fixref->x0;
  for (int a = 0; a < D; a++) X[a] = x0[j][a] - x0[i][a];
  if constexpr (PERIODIC) {
    const int *periodic = domain->periodicity;
    for (int a = 0; a < D; a++)
      if (periodic[a]) {
        const double L = fixref->prd0[a];
        if (X[a] > 0.5 * L)
          X[a] -= L;
        else if (X[a] < -0.5 * L)
          X[a] += L;
      }
  }
}

// Map partner IDs to local indices (closest image), drop bonds longer than break * re, and
// recompute the per-particle reference data of the families. A particle that can no longer
// carry stress (its family no longer spans the space after bonds broke, or its plastic strain
// reached the failure strain of fix mps/plastic) is detached: all its bonds are dropped, at both
// ends, and it moves on as a free particle that only touches other bodies. Dropping them can
// leave a partner degenerate in turn, hence the loop.
void PairMPSElastoplastic::refresh_cache()
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int *type = atom->type;

  if (nmax_cache < nlocal + 1) {
    nmax_cache = atom->nmax + 1;
    memory->destroy(cache_offset);
    memory->create(cache_offset, nmax_cache, "pair:cache_offset");
    memory->destroy(frozen);
    memory->create(frozen, nmax_cache, "pair:frozen");
  }
  int total = 0;
  for (int i = 0; i < nlocal; i++) total += fixref->npartner[i];
  if (total > cache_capacity) {
    cache_capacity = total + total / 8 + 16;
    memory->destroy(cache_j);
    memory->create(cache_j, cache_capacity, "pair:cache_j");
    memory->destroy(cache_w);
    memory->create(cache_w, cache_capacity, "pair:cache_w");
    memory->destroy(cache_r0);
    if (form == Formulation::pairwise) memory->create(cache_r0, cache_capacity, "pair:cache_r0");
  }
  for (int i = 0; i < nall; i++) {
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[type[i]];
    volume[i] = m / materials[type_material[type[i]]].density;
  }

  // which particles had bonds before this refresh: those left with none are newly detached
  // (flagged below, or every bond stretched beyond break or lost to detached partners)
  had_bonds.assign(nlocal, 0);
  for (int i = 0; i < nlocal; i++) had_bonds[i] = fixref->npartner[i] > 0;
  map_families();
  const bool fresh = families_fresh;
  families_fresh = false;
  // coef's spare column carries the detach flags to the ghosts
  while (family_geometry(fresh) > 0) {
    forward_spare_column();
    bigint dropped = 0, all = 0;
    for (int i = 0; i < nlocal; i++) {
      const bool free_i = coef[i][ncoef] > 0.5;
      // backwards: drop_partner moves the last partner, already examined, into slot k
      for (int k = fixref->npartner[i] - 1; k >= 0; k--)
        if (free_i || coef[cache_j[cache_offset[i] + k]][ncoef] > 0.5) {
          fixref->drop_partner(i, k);
          dropped++;
        }
    }
    MPI_Allreduce(&dropped, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (all == 0) break;
    map_families();
  }
  cache_stamp = 1;
  bigint newly_detached = 0, all_detached = 0;
  tagint first_detached = 0;
  double first_at[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < nlocal; i++)
    if (had_bonds[i] && fixref->npartner[i] == 0) {
      newly_detached++;
      if (first_detached == 0 || atom->tag[i] < first_detached) {
        first_detached = atom->tag[i];
        memcpy(first_at, atom->x[i], sizeof(first_at));
      }
    }
  MPI_Allreduce(&newly_detached, &all_detached, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all_detached > 0) warn_detached(all_detached, first_detached, first_at);

  // particles of the fixed group: 1 = skip the force, 2 = also the stress (the whole family is
  // fixed, so no moving particle reads its coefficients, and they do not change). Valid for
  // this local order: the coefficients kept from the last step may be reused from the next one.
  frozen_valid = false;
  const int *mask = atom->mask;
  for (int i = 0; i < nlocal; i++) {
    frozen[i] = 0;
    if (!(mask[i] & fixed_groupbit)) continue;
    frozen[i] = 2;
    for (int c = cache_offset[i]; c < cache_offset[i + 1]; c++)
      if (!(mask[cache_j[c]] & fixed_groupbit)) frozen[i] = 1;
  }
}

// cache_j (local index of each partner, closest image) from the partner IDs, dropping bonds
// stretched beyond break * re.
void PairMPSElastoplastic::map_families()
{
  const int nlocal = atom->nlocal;
  double **x = atom->x;
  const int *type = atom->type;
  int *npartner = fixref->npartner;
  tagint **partner = fixref->partner;
  int m = 0;
  for (int i = 0; i < nlocal; i++) {
    cache_offset[i] = m;
    for (int k = 0; k < npartner[i]; k++) {
      int j = atom->map(partner[i][k]);
      bool keep = j >= 0;
      if (keep) {
        j = domain->closest_image(i, j);
        const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
        const double rb = break_factor * re_pair[type[i]][type[j]];
        keep = dx * dx + dy * dy + dz * dz <= rb * rb;
      }
      if (!keep) {
        fixref->drop_partner(i, k--);
        continue;
      }
      cache_j[m++] = j;
    }
  }
  cache_offset[nlocal] = m;
}

// Weights, number densities, hourglass stiffnesses and (tensor) inverse shape tensors of the
// cached families; flags in coef[i][ncoef] the owned particles to detach and returns their
// number (over all ranks) among those that still have bonds. On families just built, a
// degenerate one is the deck's error, not fracture: stop.
int PairMPSElastoplastic::family_geometry(bool fresh)
{
  const int nlocal = atom->nlocal;
  const int dim = domain->dimension;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const bool periodic = domain->xperiodic || domain->yperiodic || domain->zperiodic;
  const double failure = plastic ? plastic->failure_strain : 0.0;
  tagint bad = 0, renumbered = 0, renumbered_partner = 0;
  double renumbered_distance = 0.0;
  std::string message;
  int detach = 0;
  if (fixref->fref) invert_fref();
  for (int i = 0; i < nlocal; i++) {
    const int itype = type[i];
    Mat<3> K = Mat<3>::zero();
    double sum_w = 0.0, sum_wr2 = 0.0;
    for (int c = cache_offset[i]; c < cache_offset[i + 1]; c++) {
      const int j = cache_j[c];
      double X[3] = {0.0, 0.0, 0.0};
      if (periodic)
        reference_vector<3, true>(i, j, X);
      else
        reference_vector<3, false>(i, j, X);
      const double r2 = X[0] * X[0] + X[1] * X[1] + X[2] * X[2];
      const double r0 = std::sqrt(r2);
      // stored in single precision (half the bytes of the largest per-partner array): every sum
      // uses the stored value, so the operators stay exact and the forces an exact gradient
      const double d0 = fixref->fref ? initial_distance(i, j, X) : r0;
      const double re = re_pair[itype][type[j]];
      cache_w[c] = static_cast<float>(mps::weight(weight_kind, d0, re));
      // a partner found within re can only lie beyond it if the IDs it is known by now belong
      // to other particles (IDs renumbered after the families were built)
      if (d0 > (1.0 + 1e-9) * re && std::isfinite(d0) && (renumbered == 0 || tag[i] < renumbered))
        renumbered = tag[i], renumbered_partner = tag[j], renumbered_distance = d0 / re;
      const double w = cache_w[c];
      if (cache_r0) cache_r0[c] = r0;
      sum_w += w;
      sum_wr2 += w * r2;
      mps::accumulate_outer<3>(K, w, X, X);
    }
    const double mu = laws[type_material[itype]].elastic.mu;
    if (form == Formulation::tensor)
      hg_stiffness[i] = sum_wr2 > 0.0 ? alpha_hourglass * mu * volume[i] / sum_wr2 : 0.0;
    else
      n0[i] = sum_w;
    const bool bonded = cache_offset[i + 1] > cache_offset[i];
    bool ok = bonded;
    if (bonded && form == Formulation::tensor) {
      Mat<3> A3 = Mat<3>::zero();
      if (dim == 2) {
        Mat<2> A;
        ok = mps::invert(mps::in_plane(K), A);
        if (ok) A3 = mps::embed(A, 0.0);
      } else {
        ok = mps::invert(K, A3);
      }
      memcpy(shape_inv[i], &A3.a[0][0], 9 * sizeof(double));
    }
    if (!ok && bonded && fresh && (bad == 0 || tag[i] < bad)) {
      bad = tag[i];
      message = fmt::format("Atom {} has a degenerate family ({} partners do not span {} "
                            "dimensions): the tensor formulation needs a non-degenerate "
                            "neighbourhood",
                            tag[i], cache_offset[i + 1] - cache_offset[i], dim);
    }
    const bool failed = failure > 0.0 && plastic->state[i][6] >= failure;
    coef[i][ncoef] = bonded && (!ok || failed) ? 1.0 : 0.0;
    if (coef[i][ncoef] > 0.5) detach++;
  }
  collective_error(renumbered,
                   renumbered == 0
                       ? std::string()
                       : fmt::format("Atom {}'s family partner {} lies {:.4g} re from it in the "
                                     "reference configuration, where every partner lies within re: "
                                     "the atom IDs changed after the families were built "
                                     "(delete_atoms renumbers them unless given 'compress no', "
                                     "reset_atoms id renumbers them). Families are kept by atom ID",
                                     renumbered, renumbered_partner, renumbered_distance));
  collective_error(bad, message);
  int all = 0;
  MPI_Allreduce(&detach, &all, 1, MPI_INT, MPI_SUM, world);
  return all;
}

/* ---------------------------------------------------------------------- */

void PairMPSElastoplastic::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  grow_atom_arrays();
  if (!fixref->built) {
    build_families();
    families_fresh = true;
    cache_stamp = -1;
  }
  if (needs_refresh()) {
    refresh_cache();
    if (have_contact) contact_model->refresh(list);
  } else if (failure_pending()) {
    refresh_cache();
  }

  if (step_factor < 0.0) {
    measure_linear_limit();
    ev_init(eflag, vflag);
  }

  limit_due = update->setupflag || update->ntimestep % limit_every == 0;
  const bool ev = eflag_either != 0;
  const bool vir = vflag_either != 0;
  const int dim = domain->dimension;
  internal_forces(ev, vir);

  if (limit_due && !warned_step && !adaptive_step) check_step();
  frozen_valid = fixed_groupbit != 0;
  pvector[0] = pvector[1] = 0.0;
  pvector[2] = 0.0;
  pvector[3] = comm->me == 0 ? static_cast<double>(nupdates) : 0.0; // summed over ranks
  for (int i = 0; i < atom->nlocal; i++)
    if (cache_offset[i] == cache_offset[i + 1]) pvector[2] += 1.0;
  if (have_contact) {
    if (contact_model->adhesion) {
      for (int i = 0; i < atom->nlocal; i++) coef[i][ncoef] = plastic->trial[i][6];
      forward_spare_column();
    }
    const MPSContact::Tally t{eflag_global, eflag_atom, vflag_global, vflag_atom,  &eng_vdwl,
                              eatom,        virial,     vatom,        &pvector[0], &pvector[1]};
    const double *const *strain = contact_model->adhesion ? coef : nullptr;
    std::string message;
    tagint bad = 0;
    with_flag(ev, [&](auto e) {
      with_flag(vir, [&](auto v) {
        constexpr bool E = decltype(e)::value, V = decltype(v)::value;
        bad = dim == 2 ? contact_model->compute<2, E, V>(strain, ncoef, t, message)
                       : contact_model->compute<3, E, V>(strain, ncoef, t, message);
      });
    });
    collective_error(bad, message);
  }
}

// The internal (family) forces on the owned atoms, added to f.
void PairMPSElastoplastic::internal_forces(bool ev, bool vir)
{
  const bool periodic = domain->xperiodic || domain->yperiodic || domain->zperiodic;
  const int dim = domain->dimension;
  // one instantiation of the loops per combination, so a scene pays only for what it uses
  with_flag(ev, [&](auto e) {
    with_flag(vir, [&](auto v) {
      with_flag(periodic, [&](auto p) {
        with_flag(plastic != nullptr, [&](auto pl) {
          constexpr bool E = decltype(e)::value, V = decltype(v)::value;
          constexpr bool P = decltype(p)::value, PL = decltype(pl)::value;
          if (form == Formulation::tensor) {
            if (dim == 2)
              this->template compute_tensor<2, E, V, P, PL>();
            else
              this->template compute_tensor<3, E, V, P, PL>();
          } else {
            if (dim == 2)
              this->template compute_pairwise<2, E, V, P, PL>();
            else
              this->template compute_pairwise<3, E, V, P, PL>();
          }
        });
      });
    });
  });
}

// A number in [-1, 1) from an atom ID and a component (splitmix64): the same start vector of
// the power iteration on any decomposition.
static double unit_hash(tagint tag, int component)
{
  uint64_t z =
      static_cast<uint64_t>(tag) * 3u + static_cast<uint64_t>(component) + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-52 - 1.0;
}

// The exact linear time-step limit of the particles as they are at the first setup: velocity
// Verlet is stable for dt < 2 / omega_max, omega_max^2 the largest eigenvalue of M^-1 K. Power
// iteration on the internal forces at x + eps u (K u = -f / eps; the Rayleigh quotient rises to
// omega_max^2 from below). Free surfaces, corners, jitter and mixed materials put it below the
// lattice value l0 / c (doc/stability.md); step_factor = min(1, its ratio to min l0 / c) scales
// every estimate of the style. Contact is left out (bodies are apart or just touching at
// setup); held particles (keyword fixed) and detached ones do not move.
void PairMPSElastoplastic::measure_linear_limit()
{
  const int nlocal = atom->nlocal, dim = domain->dimension;
  double **x = atom->x, **f = atom->f;
  const int *type = atom->type, *mask = atom->mask;
  auto moving = [&](int i) {
    return cache_offset[i + 1] > cache_offset[i] && !(fixed_groupbit && (mask[i] & fixed_groupbit));
  };
  auto mass_of = [&](int i) { return atom->rmass ? atom->rmass[i] : atom->mass[type[i]]; };
  double l0c = INFINITY, l0min = INFINITY;
  for (int t = 1; t <= atom->ntypes; t++)
    if (type_spacing[t] > 0.0) {
      l0c = MIN(l0c, type_spacing[t] / type_wave_speed[t]);
      l0min = MIN(l0min, type_spacing[t]);
    }
  const double eps = 1e-6 * l0min;
  std::vector<double> x0(3 * nlocal), u(3 * nlocal, 0.0);
  for (int i = 0; i < nlocal; i++)
    for (int a = 0; a < 3; a++) {
      x0[3 * i + a] = x[i][a];
      if (moving(i) && a < dim) u[3 * i + a] = unit_hash(atom->tag[i], a);
    }
  // u scaled to a largest component of 1, so that no particle moves by more than eps (the
  // iterates concentrate on a few particles: a surface or corner mode)
  auto normalise = [&]() {
    double local = 0.0, all = 0.0;
    for (const auto c : u) local = MAX(local, std::fabs(c));
    MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_MAX, world);
    const double s = all > 0.0 ? 1.0 / all : 0.0;
    for (auto &c : u) c *= s;
    return all > 0.0;
  };
  double omega2 = 0.0;
  int iterations = 0;
  measuring = true;
  frozen_valid = false;
  ev_init(0, 0);
  limit_due = false;
  if (normalise()) {
    for (; iterations < LINEAR_LIMIT_ITERATIONS; iterations++) {
      for (int i = 0; i < nlocal; i++)
        for (int a = 0; a < 3; a++) {
          x[i][a] = x0[3 * i + a] + eps * u[3 * i + a];
          f[i][a] = 0.0;
        }
      comm->forward_comm();
      internal_forces(false, false);
      double local[2] = {0.0, 0.0}, all[2]; // u.K u, u.M u
      for (int i = 0; i < nlocal; i++)
        for (int a = 0; a < 3; a++) {
          local[0] -= u[3 * i + a] * f[i][a] / eps;
          local[1] += mass_of(i) * u[3 * i + a] * u[3 * i + a];
        }
      MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_SUM, world);
      if (all[1] > 0.0) omega2 = MAX(omega2, all[0] / all[1]); // the Rayleigh quotient
      for (int i = 0; i < nlocal; i++)
        for (int a = 0; a < 3; a++)
          u[3 * i + a] = moving(i) && a < dim ? -f[i][a] / (eps * mass_of(i)) : 0.0;
      if (!normalise()) break;
    }
  }
  for (int i = 0; i < nlocal; i++)
    for (int a = 0; a < 3; a++) {
      x[i][a] = x0[3 * i + a];
      f[i][a] = 0.0;
    }
  comm->forward_comm();
  measuring = false;
  frozen_valid = false;

  // the Rayleigh quotient converges from below: a margin on omega; three digits, so that the
  // factor does not depend on the summation order of the ranks
  const double dt_linear =
      omega2 > 0.0 ? 2.0 / (LINEAR_LIMIT_MARGIN * std::sqrt(omega2)) : INFINITY;
  step_factor = std::isfinite(l0c) ? std::floor(1000.0 * MIN(1.0, dt_linear / l0c)) / 1000.0 : 1.0;
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "pair mps/elastoplastic: linear limit of the particles as set up 2/omega_max "
                   "{:.6g} ({:.4g} min l0/c, {} force evaluations): the estimates are scaled "
                   "by {:.4g}, stable dt estimate {:.6g} with the fastest particle\n",
                   dt_linear, dt_linear / l0c, iterations, step_factor,
                   step_factor * setup_estimate);
}

// Each pair is visited from both ends: tally half the pair virial per visit.
template <int D>
void PairMPSElastoplastic::tally_half_virial(int i, const double *dx, const double *fij)
{
  double v[6];
  mps::half_pair_virial<D>(dx, fij, v);
  if (vflag_global)
    for (int n = 0; n < 6; n++) virial[n] += v[n];
  if (vflag_atom)
    for (int n = 0; n < 6; n++) vatom[i][n] += v[n];
}

// Kirchhoff stress and strain energy density of one particle: neo-Hookean, or J2 with the
// plastic state of fix mps/plastic (trial state written for the fix to commit).
template <bool PLASTIC>
bool PairMPSElastoplastic::tensor_stress(int i, const MaterialLaw &law, const Mat<3> &F3,
                                         Mat<3> &tau, double &W)
{
  if constexpr (!PLASTIC) {
    return mps::neo_hookean<3>(F3, law.elastic.bulk, law.elastic.mu, tau, W);
  } else {
    double *st = plastic->state[i];
    double *tr = plastic->trial[i];
    if (st[7] < 0.0) st[7] = law.data.reference_temperature;
    mps::J2State js;
    js.cp_inv.a[0][0] = st[0];
    js.cp_inv.a[1][1] = st[1];
    js.cp_inv.a[2][2] = st[2];
    js.cp_inv.a[0][1] = js.cp_inv.a[1][0] = st[3];
    js.cp_inv.a[0][2] = js.cp_inv.a[2][0] = st[4];
    js.cp_inv.a[1][2] = js.cp_inv.a[2][1] = st[5];
    js.alpha = st[6];
    const double alpha_n = st[6], T_n = st[7], dt = update->dt;
    mps::J2Result r;
    bool ok;
    if (law.flow == MaterialLaw::Flow::johnson_cook) {
      auto flow = [&](double da, double &sy, double &dsy) {
        law.jc.eval_increment(alpha_n, da, dt, T_n, sy, dsy);
      };
      ok = mps::j2_update(F3, law.elastic.bulk, law.elastic.mu, flow, js, r);
    } else {
      auto flow = [&](double da, double &sy, double &dsy) {
        law.curve.eval(alpha_n + da, sy, dsy);
      };
      ok = mps::j2_update(F3, law.elastic.bulk, law.elastic.mu, flow, js, r);
    }
    if (!ok) return false;
    tau = r.tau;
    W = r.energy;
    tr[0] = js.cp_inv.a[0][0];
    tr[1] = js.cp_inv.a[1][1];
    tr[2] = js.cp_inv.a[2][2];
    tr[3] = js.cp_inv.a[0][1];
    tr[4] = js.cp_inv.a[0][2];
    tr[5] = js.cp_inv.a[1][2];
    tr[6] = js.alpha;
    // adiabatic heating: a fraction (Taylor-Quinney) of the plastic work per reference volume
    const double work = r.sigma_y * r.dalpha;
    const double rho_cp = law.data.density * law.data.specific_heat;
    tr[7] = T_n + (rho_cp > 0.0 ? law.data.taylor_quinney * work / rho_cp : 0.0);
    tr[8] = st[8] + volume[i] * work;
    return true;
  }
}

// Whether the largest |F_ab - delta_ab| (squared, on this rank) calls for a reference update.
bool PairMPSElastoplastic::update_due(double max_distortion2) const
{
  if (update_threshold <= 0.0) return false;
  double all = 0.0;
  MPI_Allreduce(&max_distortion2, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  return all > update_threshold * update_threshold;
}

// Move the reference configuration to the current one (updated Lagrangian): fref takes the
// material deformation gradient just computed, and the families are rebuilt from the particles
// of the same body now within re, with their reference positions, weights and shape tensors.
// Detached particles stay detached: they take no part in the new families.
void PairMPSElastoplastic::update_reference()
{
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    const bool bonded = cache_offset[i + 1] > cache_offset[i];
    if (bonded) memcpy(fixref->fref[i], defgrad[i], 9 * sizeof(double));
    coef[i][ncoef] = bonded ? 0.0 : 1.0;
  }
  forward_spare_column();
  comm->forward_comm(fixref);
  invert_fref();
  neighbor->build_one(list_family);
  fixref->build(list_family, [&](int i, int j) { return joins_family(i, j, true); });
  refresh_cache();
  nupdates++;

  // Compressed particles now sit closer than l0 in the reference: the log names the nearest
  // partners and the step they allow, d_min / (c + v) (the run's step check warns when dt
  // exceeds the estimate, which follows the compression through fref)
  const bool periodic = domain->xperiodic || domain->yperiodic || domain->zperiodic;
  const int *type = atom->type;
  double local[2] = {INFINITY, INFINITY}, all[2]; // nearest partner / l0, estimate
  for (int i = 0; i < nlocal; i++) {
    double d2 = INFINITY;
    for (int c = cache_offset[i]; c < cache_offset[i + 1]; c++) {
      double X[3] = {0.0, 0.0, 0.0};
      if (periodic)
        reference_vector<3, true>(i, cache_j[c], X);
      else
        reference_vector<3, false>(i, cache_j[c], X);
      d2 = MIN(d2, X[0] * X[0] + X[1] * X[1] + X[2] * X[2]);
    }
    if (d2 == INFINITY) continue;
    const double d = std::sqrt(d2);
    local[0] = MIN(local[0], d / type_spacing[type[i]]);
    local[1] = MIN(local[1], step_factor * d / signal_speed(i));
  }
  MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_MIN, world);
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "pair mps/elastoplastic: reference update {} at step {}: nearest partners "
                   "{:.4g} l0 apart, stable dt estimate {:.6g}\n",
                   nupdates, update->ntimestep, all[0], all[1]);
}

// Distance of a pair separated by dx in the reference configuration, pulled back to the initial
// configuration by each end's fref and averaged, so that it is symmetric: with an updated
// reference the families keep the extent, in the material, that re gives them at the start
// (an ellipsoid in the current configuration, as in adaptive SPH), instead of losing the
// partners along stretched directions and crowding along compressed ones.
double PairMPSElastoplastic::initial_distance(int i, int j, const double *dx) const
{
  double d = 0.0;
  for (const int k : {i, j}) {
    if (!fref_invertible[k]) return INFINITY;
    const Mat<3> &Rinv = fref_inverse[k];
    double s = 0.0;
    for (int a = 0; a < 3; a++) {
      const double y = Rinv.a[a][0] * dx[0] + Rinv.a[a][1] * dx[1] + Rinv.a[a][2] * dx[2];
      s += y * y;
    }
    d += 0.5 * std::sqrt(s);
  }
  return d;
}

// Whether j joins the family of i when the families are built: same body and closer than re
// (at a reference update: by the pulled-back distance, and detached particles, flagged in
// coef's spare column, stay detached).
bool PairMPSElastoplastic::joins_family(int i, int j, bool updating) const
{
  const int *type = atom->type;
  if (type_body[type[i]] != type_body[type[j]]) return false;
  if (updating && (coef[i][ncoef] > 0.5 || coef[j][ncoef] > 0.5)) return false;
  double **x = atom->x;
  const double dx[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
  const double re = re_pair[type[i]][type[j]];
  if (updating) return initial_distance(i, j, dx) < re;
  return dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2] < re * re;
}

// det of the material's deformation gradient F fref of particle i, for the inverted-particle
// message only (fref is the identity without reference updates).
template <int D> double PairMPSElastoplastic::material_jacobian(int i, const Mat<D> &F) const
{
  double j = mps::determinant(F);
  if (fixref->fref) {
    Mat<3> R;
    memcpy(&R.a[0][0], fixref->fref[i], 9 * sizeof(double));
    j *= mps::determinant(R);
  }
  return j;
}

// fref^-1 of the owned and ghost atoms, for the pulled-back distances of a family refresh
// (each atom's is needed once per partner).
void PairMPSElastoplastic::invert_fref()
{
  const int nall = atom->nlocal + atom->nghost;
  fref_inverse.resize(nall);
  fref_invertible.assign(nall, 0);
  for (int i = 0; i < nall; i++) {
    Mat<3> R;
    memcpy(&R.a[0][0], fixref->fref[i], 9 * sizeof(double));
    fref_invertible[i] = mps::invert(R, fref_inverse[i]);
  }
}

// A particle without bonds carries no stress and exerts no internal force; its plastic state
// stays as it was.
void PairMPSElastoplastic::detached_state(int i)
{
  for (int k = 0; k < ncoef; k++) coef[i][k] = 0.0;
  if (defgrad)
    for (int k = 0; k < 9; k++) {
      defgrad[i][k] = (k % 4 == 0) ? 1.0 : 0.0;
      kirchhoff[i][k] = 0.0;
    }
  if (plastic)
    memcpy(plastic->trial[i], plastic->state[i], FixMPSPlastic::NVALUES * sizeof(double));
}

template <int D, bool EFLAG, bool VFLAG, bool PERIODIC, bool PLASTIC>
void PairMPSElastoplastic::compute_tensor()
{
  const int nlocal = atom->nlocal;
  double **x = atom->x;
  double **f = atom->f;
  const int *type = atom->type;

  // pass 1: deformation gradient, stress and force coefficients of the owned particles. With
  // an updated reference, F is the gradient from the current reference and fref that of the
  // reference from the initial configuration: the material sees F fref, the forces are those
  // of the current reference (P = tau F^-T over the initial volume, as V_ref P_ref = V0 tau
  // F^-T). When some F strays too far from the identity, the reference moves to the current
  // configuration and the pass is repeated: that step's stresses are unchanged by the move.
  double **fref = fixref->fref;
  // (at most once: right after an update F is the identity to round-off)
  for (int attempt = 0; attempt < 2; attempt++) {
    tagint bad = 0;
    std::string message;
    double max_distortion2 = 0.0;
    mps::StableStep<D> limit;
    const bool reuse = frozen_valid && !EFLAG;
    for (int i = 0; i < nlocal; i++) {
      if (reuse && frozen[i] == 2) continue;
      if (cache_offset[i] == cache_offset[i + 1]) {
        detached_state(i);
        continue;
      }
      const int itype = type[i];
      Mat<D> G = Mat<D>::zero();
      double sum_wx2 = 0.0;
      for (int c = cache_offset[i]; c < cache_offset[i + 1]; c++) {
        const int j = cache_j[c];
        const double w = cache_w[c];
        double X[D], dx[D];
        reference_vector<D, PERIODIC>(i, j, X);
        for (int a = 0; a < D; a++) dx[a] = x[j][a] - x[i][a];
        mps::accumulate_outer<D>(G, w, dx, X);
        if constexpr (EFLAG)
          for (int a = 0; a < D; a++) sum_wx2 += w * dx[a] * dx[a];
      }
      Mat<D> A;
      for (int a = 0; a < D; a++)
        for (int b = 0; b < D; b++) A.a[a][b] = shape_inv[i][3 * a + b];
      const Mat<D> F = G * A;

      const auto &law = laws[type_material[itype]];
      Mat<D> P, Fs = F; // Fs: the in-plane material deformation gradient, for the step limit
      double W = 0.0;
      bool ok;
      if (D == 2 && kin == mps::Kinematics::plane_stress) {
        // the 2D plane-stress law (elastic only: fix mps/plastic refuses plane stress)
        Mat<2> F2 = mps::in_plane(mps::embed(F, 1.0)), tau, P2;
        ok = mps::neo_hookean<2>(F2, law.elastic.bulk, law.elastic.mu, tau, W) &&
             mps::first_piola<2>(F2, tau, P2);
        if (ok) {
          const Mat<3> t3 = mps::embed(tau, 0.0), P3 = mps::embed(P2, 0.0);
          if (kirchhoff) memcpy(kirchhoff[i], &t3.a[0][0], 9 * sizeof(double));
          for (int a = 0; a < D; a++)
            for (int b = 0; b < D; b++) P.a[a][b] = P3.a[a][b];
        }
      } else {
        const Mat<3> F3 = mps::embed(F, 1.0);
        Mat<3> Fm = F3; // the material's deformation gradient
        if (fref) {
          Mat<3> R;
          memcpy(&R.a[0][0], fref[i], 9 * sizeof(double));
          Fm = F3 * R;
          if constexpr (D == 2)
            Fs = mps::in_plane(Fm);
          else
            Fs = Fm;
          for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) {
              const double d = F3.a[a][b] - (a == b ? 1.0 : 0.0);
              max_distortion2 = MAX(max_distortion2, d * d);
            }
        }
        Mat<3> tau, P3;
        Mat<2> P2;
        // plane strain: F and tau are block diagonal, so the in-plane block of P = tau F^-T
        // needs only the in-plane blocks
        ok = tensor_stress<PLASTIC>(i, law, Fm, tau, W) &&
             (D == 2 ? mps::first_piola<2>(mps::in_plane(F3), mps::in_plane(tau), P2)
                     : mps::first_piola<3>(F3, tau, P3));
        if (ok) {
          if (defgrad) {
            memcpy(kirchhoff[i], &tau.a[0][0], 9 * sizeof(double));
            memcpy(defgrad[i], &Fm.a[0][0], 9 * sizeof(double));
          }
          for (int a = 0; a < D; a++)
            for (int b = 0; b < D; b++) P.a[a][b] = D == 2 ? P2.a[a][b] : P3.a[a][b];
        }
      }
      if (!ok) {
        if (bad == 0 || atom->tag[i] < bad) {
          bad = atom->tag[i];
          message = fmt::format("Step {}: atom {} is inverted (det F = {:.6g} <= 0): the time step "
                                "is too large or the particle was crushed",
                                update->ntimestep, atom->tag[i], material_jacobian(i, F));
        }
        continue;
      }

      if (limit_due)
        limit.offer(step_factor * type_spacing[itype], signal_speed(i), Fs, atom->tag[i]);

      const auto c = mps::tensor_coefficients<D>(F, P, A, volume[i], hg_stiffness[i]);
      for (int a = 0; a < D; a++)
        for (int b = 0; b < D; b++) coef[i][D * a + b] = c.B.a[a][b];
      coef[i][D * D] = c.k;
      if (D == 2 && kin == mps::Kinematics::plane_stress && defgrad) {
        const Mat<3> F3 = mps::embed(F, 1.0);
        memcpy(defgrad[i], &F3.a[0][0], 9 * sizeof(double));
      }

      if constexpr (EFLAG) {
        Mat<D> K = Mat<D>::zero();
        mps::invert(A, K);
        const double e = volume[i] * W + mps::hourglass_energy<D>(F, K, sum_wx2, hg_stiffness[i]);
        if (eflag_global) eng_vdwl += e;
        if (eflag_atom) eatom[i] += e;
      }
    }
    if (limit_due) local_limit = {limit.dt, limit.stretch, static_cast<tagint>(limit.id)};
    collective_error(bad, message);
    if (attempt > 0 || measuring || !update_due(max_distortion2)) break;
    update_reference();
  }
  comm->forward_comm(this);

  // pass 2: forces on the owned particles (not on those of the fixed group)
  const bool skip_fixed = fixed_groupbit && !VFLAG;
  for (int i = 0; i < nlocal; i++) {
    if (skip_fixed && frozen[i]) continue;
    mps::TensorParticle<D> ci;
    for (int a = 0; a < D; a++)
      for (int b = 0; b < D; b++) ci.B.a[a][b] = coef[i][D * a + b];
    ci.k = coef[i][D * D];
    double fi[D] = {};
    for (int c = cache_offset[i]; c < cache_offset[i + 1]; c++) {
      const int j = cache_j[c];
      const double w = cache_w[c];
      double X[D], dx[D];
      reference_vector<D, PERIODIC>(i, j, X);
      for (int a = 0; a < D; a++) dx[a] = x[j][a] - x[i][a];
      mps::TensorParticle<D> cj;
      for (int a = 0; a < D; a++)
        for (int b = 0; b < D; b++) cj.B.a[a][b] = coef[j][D * a + b];
      cj.k = coef[j][D * D];
      double fij[D];
      mps::tensor_pair_force<D>(ci, cj, w, X, dx, fij);
      for (int a = 0; a < D; a++) fi[a] += fij[a];
      if constexpr (VFLAG) tally_half_virial<D>(i, dx, fij);
    }
    for (int a = 0; a < D; a++) f[i][a] += fi[a];
  }
}

// Plastic flow of one particle in the pairwise formulation: the flow functor of its material
// evaluated at its committed state; writes the trial per-particle state for fix mps/plastic.
template <class Return>
static mps::PairwisePlasticResult
pairwise_flow(const Return &ret, double alpha_n, double T_n, double dt, bool jc,
              const mps::TabulatedHardening &curve, const mps::JohnsonCookHardening &johnson_cook)
{
  if (jc)
    return ret([&](double da, double &sy, double &dsy) {
      johnson_cook.eval_increment(alpha_n, da, dt, T_n, sy, dsy);
    });
  return ret([&](double da, double &sy, double &dsy) { curve.eval(alpha_n + da, sy, dsy); });
}

template <int D, bool EFLAG, bool VFLAG, bool PERIODIC, bool PLASTIC>
void PairMPSElastoplastic::compute_pairwise()
{
  const int nlocal = atom->nlocal;
  double **x = atom->x;
  double **f = atom->f;
  const int *type = atom->type;
  // coef columns: [0] c_vol [1] c_dev, and with plasticity [2] theta [3] delta
  const int npv = PLASTIC ? fixref->npairvalues : 0;

  // pair strain eps_ij = r / r0 - 1 with r0 = |X_ij|, r = |x_ij|, and the weight, of cache slot c
  auto pair_strain = [&](int i, int c, double &r0, double &r, double &w, double *dx) {
    const int j = cache_j[c];
    double r2 = 0.0;
    for (int a = 0; a < D; a++) {
      dx[a] = x[j][a] - x[i][a];
      r2 += dx[a] * dx[a];
    }
    r0 = cache_r0[c];
    r = std::sqrt(r2);
    w = cache_w[c];
    return r / r0 - 1.0;
  };

  // pass 1: volumetric strain (and, with plasticity, the particle's radial-return fraction)
  tagint bad = 0;
  std::string message;
  // a held particle's bond plastic extensions still move at fixed positions (each bond takes
  // the mean of its two ends' returns, so they settle over several steps) and feed its held
  // neighbours that moving ones read: with plasticity every stress is computed
  const bool reuse = frozen_valid && !EFLAG && !PLASTIC;
  mps::StableStep<D> limit;
  for (int i = 0; i < nlocal; i++) {
    if (reuse && frozen[i] == 2) continue;
    if (cache_offset[i] == cache_offset[i + 1]) {
      theta[i] = 0.0;
      detached_state(i);
      continue;
    }
    double sum_we = 0.0;
    for (int c = cache_offset[i]; c < cache_offset[i + 1]; c++) {
      double r0, r, w, dx[D];
      const double eps = pair_strain(i, c, r0, r, w, dx);
      sum_we += w * eps;
    }
    theta[i] = D * sum_we / n0[i];
    // the pair forces are linear in the bond strains: compression does not stiffen them
    if (limit_due)
      limit.offer_stretch(step_factor * type_spacing[type[i]], signal_speed(i), 1.0, atom->tag[i]);
    if (!(theta[i] > -1.0) && (bad == 0 || atom->tag[i] < bad)) {
      // crushed (a mean bond shortening of 1/d), or NaN: the motion is no longer resolved
      bad = atom->tag[i];
      message = fmt::format("Step {}: atom {} is crushed (volumetric strain {:.6g} <= -1): the "
                            "time step is too large (see the stable dt estimate in the log)",
                            update->ntimestep, atom->tag[i], theta[i]);
    }
    if constexpr (PLASTIC) {
      const auto &law = laws[type_material[type[i]]];
      const double *pv = fixref->pairvalues[i];
      double sum_wee = 0.0;
      for (int c = cache_offset[i]; c < cache_offset[i + 1]; c++) {
        double r0, r, w, dx[D];
        const double eps = pair_strain(i, c, r0, r, w, dx);
        const double ee = eps - theta[i] / D - pv[(c - cache_offset[i]) * npv];
        sum_wee += w * ee * ee;
      }
      double *st = plastic->state[i];
      double *tr = plastic->trial[i];
      if (st[7] < 0.0) st[7] = law.data.reference_temperature;
      const double mu = law.elastic.mu, nn = n0[i];
      const auto r = pairwise_flow(
          [&](const auto &flow) { return mps::pairwise_return(sum_wee, nn, D, mu, flow); }, st[6],
          st[7], update->dt, law.flow == MaterialLaw::Flow::johnson_cook, law.curve, law.jc);
      const double work = r.sigma_y * r.dalpha;
      const double rho_cp = law.data.density * law.data.specific_heat;
      tr[6] = st[6] + r.dalpha;
      tr[7] = st[7] + (rho_cp > 0.0 ? law.data.taylor_quinney * work / rho_cp : 0.0);
      tr[8] = st[8] + volume[i] * work;
      coef[i][2] = theta[i];
      coef[i][3] = r.delta;
    } else {
      const auto &law = laws[type_material[type[i]]];
      const auto p = mps::pairwise_coefficients(theta[i], n0[i], volume[i], law.bulk_pairwise,
                                                law.elastic.mu, D, 0.0);
      coef[i][0] = p.c_vol;
      coef[i][1] = p.c_dev;
    }
  }
  if (limit_due) local_limit = {limit.dt, limit.stretch, static_cast<tagint>(limit.id)};

  collective_error(bad, message);

  if constexpr (PLASTIC) {
    // bond plastic extensions: both ends apply the mean of their returns, so the two copies of a
    // bond's state stay equal and the pair forces need no per-bond communication
    comm_first = 2;
    comm->forward_comm(this);
    for (int i = 0; i < nlocal; i++) {
      if (cache_offset[i] == cache_offset[i + 1]) continue;
      const auto &law = laws[type_material[type[i]]];
      double *pv = fixref->pairvalues[i];
      const double th_i = coef[i][2], dl_i = coef[i][3];
      double sum_wee = 0.0, sum_we2 = 0.0;
      for (int c = cache_offset[i]; c < cache_offset[i + 1]; c++) {
        const int j = cache_j[c];
        double r0, r, w, dx[D];
        const double eps = pair_strain(i, c, r0, r, w, dx);
        double *p = pv + (c - cache_offset[i]) * npv;
        const double pn = p[0] + 0.5 * (dl_i * (eps - th_i / D - p[0]) +
                                        coef[j][3] * (eps - coef[j][2] / D - p[0]));
        p[1] = pn;
        const double ee = eps - th_i / D - pn;
        sum_wee += w * ee;
        if constexpr (EFLAG) sum_we2 += w * ee * ee;
      }
      const auto pc = mps::pairwise_coefficients(th_i, n0[i], volume[i], law.bulk_pairwise,
                                                 law.elastic.mu, D, sum_wee);
      coef[i][0] = pc.c_vol;
      coef[i][1] = pc.c_dev;
      if constexpr (EFLAG) {
        const double e = volume[i] * (0.5 * law.bulk_pairwise * th_i * th_i +
                                      0.5 * law.elastic.mu * (D + 2) * D / n0[i] * sum_we2);
        if (eflag_global) eng_vdwl += e;
        if (eflag_atom) eatom[i] += e;
      }
    }
  } else if constexpr (EFLAG) {
    for (int i = 0; i < nlocal; i++) {
      const auto &law = laws[type_material[type[i]]];
      double sum_we2 = 0.0;
      for (int c = cache_offset[i]; c < cache_offset[i + 1]; c++) {
        double r0, r, w, dx[D];
        const double eps = pair_strain(i, c, r0, r, w, dx);
        sum_we2 += w * eps * eps;
      }
      const double e = mps::pairwise_energy(theta[i], n0[i], volume[i], law.bulk_pairwise,
                                            law.elastic.mu, D, sum_we2);
      if (eflag_global) eng_vdwl += e;
      if (eflag_atom) eatom[i] += e;
    }
  }

  comm_first = 0;
  comm->forward_comm(this);

  // pass 2: central pair forces on the owned particles (not on those of the fixed group)
  const bool skip_fixed = fixed_groupbit && !VFLAG;
  for (int i = 0; i < nlocal; i++) {
    if (skip_fixed && frozen[i]) continue;
    const mps::PairwiseParticle pi{theta[i], coef[i][0], coef[i][1]};
    const double *pv = PLASTIC ? fixref->pairvalues[i] : nullptr;
    double fi[D] = {};
    for (int c = cache_offset[i]; c < cache_offset[i + 1]; c++) {
      const int j = cache_j[c];
      double r0, r, w, dx[D];
      const double eps = pair_strain(i, c, r0, r, w, dx);
      const double pe = PLASTIC ? pv[(c - cache_offset[i]) * npv + 1] : 0.0;
      const mps::PairwiseParticle pj{0.0, coef[j][0], coef[j][1]};
      const double t = mps::pairwise_pair_tension(pi, pj, w, eps - pe);
      const double s = t / (r0 * r);
      double fij[D];
      for (int a = 0; a < D; a++) {
        fij[a] = s * dx[a];
        fi[a] += fij[a];
      }
      if constexpr (VFLAG) tally_half_virial<D>(i, dx, fij);
    }
    for (int a = 0; a < D; a++) f[i][a] += fi[a];
  }
}

/* ---------------------------------------------------------------------- */

template <int D> void PairMPSElastoplastic::least_squares_gradient(int i, double *F) const
{
  double **x = atom->x;
  const bool periodic = domain->xperiodic || domain->yperiodic || domain->zperiodic;
  Mat<D> K = Mat<D>::zero(), G = Mat<D>::zero(), A;
  for (int c = cache_offset[i]; c < cache_offset[i + 1]; c++) {
    const int j = cache_j[c];
    double X[D], dx[D];
    if (periodic)
      reference_vector<D, true>(i, j, X);
    else
      reference_vector<D, false>(i, j, X);
    for (int a = 0; a < D; a++) dx[a] = x[j][a] - x[i][a];
    mps::accumulate_outer<D>(K, cache_w[c], X, X);
    mps::accumulate_outer<D>(G, cache_w[c], dx, X);
  }
  // (a degenerate family already stopped the run at the cache refresh)
  const Mat<3> F3 = mps::embed(mps::invert(K, A) ? Mat<D>(G * A) : Mat<D>::identity(), 1.0);
  memcpy(F, &F3.a[0][0], 9 * sizeof(double));
}

// sigma_i = 1/(2 J V_i) sum_j x_ij (x) f_ij: each pair force counted half at each end, so the
// particle stresses sum to the virial of the body.
template <int D> void PairMPSElastoplastic::pairwise_virial_stress(int i, double *sigma) const
{
  double **x = atom->x;
  const int npv = plastic ? fixref->npairvalues : 0;
  const double *pv = plastic ? fixref->pairvalues[i] : nullptr;
  const mps::PairwiseParticle pi{theta[i], coef[i][0], coef[i][1]};
  double s3[9] = {};
  for (int c = cache_offset[i]; c < cache_offset[i + 1]; c++) {
    const int j = cache_j[c];
    double dx[D], r2 = 0.0;
    for (int a = 0; a < D; a++) {
      dx[a] = x[j][a] - x[i][a];
      r2 += dx[a] * dx[a];
    }
    const double r0 = cache_r0[c], r = std::sqrt(r2);
    const double pe = plastic ? pv[(c - cache_offset[i]) * npv + 1] : 0.0;
    const mps::PairwiseParticle pj{0.0, coef[j][0], coef[j][1]};
    const double s = mps::pairwise_pair_tension(pi, pj, cache_w[c], r / r0 - 1.0 - pe) / (r0 * r);
    for (int a = 0; a < D; a++)
      for (int b = 0; b < D; b++) s3[3 * a + b] += 0.5 * dx[a] * s * dx[b];
  }
  Mat<3> F;
  least_squares_gradient<D>(i, &F.a[0][0]);
  const double J = mps::determinant(F);
  for (int k = 0; k < 9; k++) sigma[k] = s3[k] / (J * volume[i]);
}

void PairMPSElastoplastic::deformation_gradient(int i, double *F) const
{
  if (form == Formulation::tensor && !defgrad)
    error->one(FLERR, "pair mps/elastoplastic: F was not kept (no compute mps/strain at the run's "
                      "setup)");
  if (form == Formulation::tensor)
    memcpy(F, defgrad[i], 9 * sizeof(double));
  else if (domain->dimension == 2)
    least_squares_gradient<2>(i, F);
  else
    least_squares_gradient<3>(i, F);
}

void PairMPSElastoplastic::cauchy_stress(int i, double *sigma) const
{
  if (form == Formulation::pairwise) {
    if (domain->dimension == 2)
      pairwise_virial_stress<2>(i, sigma);
    else
      pairwise_virial_stress<3>(i, sigma);
    return;
  }
  const double *F = defgrad[i];
  const double J = F[0] * (F[4] * F[8] - F[5] * F[7]) - F[1] * (F[3] * F[8] - F[5] * F[6]) +
                   F[2] * (F[3] * F[7] - F[4] * F[6]);
  for (int k = 0; k < 9; k++) sigma[k] = kirchhoff[i][k] / J;
}

/* ---------------------------------------------------------------------- */

// coef's spare column (detach flags, or the plastic strain for adhesion) to the ghosts; the
// forward communication of the force coefficients is left as it was
void PairMPSElastoplastic::forward_spare_column()
{
  const int first = comm_first, count = comm_count;
  comm_first = ncoef;
  comm_count = 1;
  comm->forward_comm(this);
  comm_first = first;
  comm_count = count;
}

int PairMPSElastoplastic::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  int m = 0;
  for (int ii = 0; ii < n; ii++) {
    const double *c = coef[list[ii]] + comm_first;
    for (int k = 0; k < comm_count; k++) buf[m++] = c[k];
  }
  return m;
}

void PairMPSElastoplastic::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < comm_count; k++) coef[i][comm_first + k] = buf[m++];
}

double PairMPSElastoplastic::memory_usage()
{
  double bytes = Pair::memory_usage();
  // per atom: volume and coef; tensor: A (9), hourglass stiffness, kept F and tau (18);
  // pairwise: n0, theta. Per partner: the local index, the weight, pairwise also |X|.
  const int per_atom = 1 + ncoef + 1 + (form == Formulation::tensor ? 10 + (defgrad ? 18 : 0) : 2);
  bytes += (double)nmax_atom * per_atom * sizeof(double);
  bytes += (double)nmax_cache * sizeof(int) +
           (double)cache_capacity * (sizeof(int) + sizeof(float) + (cache_r0 ? sizeof(double) : 0));
  return bytes;
}
