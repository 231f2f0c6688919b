/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "mps_families.h"

#include "fix_mps_plastic.h"
#include "fix_mps_reference.h"
#include "mps_bodies.h"
#include "mps_collective.h"
#include "mps_formulation.h"

#include "kernel/discretisation/stable_step.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "math_extra.h"
#include "memory.h"
#include "my_page.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using mps::Mat;

MPSFamilies::MPSFamilies(LAMMPS *lmp, MPSForwarder *c) : Pointers(lmp), courier(c) {}

MPSFamilies::~MPSFamilies()
{
  memory->destroy(offset);
  memory->destroy(frozen_flags);
  memory->destroy(weight);
  memory->destroy(length);
  memory->destroy(volumes);
  memory->destroy(detach);
}

void MPSFamilies::init(const Config &config, FixMPSReference *fixref, const FixMPSPlastic *pl)
{
  cfg = config;
  ref = fixref;
  plastic = pl;
  stamp = -1;
  capacity = 0; // |X| may be kept now, or no longer
}

void MPSFamilies::start_run()
{
  detached_in_run = 0;
  detach_warning_at = 1;
}

void MPSFamilies::grow(int nmax)
{
  if (nmax <= nmax_atom) return;
  nmax_atom = nmax;
  memory->destroy(volumes);
  memory->destroy(detach);
  memory->create(volumes, nmax_atom, "pair:volume");
  memory->create(detach, nmax_atom, "pair:detach");
  stamp = -1;
}

bool MPSFamilies::periodic() const
{
  return domain->xperiodic || domain->yperiodic || domain->zperiodic;
}

template <bool PERIODIC, bool AXIS>
mps::Positions<PERIODIC, AXIS, true> MPSFamilies::positions() const
{
  return {atom->x, ref->x0, domain->periodicity, ref->prd0};
}
template mps::Positions<true, false, true> MPSFamilies::positions<true>() const;
template mps::Positions<false, false, true> MPSFamilies::positions<false>() const;
template mps::Positions<true, true, true> MPSFamilies::positions<true, true>() const;
template mps::Positions<false, true, true> MPSFamilies::positions<false, true>() const;

mps::FamilyView<float, tagint> MPSFamilies::view() const
{
  return {offset, ref->partner[0], weight, length, ref->maxpartner};
}

int MPSFamilies::code(int i, int c) const
{
  return static_cast<int>(ref->partner[i][c - offset[i]]);
}

void MPSFamilies::build(bool newborn)
{
  const int nlocal = atom->nlocal;
  if (cfg.bodies->molecule()) check_ghost_molecules();
  // a newborn family takes only partners born with it: flag them on the ghosts too
  born_flags.assign(nlocal, 1);
  if (newborn) {
    for (int i = 0; i < nlocal; i++) {
      born_flags[i] = ref->pending(i);
      detach[i] = born_flags[i] ? 1.0 : 0.0;
    }
    courier->forward(detach_channel());
  }
  neighbor->build_one(list_family);
  const int *type = atom->type;
  double **x = atom->x;
  const tagint *tag = atom->tag;
  // the partners are counted, then written straight into the rows of their IDs, so that the
  // list's pages and the rows are all the build holds at once (doc/performance.md)
  std::vector<int> count(nlocal, 0);
  for (int pass = 0; pass < 2; pass++) {
    for (int ii = 0; ii < list_family->inum; ii++) {
      const int i = list_family->ilist[ii];
      if (!born_flags[i]) continue;
      int n = 0;
      tagint *row = pass == 1 ? ref->partner[i] : nullptr;
      auto take = [&](tagint id) {
        if (row) row[n] = id;
        n++;
      };
      for (int jj = 0; jj < list_family->numneigh[i]; jj++) {
        const int j = list_family->firstneigh[i][jj] & NEIGHMASK;
        if (newborn && detach[j] < 0.5) continue;
        if (joins(i, j, false)) take(tag[j]);
        if (cfg.axis && joins(i, j, true)) take(-tag[j]);
      }
      if (cfg.axis && joins(i, i, true)) take(-tag[i]); // its own mirror image
      count[i] = n;
    }
    if (pass == 0) {
      int largest = 0;
      for (const int n : count) largest = MAX(largest, n);
      ref->start_build(largest, newborn);
    }
  }
  release_list_pages();
  for (int i = 0; i < nlocal; i++)
    if (born_flags[i]) ref->finish_row(i, count[i]);
  ref->finish_build();
  tagint bad = 0;
  for (int i = 0; i < nlocal; i++)
    if (born_flags[i] && ref->npartner[i] == 0 && (bad == 0 || atom->tag[i] < bad))
      bad = atom->tag[i];
  std::string message;
  if (bad > 0) {
    const int b = atom->map(bad), t = type[b];
    message = fmt::format("Atom {} has no family: no particle of its body lies within re = {:.6g} "
                          "(body {}; re from the spacing l0 = (m/rho)^(1/d) = {:.6g} of type {}: "
                          "check the mass; a body of one particle cannot carry stress)",
                          bad, cfg.re_pair[t][t], cfg.bodies->of(b), cfg.type_spacing[t], t);
  }
  mps_collective_error(lmp, bad, message);

  // A partner closer than half the spacing is an overlap (two particles on one site) or a mass
  // that does not match the lattice, which sets l0, re and the volumes: both are input errors.
  bad = 0;
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; born_flags[i] && k < ref->npartner[i]; k++) {
      const tagint id = ref->partner[i][k];
      const int j = domain->closest_image(i, atom->map(id < 0 ? -id : id));
      double xj[3] = {x[j][0], x[j][1], x[j][2]};
      if (id < 0) xj[0] = -xj[0];
      const double r = std::sqrt(MathExtra::distsq3(x[i], xj));
      const double l0 = MIN(cfg.type_spacing[type[i]], cfg.type_spacing[type[j]]);
      if (r >= 0.5 * l0 || (bad > 0 && atom->tag[i] >= bad)) continue;
      bad = atom->tag[i];
      const tagint body = cfg.bodies->of(i);
      if (id < 0) {
        message = fmt::format("Atom {} at x = {:.6g} lies {:.6g} from the mirror image of atom {} "
                              "across the axis, less than half the particle spacing l0 = {:.6g}: "
                              "start the lattice half a spacing from the axis (x = l0/2)",
                              bad, x[i][0], r, atom->tag[j], l0);
        continue;
      }
      message = r == 0.0
                    ? fmt::format("Atoms {} and {} of body {} coincide (both at {:.6g} "
                                  "{:.6g} {:.6g}): remove one of them",
                                  bad, atom->tag[j], body, x[i][0], x[i][1], x[i][2])
                    : fmt::format("Atoms {} and {} of body {} are {:.6g} apart, less than half "
                                  "the particle spacing l0 = (m/rho)^(1/d) = {:.6g}: the "
                                  "particles overlap, or the mass does not match the lattice "
                                  "(set 'mass', or the per-atom masses with 'set ... mass')",
                                  bad, atom->tag[j], body, r, l0);
    }
  mps_collective_error(lmp, bad, message);
  fresh = true;
  stamp = -1;
}

// By molecule, a family is chosen among owned and ghost atoms by their molecule IDs: the ghosts
// must carry their owners' (fix property/atom mol without 'ghost yes' leaves them unset, and
// the families would silently stop at every periodic boundary and subdomain face).
void MPSFamilies::check_ghost_molecules()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const tagint *molecule = atom->molecule;
  for (int i = 0; i < nlocal; i++) detach[i] = static_cast<double>(molecule[i]);
  courier->forward(detach_channel());
  tagint bad = 0;
  std::string message;
  for (int g = nlocal; g < nall; g++) {
    if (detach[g] == static_cast<double>(molecule[g])) continue;
    if (bad > 0 && atom->tag[g] >= bad) continue;
    bad = atom->tag[g];
    message = fmt::format("The ghost image of atom {} carries molecule ID {}, its owner {}: with "
                          "pair_style mps/elastoplastic bodies molecule the ghost atoms need "
                          "their molecule IDs (fix property/atom mol ghost yes)",
                          bad, molecule[g], static_cast<tagint>(detach[g]));
  }
  mps_collective_error(lmp, bad, message);
}

bool MPSFamilies::newborn_pending() const
{
  int mine = 0, all = 0;
  for (int i = 0; i < atom->nlocal && !mine; i++) mine = ref->pending(i);
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MAX, world);
  return all > 0;
}

bool MPSFamilies::stale() const
{
  return stamp < 0 || neighbor->ago == 0 || nmax_offset < atom->nlocal + 1;
}

// With a failure strain, a bonded particle that reached it in its trial state is detached at the
// next step (its committed state then), not at the next neighbour-list rebuild.
bool MPSFamilies::failing(int i) const
{
  return plastic && plastic->failure_strain > 0.0 && !empty(i) &&
         plastic->trial[i][mps::plastic::alpha] >= plastic->failure_strain;
}

// Map partner IDs to local indices (closest image), drop bonds longer than break * re, and
// recompute the per-particle reference data of the families. A particle that can no longer
// carry stress (its family no longer spans the space after bonds broke, or its plastic strain
// reached the failure strain of fix mps/plastic) is detached: all its bonds are dropped, at both
// ends, and it moves on as a free particle that only touches other bodies. Dropping them can
// leave a partner degenerate in turn, hence the loop.
void MPSFamilies::refresh(MPSFormulation &formulation)
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int *type = atom->type;

  if (nmax_offset < nlocal + 1) {
    nmax_offset = atom->nmax + 1;
    memory->destroy(offset);
    memory->create(offset, nmax_offset, "pair:cache_offset");
    memory->destroy(frozen_flags);
    memory->create(frozen_flags, nmax_offset, "pair:frozen");
  }
  int total = 0;
  for (int i = 0; i < nlocal; i++) total += ref->npartner[i];
  if (total > capacity) {
    capacity = total + total / 8 + 16;
    memory->destroy(weight);
    memory->create(weight, capacity, "pair:cache_w");
    memory->destroy(length);
    if (cfg.bond_lengths) memory->create(length, capacity, "pair:cache_r0");
  }
  // per-atom masses reach the ghosts only with some atom styles (not fix property/atom rmass
  // without 'ghost yes'): the owners' volumes are sent
  for (int i = 0; i < (atom->rmass ? nlocal : nall); i++) {
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[type[i]];
    volumes[i] = m / (*cfg.materials)[cfg.type_material[type[i]]].density;
  }
  if (atom->rmass) courier->forward({"particle volumes", nullptr, volumes, 0, 1});

  // which particles had bonds before this refresh: those left with none are newly detached
  // (flagged below, or every bond stretched beyond break or lost to detached partners)
  had_bonds.assign(nlocal, 0);
  for (int i = 0; i < nlocal; i++) had_bonds[i] = ref->npartner[i] > 0;
  map();
  while (geometry(formulation) > 0) {
    courier->forward(detach_channel());
    bigint dropped = 0, all = 0;
    for (int i = 0; i < nlocal; i++) {
      const bool free_i = detach[i] > 0.5;
      // backwards: drop_partner moves the last partner, already examined, into slot k
      for (int k = ref->npartner[i] - 1; k >= 0; k--)
        if (free_i || detach[mps::partner_of(code(i, offset[i] + k))] > 0.5) {
          ref->drop_partner(i, k);
          dropped++;
        }
    }
    MPI_Allreduce(&dropped, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (all == 0) break;
    map();
  }
  fresh = false;
  stamp = 1;
  refreshes++;
  if (cfg.updating) {
    bigint all = 0;
    MPI_Allreduce(&overstretched, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    outgrown_bonds = all > 0;
  }
  bigint newly_detached = 0, all_detached = 0;
  tagint first_detached = 0;
  double first_at[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < nlocal; i++)
    if (had_bonds[i] && ref->npartner[i] == 0) {
      newly_detached++;
      if (first_detached == 0 || atom->tag[i] < first_detached) {
        first_detached = atom->tag[i];
        memcpy(first_at, atom->x[i], sizeof(first_at));
      }
    }
  MPI_Allreduce(&newly_detached, &all_detached, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all_detached > 0) warn_detached(all_detached, first_detached, first_at);
  mark_frozen();
}

// particles of the fixed group: 1 = skip the force, 2 = also the stress (the whole family is
// fixed, so no moving particle reads its coefficients, and they do not change). Valid for
// this local order: the coefficients kept from the last step may be reused from the next one.
void MPSFamilies::mark_frozen()
{
  const int *mask = atom->mask;
  const int bit = cfg.fixed_groupbit;
  for (int i = 0; i < atom->nlocal; i++) {
    frozen_flags[i] = 0;
    if (!(mask[i] & bit)) continue;
    frozen_flags[i] = 2;
    for (int c = offset[i]; c < offset[i + 1]; c++)
      if (!(mask[mps::partner_of(code(i, c))] & bit)) frozen_flags[i] = 1;
  }
}

// The family list is read only by build: its pages (4 B per pair within re + skin, as many
// entries as the families themselves) go back before the families are stored, so that the two
// never coexist: -400 B per particle at 122 partners (doc/performance.md). Only pages the list
// owns: not when it copies another list, nor when another list copies it.
void MPSFamilies::release_list_pages()
{
  if (!list_family->ipage || (list_family->copy && !list_family->trim)) return;
  for (int l = 0; l < neighbor->nlist; l++)
    if (neighbor->lists[l] != list_family && neighbor->lists[l]->listcopy == list_family) return;
  for (int t = 0; t < comm->nthreads; t++)
    list_family->ipage[t].init(list_family->oneatom, list_family->pgsize);
}

// local index of each partner (closest image) from the partner IDs, dropping bonds stretched
// beyond break * re (total Lagrangian) or lost with their partner
void MPSFamilies::map()
{
  const int nlocal = atom->nlocal;
  double **x = atom->x;
  const int *type = atom->type;
  int *npartner = ref->npartner;
  tagint **rows = ref->partner;
  const double reach_now = reach();
  int m = 0;
  overstretched = 0;
  tagint crossing = 0, crossing_partner = 0; // a family that crosses bodies
  for (int i = 0; i < nlocal; i++) {
    offset[i] = m;
    // slots below k hold codes of this map, slots from k on what the row held before it
    for (int k = 0; k < npartner[i]; k++) {
      const tagint id = ref->partner_id(i, k);
      const bool mirror = id < 0; // the mirror image across the axis
      int j = atom->map(mirror ? -id : id);
      bool keep = j >= 0;
      if (keep) {
        j = domain->closest_image(i, j);
        if (!cfg.bodies->same(i, j) && (crossing == 0 || atom->tag[i] < crossing))
          crossing = atom->tag[i], crossing_partner = atom->tag[j];
        const double dx = (mirror ? -x[j][0] : x[j][0]) - x[i][0], dy = x[j][1] - x[i][1],
                     dz = x[j][2] - x[i][2];
        const double rb =
            cfg.updating ? reach_now : cfg.break_factor * cfg.re_pair[type[i]][type[j]];
        keep = dx * dx + dy * dy + dz * dz <= rb * rb;
        // with an updated reference a bond that outgrew the reach calls for new families at
        // once; it is still a ghost (it grew by less than the skin since the last map)
        if (!keep && cfg.updating) keep = ++overstretched > 0;
      }
      if (!keep) {
        ref->drop_partner(i, k--);
        continue;
      }
      rows[i][k] = mirror ? ~j : j;
      m++;
    }
    ref->coded[i] = 1;
  }
  // what the codes stand for until the next map (a row coded now is read back through it)
  const int nall = nlocal + atom->nghost;
  ref->slot_tag.assign(atom->tag, atom->tag + nall);
  offset[nlocal] = m;
  mps_collective_error(
      lmp, crossing,
      crossing == 0
          ? std::string()
          : fmt::format("Atom {}'s family partner {} now belongs to another body: molecule IDs "
                        "changed after the families were built, or the ghost atoms carry none "
                        "(with bodies molecule and fix property/atom, use 'ghost yes')",
                        crossing, crossing_partner));
}

// Weights (and bond lengths) of the mapped families, then the formulation's per-particle
// geometry; flags in the detach channel the owned particles to detach and returns their number
// (over all ranks) among those that still have bonds. On families just built, a degenerate one
// is the deck's error, not fracture: stop.
int MPSFamilies::geometry(MPSFormulation &formulation)
{
  const int nlocal = atom->nlocal;
  const int dim = domain->dimension;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const double failure = plastic ? plastic->failure_strain : 0.0;
  tagint renumbered = 0, renumbered_partner = 0;
  double renumbered_distance = 0.0;
  if (ref->fref) prepare_metric();
  with_positions([&](auto pos) {
    for (int i = 0; i < nlocal; i++)
      for (int c = offset[i]; c < offset[i + 1]; c++) {
        const int j = pos.index(code(i, c));
        double X[3] = {0.0, 0.0, 0.0};
        pos.template reference<3>(i, code(i, c), X);
        const double r0 = std::sqrt(X[0] * X[0] + X[1] * X[1] + X[2] * X[2]);
        // stored in single precision (half the bytes of the largest per-partner array): every
        // sum uses the stored value, so the operators stay exact and the forces an exact gradient
        const double d0 = ref->fref ? initial_distance(i, code(i, c), X) : r0;
        const double re = cfg.re_pair[type[i]][type[j]];
        weight[c] = static_cast<float>(mps::weight(cfg.weight, d0, re));
        // a partner found within re can only lie beyond it if the IDs it is known by now
        // belong to other particles (IDs renumbered after the families were built)
        if (d0 > (1.0 + 1e-9) * re && std::isfinite(d0) && (renumbered == 0 || tag[i] < renumbered))
          renumbered = tag[i], renumbered_partner = tag[j], renumbered_distance = d0 / re;
        if (length) length[c] = r0;
      }
  });

  std::vector<char> ok(nlocal, 0);
  formulation.geometry(ok);
  tagint bad = 0;
  std::string message;
  int count = 0;
  for (int i = 0; i < nlocal; i++) {
    const bool bonded = !empty(i);
    const bool just_built = fresh && i < static_cast<int>(born_flags.size()) && born_flags[i];
    if (!ok[i] && bonded && just_built && (bad == 0 || tag[i] < bad)) {
      bad = tag[i];
      message = fmt::format("Atom {} has a degenerate family ({} partners do not span {} "
                            "dimensions): the tensor formulation needs a non-degenerate "
                            "neighbourhood",
                            tag[i], size(i), dim);
    }
    const bool failed = (failure > 0.0 && plastic->state[i][mps::plastic::alpha] >= failure) ||
                        (eroding && (*eroding)[i]);
    detach[i] = bonded && (!ok[i] || failed) ? 1.0 : 0.0;
    if (detach[i] > 0.5) count++;
  }
  mps_collective_error(
      lmp, renumbered,
      renumbered == 0
          ? std::string()
          : fmt::format("Atom {}'s family partner {} lies {:.4g} re from it in the reference "
                        "configuration, where every partner lies within re: the atom IDs changed "
                        "after the families were built (delete_atoms renumbers them unless given "
                        "'compress no', reset_atoms id renumbers them). Families are kept by atom "
                        "ID",
                        renumbered, renumbered_partner, renumbered_distance));
  mps_collective_error(lmp, bad, message);
  int all = 0;
  MPI_Allreduce(&count, &all, 1, MPI_INT, MPI_SUM, world);
  return all;
}

void MPSFamilies::erode(const std::vector<char> &flags, MPSFormulation &formulation)
{
  eroding = &flags;
  refresh(formulation);
  eroding = nullptr;
}

// A detached particle flies on as a free particle: it can leave a fixed box ("Lost atoms") or
// spoil a measure of its body's extent, so say so, naming the lowest detached atom ID and its
// position. Once per run, then again each time the run's count has doubled (collective).
void MPSFamilies::warn_detached(bigint count, tagint first, const double *at)
{
  const auto lowest = mps_lowest_tag(lmp, first);
  double where[3] = {at[0], at[1], at[2]};
  MPI_Bcast(where, 3, MPI_DOUBLE, lowest.rank, world);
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
                   detached_in_run, lowest.tag, where[0], where[1], where[2],
                   count > 1 ? "their" : "its");
}

// The owned and ghost atoms without bonds, flagged in the detach channel: a family search of a
// reference update takes no detached particle.
const double *MPSFamilies::flag_unbonded()
{
  for (int i = 0; i < atom->nlocal; i++) detach[i] = empty(i) ? 1.0 : 0.0;
  courier->forward(detach_channel());
  return detach;
}

double MPSFamilies::reach() const
{
  return MAX(cfg.break_factor * cfg.re_max, ref->reach);
}

double MPSFamilies::nearest_partner(int i) const
{
  double d2 = INFINITY;
  with_positions([&](auto pos) {
    for (int c = offset[i]; c < offset[i + 1]; c++) {
      double X[3] = {0.0, 0.0, 0.0};
      pos.template reference<3>(i, code(i, c), X);
      d2 = MIN(d2, X[0] * X[0] + X[1] * X[1] + X[2] * X[2]);
    }
  });
  return d2 == INFINITY ? INFINITY : std::sqrt(d2);
}

// Length of dx, a vector of the reference configuration at atom k, in the initial
// configuration (through fref_k^-1; INFINITY if fref_k is singular)
double MPSFamilies::pulled_back(int k, const double *dx) const
{
  if (!fref_invertible[k]) return INFINITY;
  const Mat<3> &Rinv = fref_inverse[k];
  double s = 0.0;
  for (int a = 0; a < 3; a++) {
    const double y = Rinv.a[a][0] * dx[0] + Rinv.a[a][1] * dx[1] + Rinv.a[a][2] * dx[2];
    s += y * y;
  }
  return std::sqrt(s);
}

// Distance of a pair separated by dx in the reference configuration, in the initial
// configuration: the smaller of the two ends' pulled-back distances, so that it is symmetric
// and a pair joins when either end finds the other within re. With an updated reference the
// families keep the extent, in the material, that re gives them at the start (an ellipsoid in
// the current configuration, as in adaptive SPH), instead of losing the partners along
// stretched directions and crowding along compressed ones. (The average of the two, used
// before, drops a particle's real neighbours where the two ends' deformations differ: at the
// impact face of a plane-strain strip, doc/validation.md 6.3.)
// For the mirror image of j across the axis (code ~j), j's own view is that of the mirrored
// pair (j and the image of i): the vector M dx, M = diag(-1, 1, 1).
double MPSFamilies::initial_distance(int i, int code, const double *dx) const
{
  if (code < 0) {
    const double mdx[3] = {-dx[0], dx[1], dx[2]};
    return MIN(pulled_back(i, dx), pulled_back(~code, mdx));
  }
  return MIN(pulled_back(i, dx), pulled_back(code, dx));
}

// Whether j (mirror: its image across the axis) joins the family of i when the families are
// built: same body and closer than re.
bool MPSFamilies::joins(int i, int j, bool mirror) const
{
  const int *type = atom->type;
  if (!cfg.bodies->same(i, j)) return false;
  double **x = atom->x;
  const double dx[3] = {(mirror ? -x[j][0] : x[j][0]) - x[i][0], x[j][1] - x[i][1],
                        x[j][2] - x[i][2]};
  const double re = cfg.re_pair[type[i]][type[j]];
  return dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2] < re * re;
}

// fref^-1 of the owned and ghost atoms, for the pulled-back distances of a family refresh or
// search (each atom's is needed once per partner).
void MPSFamilies::prepare_metric()
{
  const int nall = atom->nlocal + atom->nghost;
  fref_inverse.resize(nall);
  fref_invertible.assign(nall, 0);
  for (int i = 0; i < nall; i++) {
    Mat<3> R;
    memcpy(&R.a[0][0], ref->fref[i], 9 * sizeof(double));
    fref_invertible[i] = mps::invert(R, fref_inverse[i]);
  }
}

double MPSFamilies::memory_usage() const
{
  // per atom: volume, detach flag; per partner: the weight, pairwise also |X| (the local codes
  // are FixMPSReference's partner rows)
  return (double)nmax_atom * 2 * sizeof(double) + (double)nmax_offset * sizeof(int) +
         (double)capacity * (sizeof(float) + (length ? sizeof(double) : 0));
}
