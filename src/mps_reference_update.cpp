/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "mps_reference_update.h"

#include "fix_mps_reference.h"
#include "mps_bodies.h"
#include "mps_collective.h"
#include "mps_exact_sum.h"
#include "mps_families.h"
#include "mps_formulation.h"
#include "mps_step_estimator.h"

#include "kernel/discretisation/cell_search.h"
#include "kernel/discretisation/stable_step.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "neighbor.h"
#include "update.h"

#include <array>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

using namespace LAMMPS_NS;

void MPSReferenceUpdate::init(const Config &config, FixMPSReference *fixref, MPSFamilies *fam,
                              const MPSStepEstimator *est)
{
  cfg = config;
  ref = fixref;
  families = fam;
  estimator = est;
}

bool MPSReferenceUpdate::due(double distortion2) const
{
  return cfg.threshold > 0.0 &&
         (families->outgrown() || distortion2 > cfg.threshold * cfg.threshold);
}

// Move the reference configuration to the current one (updated Lagrangian): fref takes the
// material deformation gradient just computed, and the families are rebuilt from the particles
// of the same body now within re in the initial metric, with their reference positions,
// weights and shape tensors. Detached particles stay detached: they take no part in the new
// families. That step's stresses are unchanged by the move.
void MPSReferenceUpdate::apply(const double *const *defgrad, MPSFormulation &formulation)
{
  warn_reach(defgrad);
  // what the old reference held beyond the material state goes to the material as work
  mps::ExactSum released = formulation.release_reference_energy();
  released_energy += mps_exact_sum(world, released);
  for (int i = 0; i < atom->nlocal; i++)
    if (!families->empty(i)) memcpy(ref->fref[i], defgrad[i], 9 * sizeof(double));
  const double *unbonded = families->flag_unbonded();
  comm->forward_comm(ref);
  families->prepare_metric();
  std::vector<int> offsets;
  std::vector<tagint> ids;
  material_families(unbonded, offsets, ids);
  ref->build(offsets, ids);
  families->refresh(formulation);
  grow_reach_with_stretch();
  updates++;
  log_update();
}

// The families of an update: j joins i when either end, pulled back to the initial
// configuration by its own fref, finds the other within re (the smaller of the two distances:
// each end's view of the pair, so that a particle stretched along a direction keeps its
// partners along it). In the current configuration a family is an ellipsoid as long as the
// stretch times re, so each particle searches as far as its own largest stretch needs, but no
// further than the reach, within which every partner is an owned atom or a ghost on every
// domain decomposition. Owned and ghost atoms both search: a ghost stretched towards an owned
// atom finds it. In axisymmetry the mirror images across the axis search and are found too, as
// the partners of the first build are (MPSFamilies::build).
void MPSReferenceUpdate::material_families(const double *unbonded, std::vector<int> &offsets,
                                           std::vector<tagint> &ids)
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const double reach_now = families->reach();
  // the points searched: the owned and ghost atoms, and in axisymmetry the mirror images across
  // the axis of those within the reach of it (point nall + k is the image of source[k])
  std::vector<const double *> point(atom->x, atom->x + nall);
  std::vector<int> source;
  std::vector<std::array<double, 3>> image;
  if (cfg.axis)
    for (int a = 0; a < nall; a++)
      if (atom->x[a][0] < reach_now) {
        source.push_back(a);
        image.push_back({-atom->x[a][0], atom->x[a][1], atom->x[a][2]});
      }
  for (const auto &p : image) point.push_back(p.data());
  const int npoint = static_cast<int>(point.size());
  auto real = [&](int p) { return p < nall ? p : source[p - nall]; };
  std::vector<double> rho(npoint, 0.0);
  for (int p = 0; p < npoint; p++) {
    const int a = real(p);
    if (unbonded[a] > 0.5 || !families->metric_invertible(a)) continue;
    rho[p] = MIN(reach_now, (1.0 + 1e-9) * mps::largest_stretch(ref->fref[a]) * cfg.re_max);
  }
  std::vector<std::pair<int, tagint>> bonds;
  mps::search_within(npoint, point.data(), rho.data(), cfg.re_max,
                     [&](int p, int q, const double *dx) {
                       if (p >= nall && q >= nall) return; // the image of a pair of atoms
                       const int a = real(p), b = real(q);
                       const bool mirror = (p >= nall) != (q >= nall);
                       if ((a >= nlocal && b >= nlocal) || unbonded[b] > 0.5) return;
                       if (!mirror && tag[a] == tag[b]) return;
                       if (!cfg.bodies->same(a, b)) return;
                       // the searching end's view: an image searching is its atom seeing the
                       // image of the other, along the mirrored vector
                       const double mdx[3] = {-dx[0], dx[1], dx[2]};
                       const double d = families->pulled_back(a, p >= nall ? mdx : dx);
                       if (d >= cfg.re_pair[type[a]][type[b]]) return;
                       const tagint sign = mirror ? -1 : 1;
                       if (a < nlocal) bonds.emplace_back(a, sign * tag[b]);
                       if (b < nlocal) bonds.emplace_back(b, sign * tag[a]);
                     });
  offsets.assign(nlocal + 1, 0);
  for (const auto &bond : bonds) offsets[bond.first + 1]++;
  for (int i = 0; i < nlocal; i++) offsets[i + 1] += offsets[i];
  ids.resize(bonds.size());
  std::vector<int> fill(offsets.begin(), offsets.end() - 1);
  for (const auto &bond : bonds) ids[fill[bond.first]++] = bond.second;
}

// After an update: a family reaches as far as the largest stretch since the start times re,
// and before the next update the stretch can grow by about the update threshold. When that
// comes near the reach, the reach (and the ghost cutoff) grows at the next step, with room to
// spare, up to four times break * re, beyond which bonds break at the reach as in a total-
// Lagrangian run (collective).
void MPSReferenceUpdate::grow_reach_with_stretch()
{
  double stretch = 0.0, all = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!families->empty(i)) stretch = MAX(stretch, mps::largest_stretch(ref->fref[i]));
  }
  MPI_Allreduce(&stretch, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  const double now = families->reach(), ceiling = 4.0 * cfg.break_factor * cfg.re_max;
  const double needed = all * cfg.re_max * (1.0 + cfg.threshold);
  if (needed <= now || now >= ceiling) return;
  const double grown = MIN(ceiling, 1.25 * needed);
  ref->grow_reach(grown);
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "pair mps/elastoplastic: the largest stretch since the start is {:.4g}: the "
                   "families' reach grows from {:.4g} to {:.4g} re at the next step (ghost cutoff "
                   "{:.6g})\n",
                   all, now / cfg.re_max, grown / cfg.re_max, grown + neighbor->skin);
}

// Compressed particles now sit closer than l0 in the reference: the log names the nearest
// partners and the step they allow, d_min / (c + v) (the run's step check warns when dt
// exceeds the estimate, which follows the compression through fref), and the particle that sets
// that step (the lowest ID among equals): its nearest partner, the smallest and largest
// principal stretch of its reference from the initial configuration, and its speed.
void MPSReferenceUpdate::log_update()
{
  const int *type = atom->type;
  double local[2] = {INFINITY, INFINITY}, all[2]; // nearest partner / l0, estimate
  std::vector<double> estimate(atom->nlocal, INFINITY);
  for (int i = 0; i < atom->nlocal; i++) {
    const double d = families->nearest_partner(i);
    if (d == INFINITY) continue;
    estimate[i] = estimator->step_scale() * d / estimator->signal_speed(atom->v[i], type[i]);
    local[0] = MIN(local[0], d / cfg.type_spacing[type[i]]);
    local[1] = MIN(local[1], estimate[i]);
  }
  MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_MIN, world);
  tagint offer = 0;
  int setter = -1;
  for (int i = 0; i < atom->nlocal; i++)
    if (estimate[i] == all[1] && (offer == 0 || atom->tag[i] < offer)) {
      offer = atom->tag[i];
      setter = i;
    }
  const MPSLowest lowest = mps_lowest_tag(lmp, offer);
  double what[4] = {0.0, 0.0, 0.0, 0.0}; // nearest / l0, smallest and largest stretch, speed
  if (lowest.tag != 0 && comm->me == lowest.rank) {
    const double *F = ref->fref[setter];
    mps::Mat<3> M;
    for (int k = 0; k < 9; k++) M.a[k / 3][k % 3] = F[k];
    const double c_min = mps::smallest_eigenvalue(mps::right_cauchy_green(M));
    const double *v = atom->v[setter];
    what[0] = families->nearest_partner(setter) / cfg.type_spacing[type[setter]];
    what[1] = std::sqrt(c_min > 0.0 ? c_min : 0.0);
    what[2] = mps::largest_stretch(F);
    what[3] = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  }
  if (lowest.tag != 0) MPI_Bcast(what, 4, MPI_DOUBLE, lowest.rank, world);
  if (comm->me != 0) return;
  std::string mesg = fmt::format("pair mps/elastoplastic: reference update {} at step {}: nearest "
                                 "partners {:.4g} l0 apart, stable dt estimate {:.6g}",
                                 updates, update->ntimestep, all[0], all[1]);
  if (lowest.tag != 0)
    mesg += fmt::format(", set by atom {} (nearest partner {:.4g} l0, principal stretches of its "
                        "reference {:.4g} to {:.4g}, speed {:.4g})",
                        lowest.tag, what[0], what[1], what[2], what[3]);
  utils::logmesg(lmp, mesg + "\n");
}

// At a reference update (defgrad: the material deformation gradients the reference takes), a
// family is rebuilt from the particles within the families' reach now (the ghosts reach no
// further; it grows with the stretch up to four times break * re): along a direction the
// material has stretched by more than reach / l0, even the particle's nearest neighbours of
// the initial lattice lie beyond it, and the new family loses that direction, which can invert
// it (examples/taylor/in.strip, doc/validation.md 6.3). Say so once per run, naming the
// particle that is furthest past it (the lowest atom ID among equals; collective).
void MPSReferenceUpdate::warn_reach(const double *const *defgrad)
{
  if (warned) return;
  double excess = 0.0, stretch = 0.0, reach = 0.0;
  tagint who = 0;
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    if (families->empty(i)) continue;
    const double lambda = mps::largest_stretch(defgrad[i]);
    const double r = families->reach() / cfg.type_spacing[type[i]];
    if (lambda / r > excess || (lambda / r == excess && who > 0 && atom->tag[i] < who)) {
      excess = lambda / r;
      who = atom->tag[i];
      stretch = lambda;
      reach = r;
    }
  }
  double most = 0.0;
  MPI_Allreduce(&excess, &most, 1, MPI_DOUBLE, MPI_MAX, world);
  if (most <= 1.0) return;
  warned = true;
  const auto lowest = mps_lowest_tag(lmp, excess == most ? who : 0);
  double values[2] = {stretch, reach};
  MPI_Bcast(values, 2, MPI_DOUBLE, lowest.rank, world);
  if (comm->me == 0)
    error->warning(FLERR,
                   "Step {}: atom {} is stretched {:.3g} times along one direction since the "
                   "start, beyond the reach of its updated family, {:.3g} l0 (it grows up to four "
                   "times break * re): along it the family has lost even its nearest initial "
                   "neighbours, which can invert particles (raise break; doc/validation.md 6.3)",
                   update->ntimestep, lowest.tag, values[0], values[1]);
}
