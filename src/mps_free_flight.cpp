/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "mps_free_flight.h"

#include "fix_mps_reference.h"
#include "mps_bodies.h"

#include "atom.h"
#include "domain.h"
#include "update.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

namespace {
enum : unsigned char { UNBORN = 0, ASLEEP = 1, AWAKE = 2 };
}

void MPSFreeFlight::init(bool enabled, const MPSBodies *b, FixMPSReference *fixref,
                         const double *type_spacing, bool axisymmetric)
{
  on = enabled;
  axis = axisymmetric;
  bodies = b;
  ref = fixref;
  spacing = type_spacing;
  any_idle = false;
}

void MPSFreeFlight::size_table()
{
  tagint mine = 0, all = 0;
  for (int i = 0; i < atom->nlocal; i++) mine = std::max(mine, bodies->of(i));
  MPI_Allreduce(&mine, &all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  const auto n = static_cast<size_t>(all + 1);
  if (ref->flight_state.size() < n) {
    ref->flight_state.resize(n, UNBORN);
    ref->flight_velocity.resize(3 * n, 0.0);
  }
}

void MPSFreeFlight::born(const std::vector<char> &born)
{
  if (!on) return;
  size_table();
  const size_t n = ref->flight_state.size();
  // per body: min of v and of -v over its newborn atoms (one MIN reduction), and whether any
  std::vector<double> local(6 * n + n, INFINITY), all(7 * n);
  double **v = atom->v;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!born[i]) continue;
    const auto k = static_cast<size_t>(bodies->of(i));
    for (int a = 0; a < 3; a++) {
      local[6 * k + a] = std::min(local[6 * k + a], v[i][a]);
      local[6 * k + 3 + a] = std::min(local[6 * k + 3 + a], -v[i][a]);
    }
    local[6 * n + k] = 0.0;
  }
  MPI_Allreduce(local.data(), all.data(), static_cast<int>(7 * n), MPI_DOUBLE, MPI_MIN, world);
  for (size_t k = 0; k < n; k++) {
    // a body sleeps only from its first birth (by type, atoms created later join a body that
    // may be under way)
    if (all[6 * n + k] != 0.0 || ref->flight_state[k] != UNBORN) continue;
    const double *lo = &all[6 * k], *minus_hi = &all[6 * k + 3];
    // in axisymmetry a rigid motion is a translation along the axis: no radial velocity
    const bool rigid = lo[0] == -minus_hi[0] && lo[1] == -minus_hi[1] && lo[2] == -minus_hi[2] &&
                       !(axis && (lo[0] != 0.0 || minus_hi[0] != 0.0));
    ref->flight_state[k] = rigid ? ASLEEP : AWAKE;
    for (int a = 0; a < 3; a++) ref->flight_velocity[3 * k + a] = lo[a];
  }
}

void MPSFreeFlight::check(const std::vector<int> *contact_offset)
{
  any_idle = false;
  if (!on) return;
  auto &state = ref->flight_state;
  const size_t n = state.size();
  if (std::find(state.begin(), state.end(), ASLEEP) == state.end()) return;
  const int nlocal = atom->nlocal;
  double **v = atom->v;
  std::vector<unsigned char> wake(n, 0), woken(n, 0);
  int mine = 0, any = 0;
  // at a setup, what the deck did since the last run (displace_atoms, set, fix deform)
  if (update->setupflag) mine = moved_between_runs(wake);
  for (int i = 0; i < nlocal; i++) {
    const auto k = static_cast<size_t>(bodies->of(i));
    if (k >= n || state[k] != ASLEEP) continue;
    const double *u = &ref->flight_velocity[3 * k];
    const bool pushed = v[i][0] != u[0] || v[i][1] != u[1] || v[i][2] != u[2];
    const bool near = contact_offset && (*contact_offset)[i + 1] > (*contact_offset)[i];
    if (pushed || near) wake[k] = 1, mine = 1;
  }
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, world);
  if (any) {
    MPI_Allreduce(wake.data(), woken.data(), static_cast<int>(n), MPI_UNSIGNED_CHAR, MPI_MAX,
                  world);
    for (size_t k = 0; k < n; k++)
      if (woken[k]) state[k] = AWAKE;
  }
  idle_flags.assign(nlocal, 0);
  for (int i = 0; i < nlocal; i++) {
    const auto k = static_cast<size_t>(bodies->of(i));
    idle_flags[i] = k < n && state[k] == ASLEEP;
    any_idle = any_idle || idle_flags[i];
  }
}

// Flags the sleeping bodies whose particles are no longer a rigid translation of their
// reference positions: each particle's displacement (wrapped to the nearest image on periodic
// axes, which shifts every particle of a body alike) must match the body's to 1e-9 spacings
// (round-off of the positions, many orders below). With fix deform every body is awake: it
// remaps the positions at every step. Returns whether this rank flagged one.
int MPSFreeFlight::moved_between_runs(std::vector<unsigned char> &wake) const
{
  const auto &state = ref->flight_state;
  const size_t n = state.size();
  int mine = 0;
  if (domain->deform_flag) {
    for (size_t k = 0; k < n; k++)
      if (state[k] == ASLEEP) wake[k] = 1, mine = 1;
    return mine;
  }
  // per body: min of d and of -d over its particles, and the smallest tolerance
  std::vector<double> local(7 * n, INFINITY), all(7 * n);
  double **x = atom->x, **x0 = ref->x0;
  for (int i = 0; i < atom->nlocal; i++) {
    const auto k = static_cast<size_t>(bodies->of(i));
    if (k >= n || state[k] != ASLEEP) continue;
    double d[3];
    for (int a = 0; a < 3; a++) {
      d[a] = x[i][a] - x0[i][a];
      if (domain->periodicity[a]) d[a] -= domain->prd[a] * std::round(d[a] / domain->prd[a]);
      local[7 * k + a] = std::min(local[7 * k + a], d[a]);
      local[7 * k + 3 + a] = std::min(local[7 * k + 3 + a], -d[a]);
    }
    local[7 * k + 6] = std::min(local[7 * k + 6], 1e-9 * spacing[atom->type[i]]);
  }
  MPI_Allreduce(local.data(), all.data(), static_cast<int>(7 * n), MPI_DOUBLE, MPI_MIN, world);
  for (size_t k = 0; k < n; k++) {
    if (state[k] != ASLEEP || !std::isfinite(all[7 * k + 6])) continue;
    for (int a = 0; a < 3; a++)
      if (-all[7 * k + 3 + a] - all[7 * k + a] > all[7 * k + 6]) wake[k] = 1;
    // in axisymmetry a radial displacement is no rigid motion
    if (axis &&
        (std::fabs(all[7 * k]) > all[7 * k + 6] || std::fabs(all[7 * k + 3]) > all[7 * k + 6]))
      wake[k] = 1;
    // every rank flags it alike: the caller reduces the flags once more
    if (wake[k]) mine = 1;
  }
  return mine;
}

bigint MPSFreeFlight::sleeping_bodies() const
{
  if (!on || !ref) return 0;
  return std::count(ref->flight_state.begin(), ref->flight_state.end(), ASLEEP);
}
