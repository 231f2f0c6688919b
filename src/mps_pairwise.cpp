/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "mps_pairwise.h"

#include "fix_mps_plastic.h"
#include "fix_mps_reference.h"
#include "mps_families.h"
#include "mps_step_estimator.h"

#include "kernel/discretisation/family_loops.h"
#include "kernel/discretisation/pairwise.h"
#include "kernel/material/material_point.h"
#include "kernel/discretisation/stable_step.h"

#include "atom.h"
#include "domain.h"
#include "memory.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using mps::Mat;

MPSPairwise::MPSPairwise(LAMMPS *lmp, const MPSModel &m)
    : MPSFormulation(lmp, m), ncoef(m.plastic ? 4 : 2)
{
}

MPSPairwise::~MPSPairwise()
{
  memory->destroy(n0);
  memory->destroy(theta);
  memory->destroy(coef);
}

void MPSPairwise::grow(int n)
{
  if (n <= nmax) return;
  nmax = n;
  memory->destroy(n0);
  memory->destroy(theta);
  memory->destroy(coef);
  memory->create(n0, nmax, "pair:n0");
  memory->create(theta, nmax, "pair:theta");
  memory->create(coef, nmax, ncoef, "pair:coef");
}

// n0_i = sum_j w_ij; every bonded family carries stress
void MPSPairwise::geometry(std::vector<char> &ok)
{
  const auto &fam = *model.families;
  const auto view = fam.view();
  fam.with_positions([&](auto pos) {
    for (int i = 0; i < atom->nlocal; i++) {
      Mat<3> K;
      double sum_wr2;
      mps::family_moments(view, pos, i, K, n0[i], sum_wr2);
      ok[i] = !fam.empty(i);
    }
  });
}

MPSPassReport MPSPairwise::particles(const MPSPass &pass)
{
  MPSPassReport report;
  const bool periodic = model.families->periodic();
  const int dim = domain->dimension;
  mps_dispatch(
      [&](auto e, auto p, auto pl) {
        constexpr bool E = decltype(e)::value, P = decltype(p)::value;
        constexpr bool PL = decltype(pl)::value;
        if (dim == 2)
          report = particle_pass<2, E, P, PL>(pass);
        else
          report = particle_pass<3, E, P, PL>(pass);
      },
      pass.eflag, periodic, model.plastic != nullptr);
  return report;
}

// A particle without bonds carries no stress and exerts no internal force; its plastic state
// stays as it was.
void MPSPairwise::detached_state(int i)
{
  theta[i] = 0.0;
  for (int k = 0; k < ncoef; k++) coef[i][k] = 0.0;
  if (model.plastic) model.plastic->keep_state(i);
}

// Pass 1: the volumetric strain of each owned particle and, with plasticity, its radial
// return; the bonds' plastic extensions (both ends apply the mean of their returns, so the two
// copies of a bond's state stay equal and the pair forces need no per-bond communication);
// the force coefficients, and the energy. Particles in free flight are skipped by every loop: they
// carry no stress and no energy, and their bonds keep their plastic extensions.
template <int D, bool EFLAG, bool PERIODIC, bool PLASTIC>
MPSPassReport MPSPairwise::particle_pass(const MPSPass &pass)
{
  MPSPassReport report;
  const auto &fam = *model.families;
  const auto view = fam.view();
  const auto pos = fam.positions<PERIODIC>();
  const MPSStepEstimator &estimator = *model.estimator;
  const int nlocal = atom->nlocal;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  double **v = atom->v;
  const double *volume = fam.volume();
  const unsigned char *frozen = fam.frozen();
  double **bonds = PLASTIC ? model.ref->pairvalues : nullptr;
  const bool limit_due = pass.limit_due;
  auto law_of = [&](int i) -> const mps::MaterialLaw & {
    return (*model.laws)[model.type_material[type[i]]];
  };

  // a held particle's bond plastic extensions still move at fixed positions (each bond takes
  // the mean of its two ends' returns, so they settle over several steps) and feed its held
  // neighbours that moving ones read: with plasticity every stress is computed
  const bool reuse = pass.reuse && !EFLAG && !PLASTIC;
  auto skipped = [&](int i) { return fam.empty(i) || pass.idle_particle(i); };
  mps::StableStep<D> limit;
  start_steps(pass, nlocal);
  auto offer = [&](int i) {
    const double scale = estimator.scale(type[i]), speed = estimator.signal_speed(v[i], type[i]);
    limit.offer_stretch(scale, speed, 1.0, tag[i]);
    record_step(i, scale, speed, 1.0);
  };
  for (int i = 0; i < nlocal; i++) {
    if (reuse && frozen[i] == 2) continue;
    if (skipped(i)) {
      detached_state(i);
      // a body in free flight is stress free, but its speed still bounds the step
      if (!fam.empty(i) && limit_due) offer(i);
      continue;
    }
    theta[i] = mps::pairwise_dilatation<D>(view, pos, i, n0[i]);
    // the pair forces are linear in the bond strains: compression does not stiffen them
    if (limit_due) offer(i);
    if (!(theta[i] > -1.0) && (report.bad == 0 || tag[i] < report.bad)) {
      // crushed (a mean bond shortening of 1/d), or NaN: the motion is no longer resolved
      report.bad = tag[i];
      report.message = fmt::format("Step {}: atom {} is crushed (volumetric strain {:.6g} <= -1): "
                                   "the time step is too large (see the stable dt estimate in "
                                   "the log)",
                                   update->ntimestep, tag[i], theta[i]);
    }
    const auto &law = law_of(i);
    if constexpr (PLASTIC) {
      const double *pv = bonds[i];
      double sum_wee = 0.0;
      for (int c = view.begin(i); c < view.end(i); c++) {
        double r0, r, w, dx[D];
        const double eps = mps::bond_strain<D>(view, pos, i, c, r0, r, w, dx);
        const double ee = eps - theta[i] / D -
                          mps::bond::slot(pv, c - view.begin(i))[mps::bond::committed_extension];
        sum_wee += w * ee * ee;
      }
      const auto r = mps::particle_return(law, sum_wee, n0[i], D, model.plastic->state[i],
                                          model.plastic->trial[i], update->dt, volume[i]);
      coef[i][plastic_theta] = theta[i];
      coef[i][plastic_delta] = r.delta;
    } else {
      const auto p = mps::pairwise_coefficients(theta[i], n0[i], volume[i], law.bulk_pairwise,
                                                law.elastic.mu, D, 0.0);
      coef[i][c_vol] = p.c_vol;
      coef[i][c_dev] = p.c_dev;
    }
  }
  report.dt = limit.dt;
  report.stretch = limit.stretch;
  report.limit_tag = static_cast<tagint>(limit.id);

  if constexpr (PLASTIC) {
    model.courier->forward({"pairwise plastic return", coef, nullptr, plastic_theta, 2});
    for (int i = 0; i < nlocal; i++) {
      if (skipped(i)) continue;
      const auto &law = law_of(i);
      double *pv = bonds[i];
      const double th_i = coef[i][plastic_theta], dl_i = coef[i][plastic_delta];
      double sum_wee = 0.0, sum_we2 = 0.0;
      for (int c = view.begin(i); c < view.end(i); c++) {
        const int j = view.code(i, c);
        double r0, r, w, dx[D];
        const double eps = mps::bond_strain<D>(view, pos, i, c, r0, r, w, dx);
        double *p = mps::bond::slot(pv, c - view.begin(i));
        const double p0 = p[mps::bond::committed_extension];
        const double pn =
            p0 + 0.5 * (dl_i * (eps - th_i / D - p0) +
                        coef[j][plastic_delta] * (eps - coef[j][plastic_theta] / D - p0));
        p[mps::bond::trial_extension] = pn;
        const double ee = eps - th_i / D - pn;
        sum_wee += w * ee;
        if constexpr (EFLAG) sum_we2 += w * ee * ee;
      }
      const auto pc = mps::pairwise_coefficients(th_i, n0[i], volume[i], law.bulk_pairwise,
                                                 law.elastic.mu, D, sum_wee);
      coef[i][c_vol] = pc.c_vol;
      coef[i][c_dev] = pc.c_dev;
      if constexpr (EFLAG)
        pass.tally.particle_energy(i, volume[i] *
                                          (0.5 * law.bulk_pairwise * th_i * th_i +
                                           0.5 * law.elastic.mu * (D + 2) * D / n0[i] * sum_we2));
    }
  } else if constexpr (EFLAG) {
    for (int i = 0; i < nlocal; i++) {
      if (skipped(i)) continue; // no bond (n0 = 0) or free flight: no energy
      const auto &law = law_of(i);
      double sum_we2 = 0.0;
      for (int c = view.begin(i); c < view.end(i); c++) {
        double r0, r, w, dx[D];
        const double eps = mps::bond_strain<D>(view, pos, i, c, r0, r, w, dx);
        sum_we2 += w * eps * eps;
      }
      pass.tally.particle_energy(i,
                                 mps::pairwise_energy(theta[i], n0[i], volume[i], law.bulk_pairwise,
                                                      law.elastic.mu, D, sum_we2));
    }
  }
  return report;
}

void MPSPairwise::forces(const MPSPass &pass)
{
  model.courier->forward({"pairwise force coefficients", coef, nullptr, c_vol, 2});
  const bool periodic = model.families->periodic();
  const int dim = domain->dimension;
  mps_dispatch(
      [&](auto v, auto p, auto pl) {
        constexpr bool V = decltype(v)::value, P = decltype(p)::value;
        constexpr bool PL = decltype(pl)::value;
        if (dim == 2)
          force_pass<2, V, P, PL>(pass);
        else
          force_pass<3, V, P, PL>(pass);
      },
      pass.vflag, periodic, model.plastic != nullptr);
}

// Pass 2: central pair forces on the owned particles (not on those of the fixed group, nor in
// free flight)
template <int D, bool VFLAG, bool PERIODIC, bool PLASTIC>
void MPSPairwise::force_pass(const MPSPass &pass)
{
  const auto &fam = *model.families;
  const unsigned char *frozen = fam.frozen();
  double **bonds = PLASTIC ? model.ref->pairvalues : nullptr;
  mps::pairwise_forces<D, VFLAG>(
      atom->nlocal, fam.view(), fam.positions<PERIODIC>(), theta, coef,
      [&](int i, int k) {
        return PLASTIC ? mps::bond::slot(bonds[i], k)[mps::bond::trial_extension] : 0.0;
      },
      atom->f, [&](int i) { return (pass.skip_fixed && frozen[i]) || pass.idle_particle(i); },
      [&](int i, const double *dx, const double *fij) { pass.tally.pair_virial<D>(i, dx, fij); });
}

template <int D> void MPSPairwise::least_squares_gradient(int i, double *F) const
{
  const auto view = model.families->view();
  model.families->with_positions([&](auto pos) {
    Mat<D> K = Mat<D>::zero(), A;
    for (int c = view.begin(i); c < view.end(i); c++) {
      double X[D];
      pos.template reference<D>(i, view.code(i, c), X);
      mps::accumulate_outer<D>(K, view.w[c], X, X);
    }
    double unused;
    const Mat<D> G = mps::tensor_gather<D, false>(view, pos, i, unused);
    // (a degenerate family already stopped the run at the cache refresh)
    const Mat<3> F3 = mps::embed(mps::invert(K, A) ? Mat<D>(G * A) : Mat<D>::identity(), 1.0);
    memcpy(F, &F3.a[0][0], 9 * sizeof(double));
  });
}

// sigma_i = 1/(2 J V_i) sum_j x_ij (x) f_ij: each pair force counted half at each end, so the
// particle stresses sum to the virial of the body.
template <int D> void MPSPairwise::virial_stress(int i, double *sigma) const
{
  const auto &fam = *model.families;
  const auto view = fam.view();
  const auto pos = fam.positions<false>(); // current pair vectors only
  const double *pv = model.plastic ? model.ref->pairvalues[i] : nullptr;
  const mps::PairwiseParticle pi{theta[i], coef[i][c_vol], coef[i][c_dev]};
  double s3[9] = {};
  for (int c = view.begin(i); c < view.end(i); c++) {
    const int j = view.code(i, c);
    double r0, r, w, dx[D];
    const double eps = mps::bond_strain<D>(view, pos, i, c, r0, r, w, dx);
    const double pe = pv ? mps::bond::slot(pv, c - view.begin(i))[mps::bond::trial_extension] : 0.0;
    const mps::PairwiseParticle pj{0.0, coef[j][c_vol], coef[j][c_dev]};
    const double s = mps::pairwise_pair_tension(pi, pj, w, eps - pe) / (r0 * r);
    for (int a = 0; a < D; a++)
      for (int b = 0; b < D; b++) s3[3 * a + b] += 0.5 * dx[a] * s * dx[b];
  }
  Mat<3> F;
  least_squares_gradient<D>(i, &F.a[0][0]);
  const double J = mps::determinant(F);
  for (int k = 0; k < 9; k++) sigma[k] = s3[k] / (J * fam.volume()[i]);
}

void MPSPairwise::deformation_gradient(int i, double *F) const
{
  if (domain->dimension == 2)
    least_squares_gradient<2>(i, F);
  else
    least_squares_gradient<3>(i, F);
}

void MPSPairwise::cauchy_stress(int i, double *sigma) const
{
  if (domain->dimension == 2)
    virial_stress<2>(i, sigma);
  else
    virial_stress<3>(i, sigma);
}

double MPSPairwise::memory_usage() const
{
  // per atom: the coefficients, n0, theta
  return (double)nmax * (ncoef + 2) * sizeof(double);
}
