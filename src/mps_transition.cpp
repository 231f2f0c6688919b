/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "mps_transition.h"

#include "fix_mps_reference.h"
#include "mps_families.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "memory.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;
using mps::Mat;
using mps::Vec;

namespace {
// A family whose first moment exceeds this fraction of sum_j w |X_ij| is cut by a face: on a
// lattice it is zero inside and 0.2-0.5 at a face.
constexpr double face_moment = 0.05;
// Jacobi sweeps stop when no b moves by more than this fraction of the largest
constexpr double sweep_tolerance = 1e-12;
constexpr int max_sweeps = 100000;
} // namespace

MPSTransition::~MPSTransition()
{
  memory->destroy(b);
  memory->destroy(c);
  memory->destroy(m);
  memory->destroy(beta);
  memory->destroy(flag);
}

void MPSTransition::grow(int n)
{
  if (!on || n <= nmax) return;
  nmax = n;
  memory->destroy(b);
  memory->destroy(c);
  memory->destroy(m);
  memory->destroy(beta);
  memory->destroy(flag);
  memory->create(b, nmax, 3, "pair:transition_b");
  memory->create(c, nmax, 3, "pair:transition_c");
  memory->create(m, nmax, 3, "pair:transition_m");
  memory->create(beta, nmax, 3, "pair:transition_beta");
  memory->create(flag, nmax, "pair:transition_flag");
}

void MPSTransition::forward_flags(std::vector<char> &set)
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int i = 0; i < nlocal; i++) flag[i] = set[i] ? 1.0 : 0.0;
  courier->forward({"transition flags", nullptr, flag, 0, 1});
  for (int i = nlocal; i < nall; i++) set[i] = flag[i] > 0.5;
}

void MPSTransition::spread(const MPSFamilies &fam, std::vector<char> &set,
                           const std::vector<char> *through)
{
  const int nlocal = atom->nlocal;
  const auto view = fam.view();
  std::vector<char> grown(set);
  for (int i = 0; i < nlocal; i++) {
    if (set[i] || (through && !(*through)[i])) continue;
    for (int k = view.begin(i); k < view.end(i); k++)
      if (set[mps::partner_of(view.code(i, k))]) {
        grown[i] = 1;
        break;
      }
  }
  set.swap(grown);
  forward_flags(set);
}

void MPSTransition::build(const MPSFamilies &fam, FixMPSReference *ref, double **shape_inv,
                          const double *type_spacing)
{
  const int nlocal = atom->nlocal;
  const int *type = atom->type;
  // spacings that differ by rounding only (in axisymmetry each type's is the largest section
  // area of its rings) are one spacing
  auto differ = [](double a, double b) { return std::fabs(a - b) > 1e-6 * std::max(a, b); };
  // with one spacing for all types (the same on every rank) no family can mix: nothing to do
  double lo = INFINITY, hi = 0.0;
  for (int t = 1; t <= atom->ntypes; t++)
    if (type_spacing[t] > 0.0) {
      lo = std::min(lo, type_spacing[t]);
      hi = std::max(hi, type_spacing[t]);
    }
  const bool several = hi > 0.0 && differ(lo, hi);
  int mixed_here = 0;
  std::vector<char> mixed(nlocal + atom->nghost, 0);
  const auto view = fam.view();
  for (int i = 0; i < nlocal && several; i++)
    for (int k = view.begin(i); k < view.end(i); k++)
      if (differ(type_spacing[type[mps::partner_of(view.code(i, k))]], type_spacing[type[i]])) {
        mixed[i] = 1;
        mixed_here = 1;
        break;
      }
  int any = 0;
  MPI_Allreduce(&mixed_here, &any, 1, MPI_INT, MPI_MAX, world);
  on = any != 0;
  if (!on) {
    constrained.clear();
    near.clear();
    return;
  }
  if (fam.axis())
    error->all(FLERR, "pair_style mps/elastoplastic: a body whose particle spacing changes "
                      "(types of different spacings in one body) is not available in "
                      "axisymmetry");
  grow(atom->nmax);
  ref->enable_transition();
  fam.with_positions([&](auto pos) {
    if (domain->dimension == 2)
      solve<2>(fam, pos, ref, shape_inv, type_spacing, mixed);
    else
      solve<3>(fam, pos, ref, shape_inv, type_spacing, mixed);
  });
}

template <int D, class Pos>
void MPSTransition::solve(const MPSFamilies &fam, const Pos &pos, FixMPSReference *ref,
                          double **shape_inv, const double *type_spacing, std::vector<char> &mixed)
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const int *type = atom->type;
  const double *volume = fam.volume();
  double **stored = ref->transition;
  const auto view = fam.view();
  auto shape = [&](int j) {
    Mat<D> A;
    for (int a = 0; a < D; a++)
      for (int q = 0; q < D; q++) A.a[a][q] = shape_inv[j][3 * a + q];
    return A;
  };

  // the moments of every family, and whether its b must be solved for
  std::vector<mps::TransitionMoments<D>> mom(nlocal);
  int unsolved = 0;
  for (int i = 0; i < nlocal; i++) {
    for (int a = 0; a < 3; a++) m[i][a] = c[i][a] = 0.0;
    if (fam.empty(i)) continue;
    mom[i] = mps::transition_moments<D>(view, pos, i, shape(i));
    for (int a = 0; a < D; a++) {
      m[i][a] = mom[i].m.v[a];
      c[i][a] = mom[i].c.v[a];
    }
    if (std::isnan(stored[i][0])) unsolved = 1;
  }
  courier->forward({"transition moments", c, nullptr, 0, 3});
  int any_unsolved = 0;
  MPI_Allreduce(&unsolved, &any_unsolved, 1, MPI_INT, MPI_MAX, world);

  for (int i = 0; i < nall; i++) b[i][0] = b[i][1] = b[i][2] = 0.0;
  if (any_unsolved) {
    // the band: within `hops` family steps of a mixed family; without the families cut by a face
    // (and the mixed ones within two steps of them), where the residual is the face's traction
    forward_flags(mixed);
    std::vector<char> band(mixed);
    for (int h = 0; h < hops; h++) spread(fam, band, nullptr);
    std::vector<char> face(nall, 0);
    for (int i = 0; i < nlocal; i++) {
      double m2 = 0.0;
      for (int a = 0; a < D; a++) m2 += mom[i].m.v[a] * mom[i].m.v[a];
      face[i] = !mixed[i] && !fam.empty(i) && std::sqrt(m2) > face_moment * mom[i].sum_wr;
    }
    forward_flags(face);
    for (int h = 0; h < 2; h++) spread(fam, face, &mixed);
    std::vector<char> solve_here(nlocal, 0);
    for (int i = 0; i < nlocal; i++)
      solve_here[i] = band[i] && !face[i] && !fam.empty(i) && mom[i].sigma > 1e-6 * mom[i].sum_w;

    courier->forward({"inverse shape tensors", shape_inv, nullptr, 0, D == 2 ? 5 : 9});
    std::vector<Vec<D>> r0(nlocal);
    double before = 0.0;
    for (int i = 0; i < nlocal; i++) {
      if (!solve_here[i]) continue;
      r0[i] = mps::uniform_stress_residual<D>(view, pos, i, volume, shape);
      double r2 = 0.0;
      for (int a = 0; a < D; a++) r2 += r0[i].v[a] * r0[i].v[a];
      before = std::max(before, std::sqrt(r2) * type_spacing[type[i]] / volume[i]);
    }

    // Jacobi sweeps: b_i = (sum_j w V_j (1 + X_ij . c_j) b_j - r_i) / (V_i sigma_i)
    std::vector<Vec<D>> next(nlocal);
    int sweeps = 0;
    double change[2] = {INFINITY, 0.0}, after = 0.0;
    for (; sweeps < max_sweeps; sweeps++) {
      double local[2] = {0.0, 0.0}; // largest change, largest |b|
      for (int i = 0; i < nlocal; i++) {
        if (!solve_here[i]) continue;
        const Vec<D> s = mps::transition_coupling<D>(view, pos, i, volume, c, b);
        for (int a = 0; a < D; a++) {
          next[i].v[a] = (s.v[a] - r0[i].v[a]) / (volume[i] * mom[i].sigma);
          local[0] = std::max(local[0], std::fabs(next[i].v[a] - b[i][a]));
          local[1] = std::max(local[1], std::fabs(next[i].v[a]));
        }
      }
      for (int i = 0; i < nlocal; i++)
        if (solve_here[i])
          for (int a = 0; a < D; a++) b[i][a] = next[i].v[a];
      courier->forward({"transition vectors", b, nullptr, 0, 3});
      MPI_Allreduce(local, change, 2, MPI_DOUBLE, MPI_MAX, world);
      if (change[0] <= sweep_tolerance * change[1]) break;
    }
    for (int i = 0; i < nlocal; i++) {
      if (!solve_here[i]) continue;
      const Vec<D> s = mps::transition_coupling<D>(view, pos, i, volume, c, b);
      double r2 = 0.0;
      for (int a = 0; a < D; a++) {
        const double r = r0[i].v[a] + volume[i] * mom[i].sigma * b[i][a] - s.v[a];
        r2 += r * r;
      }
      after = std::max(after, std::sqrt(r2) * type_spacing[type[i]] / volume[i]);
    }
    double worst[2] = {before, after}, all[2];
    MPI_Allreduce(worst, all, 2, MPI_DOUBLE, MPI_MAX, world);
    bigint count = 0, here = 0;
    for (int i = 0; i < nlocal; i++) here += solve_here[i];
    MPI_Allreduce(&here, &count, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (sweeps == max_sweeps)
      error->warning(FLERR,
                     "pair mps/elastoplastic: the correction where the spacing changes did not "
                     "converge in {} sweeps (largest change {:.3g} of the largest vector)",
                     max_sweeps, change[0] / change[1]);
    if (comm->me == 0 && !reported)
      utils::logmesg(lmp,
                     "pair mps/elastoplastic: the spacing changes inside a body: {} particles "
                     "corrected ({} family steps round the mixed families, faces excepted), {} "
                     "Jacobi sweeps; largest uniform-stress residual there {:.3g} -> {:.3g} "
                     "V/l0\n",
                     count, hops, sweeps + 1, all[0], all[1]);
    reported = true;
    for (int i = 0; i < nlocal; i++)
      for (int a = 0; a < 3; a++) stored[i][a] = a < D && solve_here[i] ? b[i][a] : 0.0;
  } else {
    // (a particle without a family was never solved for: it carries no correction)
    for (int i = 0; i < nlocal; i++)
      for (int a = 0; a < 3; a++) b[i][a] = std::isnan(stored[i][a]) ? 0.0 : stored[i][a];
  }

  // which owned particles carry a correction, and which have one in their family
  std::vector<char> on_b(nall, 0);
  constrained.assign(nlocal, 0);
  for (int i = 0; i < nlocal; i++)
    constrained[i] = on_b[i] = b[i][0] != 0.0 || b[i][1] != 0.0 || b[i][2] != 0.0;
  forward_flags(on_b);
  near.assign(nlocal, 0);
  for (int i = 0; i < nlocal; i++) {
    near[i] = on_b[i];
    for (int k = view.begin(i); k < view.end(i) && !near[i]; k++)
      near[i] = on_b[mps::partner_of(view.code(i, k))];
  }
  for (int i = 0; i < nall; i++) beta[i][0] = beta[i][1] = beta[i][2] = 0.0;
}

double MPSTransition::memory_usage() const
{
  return on ? (double)nmax * 13 * sizeof(double) : 0.0;
}
