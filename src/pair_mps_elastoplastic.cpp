/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "pair_mps_elastoplastic.h"

#include "compute_mps_strain.h"
#include "fix_mps_plastic.h"
#include "fix_mps_reference.h"
#include "mps_axis.h"
#include "mps_collective.h"
#include "mps_contact.h"
#include "mps_families.h"
#include "mps_formulation.h"
#include "mps_free_flight.h"
#include "mps_materials.h"
#include "mps_particle_volumes.h"
#include "mps_reference_update.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

static constexpr char FIX_ID[] = "MPS_REFERENCE";

PairMPSElastoplastic::PairMPSElastoplastic(LAMMPS *lmp)
    : Pair(lmp), materials(new MPSMaterials(lmp)), contact_model(new MPSContact(lmp)),
      families(new MPSFamilies(lmp, this)), reference(new MPSReferenceUpdate(lmp)),
      flight(new MPSFreeFlight(lmp)), estimator(lmp)
{
  single_enable = 0;
  restartinfo = 0;
  // compute pair mps/elastoplastic: [1] touching contact pairs, [2] bonded contact pairs,
  // [3] detached particles (no bond left: fragments or failed particles), [4] reference updates,
  // [5] bodies in free flight (not computed: free_flight skip), [6] particles eroded (erode),
  // [7] the hourglass energy the reference updates released to the plastic work, [8] the
  // cohesive wells of the pairs that bonded (less those that unbonded)
  nextra = 8;
  pvector = new double[nextra];
  for (int k = 0; k < nextra; k++) pvector[k] = 0.0;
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
  if (fixref && modify->get_fix_by_id(FIX_ID)) {
    fixref->at_end_of_run = nullptr;
    modify->delete_fix(FIX_ID);
  }
  // the sort bin was ours, not the deck's: another pair style picks its own
  if (sort_binsize > 0.0 && atom->userbinsize == sort_binsize) atom->userbinsize = 0.0;
}

/* ---------------------------------------------------------------------- */

void PairMPSElastoplastic::settings(int narg, char **arg)
{
  // the linear limit is measured again at the next setup if these settings change it
  // (MPSSettings::key)
  set = MPSSettings::parse(lmp, narg, arg);
}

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
  if (narg == 6 && set.bodies == MPSSettings::Bodies::molecule)
    error->all(FLERR,
               "pair_coeff {} {} ... body {}: with pair_style mps/elastoplastic bodies "
               "molecule each molecule ID is a body (drop 'body N')",
               arg[0], arg[1], arg[5]);
  if (narg == 6) {
    if (strcmp(arg[4], "body") != 0)
      error->all(FLERR, "Unknown pair_coeff keyword '{}': expected 'body'", arg[4]);
    body = utils::inumeric(FLERR, arg[5], false, lmp);
    if (body < 1) error->all(FLERR, "pair_coeff body id must be >= 1, got {}", body);
  }
  materials->read_file(arg[2]);
  const int imat = materials->find(arg[3]);
  if (imat < 0) error->all(FLERR, "Material '{}' not found in material file {}", arg[3], arg[2]);
  for (int i = ilo; i <= ihi; i++) {
    type_material[i] = imat;
    type_body[i] = body;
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
  if (dim != mps::space_dimension(set.kin))
    error->all(FLERR, "Pair style mps/elastoplastic {} does not match dimension {}: use {}",
               mps::kinematics_name(set.kin), dim, mps::KinematicsTable::of_dimension(dim));

  const bool axis = mps::is_axisymmetric(set.kin);
  if (axis) mps_check_axisymmetric_deck(lmp);
  if (set.bodies == MPSSettings::Bodies::molecule && !atom->molecule_flag)
    error->all(FLERR, "pair_style mps/elastoplastic bodies molecule needs molecule IDs: an atom "
                      "style that has them, or 'fix property/atom mol ghost yes' before the atoms "
                      "are created");
  body_map =
      std::make_unique<MPSBodies>(atom, type_body, set.bodies == MPSSettings::Bodies::molecule);
  const int ntypes = atom->ntypes;
  for (int t = 1; t <= ntypes; t++)
    if (type_material[t] < 0)
      error->all(FLERR,
                 "Atom type {} has no material: every type needs 'pair_coeff {} {} file material' "
                 "(pair style mps/elastoplastic)",
                 t, t, t);

  auto plastic_fixes = modify->get_fix_by_style("^mps/plastic$");
  plastic = plastic_fixes.empty() ? nullptr : dynamic_cast<FixMPSPlastic *>(plastic_fixes[0]);
  materials->resolve(set.kin, dim, plastic);
  const auto &mat = materials->materials;

  // particle spacing per type from the particle volume m / rho (in axisymmetry the area of the
  // ring's section, V / (2 pi x)): the per-type mass, or the largest per-atom mass (a type
  // without particles then has no spacing until it has some)
  std::vector<double> vmax(ntypes + 1, 0.0), all(ntypes + 1, 0.0);
  if (!atom->rmass)
    for (int t = 1; t <= ntypes; t++) vmax[t] = atom->mass[t] / mat[type_material[t]].density;
  // (at the initial radius: the internal fix holds the reference, restored from a restart file
  // when it is created)
  fixref = dynamic_cast<FixMPSReference *>(modify->get_fix_by_id(FIX_ID));
  if (!fixref)
    fixref =
        dynamic_cast<FixMPSReference *>(modify->add_fix(fmt::format("{} all {}", FIX_ID, FIX_ID)));
  for (int i = 0; i < atom->nlocal && atom->rmass; i++) {
    const int t = atom->type[i];
    vmax[t] = MAX(vmax[t], mps_planar_measure(axis, atom->rmass[i] / mat[type_material[t]].density,
                                              initial_radius(i)));
  }
  MPI_Allreduce(vmax.data(), all.data(), ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  double remax = 0.0;
  for (int t = 1; t <= ntypes; t++) type_spacing[t] = std::pow(all[t], 1.0 / dim);
  families->start_run();
  reference->start_run();
  for (int i = 1; i <= ntypes; i++)
    for (int j = 1; j <= ntypes; j++) {
      const double l0 = MAX(type_spacing[i], type_spacing[j]);
      re_pair[i][j] = set.re_factor > 0.0 ? set.re_factor * l0 : set.re_length;
      if (body_map->may_share(i, j)) remax = MAX(remax, re_pair[i][j]);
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

  // LAMMPS sorts atoms in space (every 1000 steps by default) with bins of half the pair
  // cutoff, but same-body pairs report none (families are not on the perpetual list), which
  // turns sorting off. Half the family reach plus the skin is the bin LAMMPS would use, unless
  // the deck chose one with atom_modify sort (or switched sorting off).
  if (atom->sortfreq > 0 && (atom->userbinsize == 0.0 || atom->userbinsize == sort_binsize)) {
    sort_binsize = 0.5 * (remax + neighbor->skin);
    atom->userbinsize = sort_binsize;
  }

  contact_model->axis = axis;
  have_contact = contact_model->init(*body_map);
  if (contact_model->needs_velocity && !comm->ghost_velocity)
    error->all(FLERR, "pair mps/elastoplastic contact damping or friction needs ghost velocities: "
                      "use 'comm_modify vel yes'");
  if (contact_model->adhesion && !plastic)
    error->all(FLERR, "pair mps/elastoplastic contact adhesion needs fix mps/plastic (the bonding "
                      "criterion is the interface plastic strain)");
  if (have_contact) neighbor->add_request(this, NeighConst::REQ_FULL);

  // the families are built from it at the start (a reference update searches on its own, as
  // far as each particle's stretch needs)
  auto *req = neighbor->add_request(this, NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL);
  req->set_cutoff(remax);
  req->set_id(1);

  fixed_groupbit = 0;
  if (!set.fixed_group.empty()) {
    const int igroup = group->find(set.fixed_group);
    if (igroup < 0)
      error->all(FLERR, "pair_style mps/elastoplastic fixed: group '{}' does not exist",
                 set.fixed_group);
    fixed_groupbit = group->bitmask[igroup];
    nfixed = group->count(igroup);
  }

  // on the configuration the families are built from (later runs may compress the body)
  if (!fixref->built)
    mps_check_particle_volumes(lmp, mps::is_axisymmetric(set.kin), materials->materials,
                               type_material, type_spacing);
  fixref->at_end_of_run = [this]() { raise_coincident(); };

  // Families reach as far as break_factor * re (further once an updated reference has grown
  // the reach with the stretch): ghosts must cover that plus the skin.
  const double ghost_range =
      MAX(set.break_factor * remax, fixref->reach_with_pending()) + neighbor->skin;
  if (comm->cutghostuser < ghost_range) comm->cutghostuser = ghost_range;

  if (plastic && !set.tensor()) fixref->set_pair_values(mps::bond::size);
  if (set.update > 0.0) fixref->enable_fref();
  const bool keep_fields =
      set.tensor() && (fixref->fref || !modify->get_compute_by_style("^mps/strain$").empty());
  if (fixref->fref && (!set.tensor() || set.kin == mps::Kinematics::plane_stress))
    error->all(FLERR,
               "Pair style mps/elastoplastic {} {} cannot continue a run whose reference "
               "configuration was updated (pair_style ... update)",
               set.formulation_name(), mps::kinematics_name(set.kin));
  // the fastest wave the discrete model carries: c_P for tensor; for pairwise also
  // sqrt(mu (d+2) / rho), the stiffness of one bond's deviatoric term, which exceeds c_P below
  // nu ~ 0.3 (measured limits in doc/stability.md)
  std::vector<double> wave_speed(ntypes + 1, 0.0);
  for (int t = 1; t <= ntypes; t++) {
    const auto &law = materials->laws[type_material[t]];
    wave_speed[t] = law.elastic.c_p;
    if (!set.tensor())
      wave_speed[t] =
          MAX(law.elastic.c_p, std::sqrt(law.elastic.mu * (dim + 2) / law.data.density));
  }
  estimator.init(wave_speed, type_spacing);
  // the step factor measured for these settings and materials is kept (also in restart files)
  const uint64_t key = set.key(*materials, type_material, type_spacing, atom->ntypes);
  if (!(estimator.measured() && key == step_key)) {
    const bool kept = fixref->step_factor >= 0.0 && fixref->step_key == key;
    estimator.adopt(kept ? fixref->step_factor : -1.0, kept ? fixref->family_reference : -1.0);
  }
  step_key = key;
  flight->init(set.skip_free_flight, body_map.get(), fixref, type_spacing, axis);

  families->init({set.weight, set.break_factor, re_pair, body_map.get(), type_spacing,
                  type_material, &mat, fixed_groupbit, !set.tensor(), remax, set.update > 0.0,
                  axis},
                 fixref, plastic);
  reference->init(
      {set.update, set.break_factor, remax, re_pair, body_map.get(), type_spacing, axis}, fixref,
      families.get(), &estimator);
  kept_generation = -1;
  bool keep_steps = false;
  for (auto *c : modify->get_compute_by_style("^mps/strain$")) {
    const auto *strain = dynamic_cast<ComputeMPSStrain *>(c);
    keep_steps |= strain && strain->reports_step();
  }
  const MPSModel model{set,    &materials->laws, type_material, families.get(), &estimator,
                       fixref, plastic,          this,          keep_fields,    keep_steps};
  form = MPSFormulation::create(lmp, model);
  // the widest channel: the formulation's, or the plastic state the bonding criteria read
  comm_forward = std::max(form->forward_width(), contact_model->criterion_count());
  print_laws();
}

// The radius of owned atom i in the initial configuration: its reference radius divided by the
// reference's own hoop stretch (fref_tt = r_ref / R0), or its position before there is one.
double PairMPSElastoplastic::initial_radius(int i) const
{
  if (!fixref->built) return atom->x[i][0];
  return fixref->fref ? fixref->x0[i][0] / fixref->fref[i][8] : fixref->x0[i][0];
}

void PairMPSElastoplastic::print_laws()
{
  // collective first: the estimate with the fastest particle
  const std::string estimate = estimator.start_run();
  if (comm->me == 0) {
    std::string s = fmt::format("pair mps/elastoplastic: {} formulation, {} kinematics, weight {}",
                                set.formulation_name(), mps::kinematics_name(set.kin),
                                set.weight == mps::WeightKind::standard ? "standard" : "cubic");
    if (set.tensor()) s += fmt::format(", hourglass {}", set.hourglass);
    s += fmt::format(", break {}", set.break_factor);
    if (set.update > 0.0) s += fmt::format(", update {}", set.update);
    if (fixed_groupbit)
      s += fmt::format(", fixed group {} ({} particles: their forces are not computed)",
                       set.fixed_group, nfixed);
    s += "\n";
    // explicit central differences are stable for dt < 2/omega_max. The particle-scale mode has
    // omega_max ~ 2 c / l0; a moving particle shortens the limit further, as in any CFL
    // condition: dt < l0 / (c + |v|).
    for (int t = 1; t <= atom->ntypes; t++) {
      const int m = type_material[t];
      const auto &law = materials->laws[m];
      s += fmt::format("  type {} {} material {}: l0 {:.6g} re {:.6g} lambda {:.6g} mu "
                       "{:.6g} c_P {:.6g} c_S {:.6g} c_bar {:.6g} stable dt estimate {:.6g}\n",
                       t,
                       body_map->molecule() ? std::string("(bodies by molecule)")
                                            : fmt::format("body {}", type_body[t]),
                       law.data.name, type_spacing[t], re_pair[t][t], law.elastic.lambda,
                       law.elastic.mu, law.elastic.c_p, law.elastic.c_s, law.elastic.c_bar,
                       estimator.lattice_step(t));
      s += materials->describe_flow(m);
    }
    s += estimate;
    if (sort_binsize > 0.0 && atom->userbinsize == sort_binsize)
      s += fmt::format("  atoms sorted in space every {} steps with bins of {:.6g} (half of re + "
                       "skin; atom_modify sort changes it)\n",
                       atom->sortfreq, sort_binsize);
    utils::logmesg(lmp, s);
  }
  estimator.warn_at_start();
}

double PairMPSElastoplastic::init_one(int i, int j)
{
  // Same-body pairs interact through families, not the perpetual neighbour list.
  if (!body_map->may_differ(i, j)) return 0.0;
  const auto &mat = materials->materials;
  // the instability criterion reads the adiabatic tangent: it needs a law that softens with T
  if (contact_model->needs_thermal_softening(i, j))
    for (int t : {i, j}) {
      const auto &law = materials->laws[type_material[t]];
      if (!law.thermal_softening())
        error->all(FLERR,
                   "pair_coeff {} {} contact adhesion instability: material {} (file {}, line {}) "
                   "of type {} needs a hardening law that softens with the temperature ({}), "
                   "and fix mps/plastic; the strain or temperature criteria work with any law",
                   i, j, law.data.name, law.data.file, law.data.line, t,
                   mps::Hardening::softening_choices());
    }
  return contact_model->resolve(i, j, mat[type_material[i]], mat[type_material[j]], type_spacing[i],
                                type_spacing[j], domain->dimension);
}

void PairMPSElastoplastic::init_list(int id, NeighList *ptr)
{
  if (id == 1) {
    list_family = ptr;
    families->set_list(ptr);
  } else {
    list = ptr;
  }
}

/* ---------------------------------------------------------------------- */

// The order of a step: families built (first setup) or mapped again (a neighbour-list rebuild,
// a failed particle), the linear limit (first setup), the internal forces, contact.
void PairMPSElastoplastic::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  families->grow(atom->nmax);
  form->grow(atom->nmax);
  const bool newborn = fixref->built && families->stale() && families->newborn_pending();
  if (!fixref->built || newborn) build_families();
  const bool rebuilt = families->stale();
  if (rebuilt) {
    families->refresh(*form);
    if (have_contact) contact_model->refresh(list);
    if (newborn && have_contact) {
      std::string message;
      const tagint bad = contact_model->newborn_overlap(families->born(), message);
      mps_collective_error(lmp, bad, message);
    }
  } else if (last_status.failed > 0.0) {
    families->refresh(*form);
  }
  flight->check(rebuilt && have_contact ? &contact_model->partner_offsets() : nullptr);

  if (!estimator.measured()) {
    ev_init(0, 0);
    const int *mask = atom->mask;
    kept_generation = -1;
    estimator.measure([&]() { internal_forces(0, 0); },
                      [&](int i) {
                        return !families->empty(i) &&
                               !(fixed_groupbit && (mask[i] & fixed_groupbit));
                      });
    kept_generation = -1; // the coefficients are those of displaced particles
    fixref->step_factor = estimator.step_scale();
    fixref->step_key = step_key;
    fixref->family_reference = estimator.take_family_reference(form->largest_family_stiffness());
    ev_init(eflag, vflag);
  }

  estimator.begin_evaluation();
  internal_forces(eflag, vflag);

  pvector[0] = pvector[1] = 0.0;
  pvector[2] = 0.0;
  pvector[3] = comm->me == 0 ? static_cast<double>(reference->count()) : 0.0; // summed over ranks
  pvector[4] = comm->me == 0 ? static_cast<double>(flight->sleeping_bodies()) : 0.0;
  pvector[5] = comm->me == 0 ? static_cast<double>(neroded) : 0.0;
  pvector[6] = comm->me == 0 ? reference->released() : 0.0;
  pvector[7] = comm->me == 0 ? wells.total() : 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (families->empty(i)) pvector[2] += 1.0;
  if (have_contact) contact_forces(eflag_either != 0, vflag_either != 0);
}

// Families of every atom at the first setup, later of the atoms created since (fix deposit,
// create_atoms between runs): a new body gets its family and reference configuration when it
// appears, and falls asleep if it flies rigidly (free_flight skip).
void PairMPSElastoplastic::build_families()
{
  const bool newborn = fixref->built;
  families->build(newborn);
  flight->born(families->born());
}

// The internal (family) forces on the owned atoms, added to f. One status reduction tells every
// rank what the pass found; when some F strays too far from the identity (keyword update), the
// reference moves to the current configuration and pass 1 is repeated (at most once: right
// after an update F is the identity to round-off); that step's stresses are unchanged by the
// move.
void PairMPSElastoplastic::internal_forces(int eflag, int vflag)
{
  MPSPass pass;
  pass.tally = {eflag_global, eflag_atom, vflag_global, vflag_atom,
                &eng_vdwl,    eatom,      virial,       vatom};
  pass.eflag = eflag_either != 0;
  pass.vflag = vflag_either != 0;
  pass.skip_fixed = fixed_groupbit && !pass.vflag;
  pass.limit_due = estimator.due();
  pass.idle = estimator.measuring() ? nullptr : flight->idle(); // the limit: every particle
  MPSStepStatus status;
  for (int attempt = 0; attempt < 2; attempt++) {
    // the frozen particles' coefficients of the last evaluation hold while the families do
    pass.reuse = fixed_groupbit && kept_generation == families->generation();
    auto report = form->particles(pass);
    status = reduce_status(report);
    if (status.eroding > 0.0) erode(report, status, pass, eflag, vflag);
    if (pass.limit_due) {
      estimator.set_local({report.dt, report.stretch, report.limit_tag});
      estimator.set_global(-status.minus_dt);
    }
    if (status.inverted > 0.0) mps_collective_error(lmp, report.bad, report.message);
    if (status.coincident > 0.0) raise_coincident();
    if (status.step_exceeded > 0.0) estimator.warn_step();
    if (status.wells > 0.0) wells.reduce(world);
    if (attempt > 0 || estimator.measuring() || !reference->due(status.distortion2)) break;
    reference->apply(form->kept_deformation(), *form);
    // the repeated pass tallies the particles' energies again
    if (pass.eflag) ev_init(eflag, vflag);
  }
  last_status = status;
  kept_generation = families->generation();
  form->forces(pass);
}

// The one reduction of a force evaluation: what the pass found on each rank, the contact of the
// last evaluation, and the particles that reached the failure strain.
MPSStepStatus PairMPSElastoplastic::reduce_status(const MPSPassReport &report)
{
  MPSStepStatus status;
  status.distortion2 = report.max_distortion2;
  status.eroding = report.eroded;
  status.inverted = report.bad > 0 ? 1.0 : 0.0;
  status.coincident = coincident_tag > 0 ? 1.0 : 0.0;
  status.wells = wells.pending() ? 1.0 : 0.0;
  status.step_exceeded = estimator.step_exceeded(report.dt) ? 1.0 : 0.0;
  if (estimator.due()) status.minus_dt = -report.dt;
  if (plastic && plastic->failure_strain > 0.0)
    for (int i = 0; i < atom->nlocal && status.failed == 0.0; i++)
      if (families->failing(i)) status.failed = 1.0;
  status.reduce(world);
  return status;
}

// Erosion: the crushed particles are detached and the pass repeated (its energies too), until
// none is left to erode (at most four rounds).
void PairMPSElastoplastic::erode(MPSPassReport &report, MPSStepStatus &status, MPSPass &pass,
                                 int eflag, int vflag)
{
  for (int round = 0; status.eroding > 0.0 && round < 4; round++) {
    int crushed = 0;
    MPI_Allreduce(&report.eroded, &crushed, 1, MPI_INT, MPI_SUM, world);
    families->erode(form->eroding(), *form);
    neroded += crushed;
    if (pass.eflag) ev_init(eflag, vflag);
    pass.reuse = false;
    report = form->particles(pass);
    status = reduce_status(report);
  }
}

// Coincident particles of different bodies found by the last contact evaluation (their pair got
// no force): the error, on every rank (collective).
void PairMPSElastoplastic::raise_coincident()
{
  mps_collective_error(lmp, coincident_tag, coincident_message);
  coincident_tag = 0;
}

void PairMPSElastoplastic::contact_forces(bool ev, bool vir)
{
  // the bonding criteria of adhesion read the plastic state of both ends
  // and the committed state of the step before: whether a pair was bonded then
  if (contact_model->adhesion) {
    forward({"interface plastic state", plastic->trial, nullptr, contact_model->criterion_first(),
             contact_model->criterion_count()});
    forward({"interface committed plastic state", plastic->state, nullptr,
             contact_model->criterion_first(), contact_model->criterion_count()});
  }
  const MPSTally t{eflag_global, eflag_atom, vflag_global, vflag_atom,
                   &eng_vdwl,    eatom,      virial,       vatom};
  MPSContact::Counts counts;
  const double *const *state = contact_model->adhesion ? plastic->trial : nullptr;
  const double *const *committed = contact_model->adhesion ? plastic->state : nullptr;
  const int dim = domain->dimension;
  mps_dispatch(
      [&](auto e, auto v) {
        constexpr bool E = decltype(e)::value, V = decltype(v)::value;
        coincident_tag =
            dim == 2
                ? contact_model->compute<2, E, V>(state, committed, t, counts, coincident_message)
                : contact_model->compute<3, E, V>(state, committed, t, counts, coincident_message);
      },
      ev, vir);
  pvector[0] = counts.touching;
  pvector[1] = counts.bonded;
  wells.record(update->ntimestep, counts.wells);
  // a pair without a direction got no force: at a setup the deck is wrong, so stop now; during a
  // run the next status reduction (or the end of the run) raises it
  if (update->setupflag) raise_coincident();
}

/* ---------------------------------------------------------------------- */

double PairMPSElastoplastic::particle_step(int i) const
{
  return form ? form->particle_step(i) : INFINITY;
}

int PairMPSElastoplastic::partners(int i) const
{
  return fixref && fixref->built ? fixref->family_size(i) : 0;
}

void PairMPSElastoplastic::contact_pairs(int i, int &touching, int &bonded) const
{
  touching = bonded = 0;
  if (have_contact)
    contact_model->count_pairs(contact_model->adhesion ? plastic->trial : nullptr, i, touching,
                               bonded);
}

const double *PairMPSElastoplastic::particle_volumes() const
{
  return families->volume();
}

const mps::Material &PairMPSElastoplastic::material(int m) const
{
  return materials->materials[m];
}

void PairMPSElastoplastic::deformation_gradient(int i, double *F) const
{
  form->deformation_gradient(i, F);
}

void PairMPSElastoplastic::cauchy_stress(int i, double *sigma) const
{
  form->cauchy_stress(i, sigma);
}

void PairMPSElastoplastic::forward(const MPSChannel &channel)
{
  sending = &channel;
  comm->forward_comm(this);
  sending = nullptr;
}

int PairMPSElastoplastic::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  return mps_pack_channel(*sending, n, list, buf);
}

void PairMPSElastoplastic::unpack_forward_comm(int n, int first, double *buf)
{
  mps_unpack_channel(*sending, n, first, buf);
}

// "linear_limit": the measured 2 / omega_max of the particles as set up (-1: not measured here)
void *PairMPSElastoplastic::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, "linear_limit") == 0) return const_cast<double *>(estimator.linear_limit());
  return nullptr;
}

double PairMPSElastoplastic::memory_usage()
{
  double bytes = Pair::memory_usage();
  bytes += families->memory_usage();
  if (form) bytes += form->memory_usage();
  return bytes;
}
