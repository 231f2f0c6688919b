/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "pair_mps_elastoplastic.h"

#include "fix_mps_plastic.h"
#include "fix_mps_reference.h"
#include "mps_collective.h"
#include "mps_contact.h"
#include "mps_families.h"
#include "mps_formulation.h"
#include "mps_free_flight.h"
#include "mps_materials.h"

#include "kernel/stable_step.h"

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
      families(new MPSFamilies(lmp, this)), flight(new MPSFreeFlight(lmp)), estimator(lmp)
{
  single_enable = 0;
  restartinfo = 0;
  // compute pair mps/elastoplastic: [1] touching contact pairs, [2] bonded contact pairs,
  // [3] detached particles (no bond left: fragments or failed particles), [4] reference updates,
  // [5] bodies in free flight (not computed: free_flight skip), [6] particles eroded (erode)
  nextra = 6;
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
  if (fixref && modify->get_fix_by_id(FIX_ID)) modify->delete_fix(FIX_ID);
  // the sort bin was ours, not the deck's: another pair style picks its own
  if (sort_binsize > 0.0 && atom->userbinsize == sort_binsize) atom->userbinsize = 0.0;
}

/* ---------------------------------------------------------------------- */

void PairMPSElastoplastic::settings(int narg, char **arg)
{
  set = MPSSettings::parse(lmp, narg, arg);
  estimator.forget(); // the linear limit is measured again at the next setup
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
               mps::kinematics_name(set.kin), dim,
               dim == 2 ? "plane_strain or plane_stress" : "3d");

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

  // particle spacing per type from the particle volume m / rho: the per-type mass, or the
  // largest per-atom mass (a type without particles then has no spacing until it has some)
  std::vector<double> vmax(ntypes + 1, 0.0), all(ntypes + 1, 0.0);
  if (!atom->rmass)
    for (int t = 1; t <= ntypes; t++) vmax[t] = atom->mass[t] / mat[type_material[t]].density;
  for (int i = 0; i < atom->nlocal && atom->rmass; i++) {
    const int t = atom->type[i];
    vmax[t] = MAX(vmax[t], atom->rmass[i] / mat[type_material[t]].density);
  }
  MPI_Allreduce(vmax.data(), all.data(), ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  double remax = 0.0;
  for (int t = 1; t <= ntypes; t++) type_spacing[t] = std::pow(all[t], 1.0 / dim);
  families->start_run();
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

  fixref = dynamic_cast<FixMPSReference *>(modify->get_fix_by_id(FIX_ID));
  if (!fixref)
    fixref =
        dynamic_cast<FixMPSReference *>(modify->add_fix(fmt::format("{} all {}", FIX_ID, FIX_ID)));
  // on the configuration the families are built from (later runs may compress the body)
  if (!fixref->built) check_particle_volumes();

  // Families reach as far as break_factor * re (further once an updated reference has grown
  // the reach with the stretch): ghosts must cover that plus the skin.
  const double ghost_range = MAX(set.break_factor * remax, fixref->reach) + neighbor->skin;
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
  flight->init(set.skip_free_flight, body_map.get(), fixref, type_spacing);
  warned_reach = false;

  families->init({set.weight, set.break_factor, re_pair, body_map.get(), type_spacing,
                  type_material, &mat, fixed_groupbit, !set.tensor(), remax, set.update},
                 fixref, plastic);
  const MPSModel model{set,    &materials->laws, type_material, families.get(), &estimator,
                       fixref, plastic,          this,          keep_fields};
  form = MPSFormulation::create(lmp, model);
  // the widest channel: the formulation's, or the plastic state the bonding criteria read
  comm_forward = std::max(form->forward_width(), MPSContact::criterion_count);
  print_laws();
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
  const auto &mat = materials->materials;
  std::vector<double> volume_sum(ntypes + 1, 0.0), lo(3 * (ntypes + 1), INFINITY),
      hi(3 * (ntypes + 1), -INFINITY);
  std::vector<bigint> count(ntypes + 1, 0);
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[t];
    volume_sum[t] += m / mat[type_material[t]].density;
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
    const auto &m = mat[type_material[t]];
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
  // the instability criterion reads the Johnson-Cook adiabatic tangent: it needs that law
  const auto &cs = contact_model->settings(i, j);
  if (cs.strength > 0.0 && cs.criterion == MPSContact::Settings::Criterion::instability)
    for (int t : {i, j}) {
      const auto &law = materials->laws[type_material[t]];
      if (!plastic || law.flow != mps::MaterialLaw::Flow::johnson_cook)
        error->all(FLERR,
                   "pair_coeff {} {} contact adhesion instability: material {} (file {}, line {}) "
                   "of type {} needs Johnson-Cook hardening (a johnson_cook line, and fix "
                   "mps/plastic hardening johnson_cook or auto); the strain or temperature "
                   "criteria work with any law",
                   i, j, law.data.name, law.data.file, law.data.line, t);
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
  } else if (families->failure_pending()) {
    families->refresh(*form);
  }
  flight->check(rebuilt && have_contact ? &contact_model->partner_offsets() : nullptr);

  if (!estimator.measured()) {
    ev_init(0, 0);
    families->coefficients_kept = false;
    families->idle = nullptr; // the limit is measured on every particle
    const int *mask = atom->mask;
    estimator.measure([&]() { internal_forces(0, 0); },
                      [&](int i) {
                        return !families->empty(i) &&
                               !(fixed_groupbit && (mask[i] & fixed_groupbit));
                      });
    families->coefficients_kept = false;
    ev_init(eflag, vflag);
  }
  families->idle = flight->idle();

  estimator.begin_evaluation();
  internal_forces(eflag, vflag);
  estimator.check_step();
  families->coefficients_kept = fixed_groupbit != 0;

  pvector[0] = pvector[1] = 0.0;
  pvector[2] = 0.0;
  pvector[3] = comm->me == 0 ? static_cast<double>(nupdates) : 0.0; // summed over ranks
  pvector[4] = comm->me == 0 ? static_cast<double>(flight->sleeping_bodies()) : 0.0;
  pvector[5] = comm->me == 0 ? static_cast<double>(neroded) : 0.0;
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

// The internal (family) forces on the owned atoms, added to f. When some F strays too far from
// the identity (keyword update), the reference moves to the current configuration and pass 1
// is repeated (at most once: right after an update F is the identity to round-off); that
// step's stresses are unchanged by the move.
void PairMPSElastoplastic::internal_forces(int eflag, int vflag)
{
  const bool ev = eflag_either != 0, vir = vflag_either != 0;
  const MPSTally tally{eflag_global, eflag_atom, vflag_global, vflag_atom,
                       &eng_vdwl,    eatom,      virial,       vatom};
  for (int attempt = 0; attempt < 2; attempt++) {
    auto report = form->particles(tally, ev, families->coefficients_kept);
    // erosion: the crushed particles are detached and the pass repeated (its energies too)
    for (int round = 0; set.erode > 0.0 && round < 4; round++) {
      int crushed = 0;
      MPI_Allreduce(&report.eroded, &crushed, 1, MPI_INT, MPI_SUM, world);
      if (crushed == 0) break;
      families->erode(form->eroding(), *form);
      neroded += crushed;
      if (ev) ev_init(eflag, vflag);
      report = form->particles(tally, ev, false);
    }
    if (estimator.due()) estimator.set_local({report.dt, report.stretch, report.limit_tag});
    mps_collective_error(lmp, report.bad, report.message);
    if (attempt > 0 || estimator.measuring()) break;
    if (!families->update_requested && !update_due(report.max_distortion2)) break;
    update_reference();
    // the repeated pass tallies the particles' energies again
    if (ev) ev_init(eflag, vflag);
  }
  form->forces(tally, vir, fixed_groupbit && !vir);
}

// Whether the largest |F_ab - delta_ab| (squared, on this rank) calls for a reference update.
bool PairMPSElastoplastic::update_due(double max_distortion2) const
{
  if (set.update <= 0.0) return false;
  double all = 0.0;
  MPI_Allreduce(&max_distortion2, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  return all > set.update * set.update;
}

// Compressed particles now sit closer than l0 in the reference: the log names the nearest
// partners and the step they allow, d_min / (c + v) (the run's step check warns when dt
// exceeds the estimate, which follows the compression through fref)
void PairMPSElastoplastic::update_reference()
{
  warn_reach(form->kept_deformation());
  families->update_reference(form->kept_deformation(), *form);
  nupdates++;
  const int *type = atom->type;
  double local[2] = {INFINITY, INFINITY}, all[2]; // nearest partner / l0, estimate
  for (int i = 0; i < atom->nlocal; i++) {
    const double d = families->nearest_partner(i);
    if (d == INFINITY) continue;
    local[0] = MIN(local[0], d / type_spacing[type[i]]);
    local[1] =
        MIN(local[1], estimator.step_scale() * d / estimator.signal_speed(atom->v[i], type[i]));
  }
  MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_MIN, world);
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "pair mps/elastoplastic: reference update {} at step {}: nearest partners "
                   "{:.4g} l0 apart, stable dt estimate {:.6g}\n",
                   nupdates, update->ntimestep, all[0], all[1]);
}

// At a reference update (defgrad: the material deformation gradients the reference takes), a
// family is rebuilt from the particles within the families' reach now (the ghosts reach no
// further; it grows with the stretch up to four times break * re): along a direction the
// material has stretched by more than reach / l0, even the particle's nearest neighbours of
// the initial lattice lie beyond it, and the new family loses that direction, which can invert
// it (examples/taylor/in.strip, doc/validation.md 6.3). Say so once per run, naming the
// particle that is furthest past it (collective).
void PairMPSElastoplastic::warn_reach(const double *const *defgrad)
{
  if (warned_reach) return;
  struct {
    double excess;
    int tag;
  } mine = {0.0, 0}, most;
  double stretch = 0.0, reach = 0.0;
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    if (families->empty(i)) continue;
    const double lambda = mps::largest_stretch(defgrad[i]);
    const double r = families->reach() / type_spacing[type[i]];
    if (lambda / r > mine.excess) {
      mine = {lambda / r, static_cast<int>(atom->tag[i])};
      stretch = lambda;
      reach = r;
    }
  }
  MPI_Allreduce(&mine, &most, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  if (most.excess <= 1.0) return;
  warned_reach = true;
  double values[2] = {stretch, reach};
  MPI_Bcast(values, 2, MPI_DOUBLE, mps_lowest_tag(lmp, most.tag == mine.tag ? mine.tag : 0).rank,
            world);
  if (comm->me == 0)
    error->warning(FLERR,
                   "Step {}: atom {} is stretched {:.3g} times along one direction since the "
                   "start, beyond the reach of its updated family, {:.3g} l0 (it grows up to four "
                   "times break * re): "
                   "along it the family has lost even its nearest initial neighbours, which can "
                   "invert particles (raise break; doc/validation.md 6.3)",
                   update->ntimestep, most.tag, values[0], values[1]);
}

void PairMPSElastoplastic::contact_forces(bool ev, bool vir)
{
  // the bonding criteria of adhesion read the plastic state of both ends
  if (contact_model->adhesion)
    forward({"interface plastic state", plastic->trial, nullptr, MPSContact::criterion_first,
             MPSContact::criterion_count});
  const MPSContact::Tally t{eflag_global, eflag_atom, vflag_global, vflag_atom,  &eng_vdwl,
                            eatom,        virial,     vatom,        &pvector[0], &pvector[1]};
  const double *const *state = contact_model->adhesion ? plastic->trial : nullptr;
  std::string message;
  tagint bad = 0;
  const int dim = domain->dimension;
  mps_dispatch(
      [&](auto e, auto v) {
        constexpr bool E = decltype(e)::value, V = decltype(v)::value;
        bad = dim == 2 ? contact_model->compute<2, E, V>(state, t, message)
                       : contact_model->compute<3, E, V>(state, t, message);
      },
      ev, vir);
  mps_collective_error(lmp, bad, message);
}

/* ---------------------------------------------------------------------- */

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
  return families->volume;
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
  const MPSChannel &ch = *sending;
  int m = 0;
  for (int ii = 0; ii < n; ii++) {
    const int i = list[ii];
    if (ch.rows)
      for (int k = 0; k < ch.count; k++) buf[m++] = ch.rows[i][ch.first + k];
    else
      buf[m++] = ch.values[i];
  }
  return m;
}

void PairMPSElastoplastic::unpack_forward_comm(int n, int first, double *buf)
{
  const MPSChannel &ch = *sending;
  int m = 0;
  for (int i = first; i < first + n; i++) {
    if (ch.rows)
      for (int k = 0; k < ch.count; k++) ch.rows[i][ch.first + k] = buf[m++];
    else
      ch.values[i] = buf[m++];
  }
}

double PairMPSElastoplastic::memory_usage()
{
  double bytes = Pair::memory_usage();
  bytes += families->memory_usage();
  if (form) bytes += form->memory_usage();
  return bytes;
}
