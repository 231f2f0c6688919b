/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "mps_tensor.h"

#include "fix_mps_plastic.h"
#include "fix_mps_reference.h"
#include "mps_families.h"
#include "mps_step_estimator.h"

#include "kernel/discretisation/family_loops.h"
#include "kernel/material/hyperelastic.h"
#include "kernel/material/kinematics.h"
#include "kernel/material/material_point.h"
#include "kernel/discretisation/stable_step.h"
#include "kernel/discretisation/tensor.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using mps::Mat;

MPSTensor::MPSTensor(LAMMPS *lmp, const MPSModel &m)
    : MPSFormulation(lmp, m),
      ncoef(domain->dimension * domain->dimension + 1 + (m.families->axis() ? 4 : 0)),
      transition(lmp, m.courier)
{
}

MPSTensor::~MPSTensor()
{
  memory->destroy(shape_inv);
  memory->destroy(hg_stiffness);
  memory->destroy(family_stiffness);
  memory->destroy(defgrad);
  memory->destroy(kirchhoff);
  memory->destroy(coef);
  memory->destroy(hoop);
}

void MPSTensor::grow(int n)
{
  if (n <= nmax) return;
  nmax = n;
  memory->destroy(shape_inv);
  memory->destroy(hg_stiffness);
  memory->destroy(family_stiffness);
  memory->destroy(defgrad);
  memory->destroy(kirchhoff);
  memory->destroy(coef);
  memory->destroy(hoop);
  memory->create(shape_inv, nmax, 9, "pair:shape_inv");
  if (model.families->axis()) memory->create(hoop, nmax, "pair:hoop");
  memory->create(hg_stiffness, nmax, "pair:hg_stiffness");
  memory->create(family_stiffness, nmax, "pair:family_stiffness");
  if (model.keep_fields) {
    memory->create(defgrad, nmax, 9, "pair:defgrad");
    memory->create(kirchhoff, nmax, 9, "pair:kirchhoff");
  }
  memory->create(coef, nmax, ncoef, "pair:coef");
  transition.grow(nmax);
}

// A_i = K_i^-1 (in plane in 2D) and k_i = alpha mu V_i / sum_j w_ij |X_ij|^2
void MPSTensor::geometry(std::vector<char> &ok)
{
  const auto &fam = *model.families;
  const auto view = fam.view();
  const int *type = atom->type;
  const int dim = domain->dimension;
  fam.with_positions([&](auto pos) {
    for (int i = 0; i < atom->nlocal; i++) {
      Mat<3> K;
      double sum_w, sum_wr2;
      mps::family_moments(view, pos, i, K, sum_w, sum_wr2);
      const double mu = (*model.laws)[model.type_material[type[i]]].elastic.mu;
      hg_stiffness[i] =
          sum_wr2 > 0.0 ? model.settings.hourglass * mu * fam.volume()[i] / sum_wr2 : 0.0;
      family_stiffness[i] = 0.0;
      if (fam.empty(i)) continue;
      Mat<3> A3 = Mat<3>::zero();
      bool invertible;
      if (dim == 2) {
        Mat<2> A;
        invertible = mps::invert(mps::in_plane(K), A);
        if (invertible) A3 = mps::embed(A, 0.0);
      } else {
        invertible = mps::invert(K, A3);
      }
      memcpy(shape_inv[i], &A3.a[0][0], 9 * sizeof(double));
      ok[i] = invertible;
      const double l0 = model.estimator->spacing_of(type[i]);
      if (invertible)
        family_stiffness[i] = dim == 2 ? mps::family_stiffness<2>(view, pos, i, A3, l0)
                                       : mps::family_stiffness<3>(view, pos, i, A3, l0);
      // the family as first built (the lattice the step was measured on) sets the index its
      // later references are measured against
      double *q0 = model.ref->family_q0;
      if (q0 && q0[i] < 0.0) q0[i] = family_stiffness[i];
    }
  });
  std::vector<double> spacing(atom->ntypes + 1, 0.0);
  for (int t = 1; t <= atom->ntypes; t++) spacing[t] = model.estimator->spacing_of(t);
  transition.build(fam, model.ref, shape_inv, spacing.data());
}

MPSPassReport MPSTensor::particles(const MPSPass &pass)
{
  MPSPassReport report;
  const bool periodic = model.families->periodic();
  mps::KinematicsTable::with_id(model.settings.kin, [&](auto kinematics) {
    using Kin = typename decltype(kinematics)::type;
    mps_dispatch(
        [&](auto e, auto p, auto pl) {
          constexpr bool E = decltype(e)::value, P = decltype(p)::value;
          // fix mps/plastic refuses a kinematics without J2 plasticity
          constexpr bool PL = decltype(pl)::value && Kin::plasticity;
          report = particle_pass<Kin, E, P, PL>(pass);
        },
        pass.eflag, periodic, model.plastic != nullptr);
  });
  return report;
}

// A particle without bonds carries no stress and exerts no internal force; its plastic state
// stays as it was.
void MPSTensor::detached_state(int i)
{
  for (int k = 0; k < ncoef; k++) coef[i][k] = 0.0;
  if (hoop) hoop[i] = 0.0;
  transition.clear_stress(i);
  if (defgrad)
    for (int k = 0; k < 9; k++) {
      defgrad[i][k] = (k % 4 == 0) ? 1.0 : 0.0;
      kirchhoff[i][k] = 0.0;
    }
  if (model.plastic) model.plastic->keep_state(i);
}

// whether the material deformation gradient F has inverted, or a principal stretch below s
template <int D> bool MPSTensor::crushed(const Mat<D> &F, double s)
{
  if (mps::determinant(F) <= 0.0) return true;
  const Mat<D> C = mps::right_cauchy_green(F);
  if (mps::smallest_eigenvalue_bound(C) >= s * s) return false;
  return mps::smallest_eigenvalue(C) < s * s;
}

Mat<3> MPSTensor::material_gradient(int i, const Mat<3> &F, double &max_distortion2) const
{
  double **fref = model.ref->fref;
  if (!fref) return F;
  Mat<3> R;
  memcpy(&R.a[0][0], fref[i], 9 * sizeof(double));
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) {
      const double d = F.a[a][b] - (a == b ? 1.0 : 0.0);
      max_distortion2 = MAX(max_distortion2, d * d);
    }
  return F * R;
}

// The lowest atom of the pass that is inverted, with the det of its material deformation
// gradient F fref for the message.
template <int D> void MPSTensor::report_inverted(int i, const Mat<D> &F, MPSPassReport &r) const
{
  const tagint tag = atom->tag[i];
  if (r.bad != 0 && tag >= r.bad) return;
  double **fref = model.ref->fref;
  double j = mps::determinant(F);
  if (fref) {
    Mat<3> R;
    memcpy(&R.a[0][0], fref[i], 9 * sizeof(double));
    j *= mps::determinant(R);
  }
  r.bad = tag;
  r.message = fmt::format("Step {}: atom {} is inverted (det F = {:.6g} <= 0): the time step is "
                          "too large or the particle was crushed{}",
                          update->ntimestep, tag, j,
                          fref ? ", or its updated family has lost a direction (see the warnings "
                                 "about stretched particles)"
                               : "");
}

// Pass 1: deformation gradient, stress and force coefficients of the owned particles. With an
// updated reference, F is the gradient from the current reference and fref that of the
// reference from the initial configuration: the material sees F fref, the forces are those of
// the current reference (P = tau F^-T over the initial volume, as V_ref P_ref = V0 tau F^-T).
template <class Kin, bool EFLAG, bool PERIODIC, bool PLASTIC>
MPSPassReport MPSTensor::particle_pass(const MPSPass &pass)
{
  constexpr int D = Kin::space_dimension;
  MPSPassReport report;
  const auto &fam = *model.families;
  const auto view = fam.view();
  constexpr bool AXIS = Kin::axisymmetric;
  const auto pos = fam.positions<PERIODIC, AXIS>();
  const MPSStepEstimator &estimator = *model.estimator;
  const int nlocal = atom->nlocal;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  double **v = atom->v;
  double **state = PLASTIC ? model.plastic->state : nullptr;
  double **trial = PLASTIC ? model.plastic->trial : nullptr;
  const double *last_increment = PLASTIC ? model.plastic->last_increment : nullptr;
  const double *volume = fam.volume();
  const unsigned char *frozen = fam.frozen();
  const double dt = update->dt;
  const bool reuse = pass.reuse && !EFLAG;
  const double erode = model.settings.erode;
  if (erode > 0.0) eroded.assign(nlocal, 0);
  [[maybe_unused]] double **x = atom->x, **x0 = model.ref->x0;
  mps::StableStep<D> limit;
  start_steps(pass, nlocal);
  for (int i = 0; i < nlocal; i++) {
    if (reuse && frozen[i] == 2) continue;
    if (fam.empty(i) || pass.idle_particle(i)) {
      detached_state(i);
      // a body in free flight is stress free, but its speed still bounds the step
      if (!fam.empty(i) && pass.limit_due) {
        const double scale = estimator.scale(type[i]),
                     speed = estimator.signal_speed(v[i], type[i]);
        limit.offer_stretch(scale, speed, 1.0, tag[i]);
        record_step(i, scale, speed, 1.0);
      }
      continue;
    }
    const int itype = type[i];
    double sum_wx2;
    const Mat<D> G = mps::tensor_gather<D, EFLAG>(view, pos, i, sum_wx2);
    const Mat<D> A = inverse_shape<D>(i);
    // F_LS: the least-squares gradient (the hourglass penalty's); Fc: what the material sees,
    // corrected where the spacing changes
    const Mat<D> F = G * A;
    const Mat<D> Fc =
        !AXIS && transition.corrected(i) ? transition.gradient<D>(view, pos, i, F) : F;

    const auto &law = (*model.laws)[model.type_material[itype]];
    Mat<D> P, Fs = Fc; // Fs: the in-plane material deformation gradient, for the step limit
    double W = 0.0, hoop_stretch = 1.0;
    bool ok;
    if constexpr (Kin::law_dimension == 2) {
      // a 2D law (plane stress): elastic only
      Mat<2> tau, P2;
      ok = mps::neo_hookean<2>(Fc, law.elastic.bulk, law.elastic.mu, tau, W) &&
           mps::first_piola<2>(Fc, tau, P2);
      if (ok) {
        const Mat<3> t3 = mps::embed(tau, 0.0), P3 = mps::embed(P2, 0.0);
        if (kirchhoff) memcpy(kirchhoff[i], &t3.a[0][0], 9 * sizeof(double));
        for (int a = 0; a < D; a++)
          for (int b = 0; b < D; b++) P.a[a][b] = P3.a[a][b];
      }
    } else {
      // the stretch normal to the plane: none in plane strain, the hoop stretch r / R of a ring
      const Mat<3> F3 = mps::embed(Fc, AXIS ? x[i][0] / x0[i][0] : 1.0);
      const Mat<3> Fm = material_gradient(i, F3, report.max_distortion2);
      if constexpr (D == 2)
        Fs = mps::in_plane(Fm);
      else
        Fs = Fm;
      // erosion: a particle crushed below the smallest stretch (or inverted) is detached by the
      // caller, which repeats the pass; it carries no stress meanwhile
      if (erode > 0.0 && (AXIS ? crushed(Fm, erode) : crushed(Fs, erode))) {
        eroded[i] = 1;
        report.eroded++;
        detached_state(i);
        continue;
      }
      const auto mp = mps::material_point<PLASTIC>(law, Fm, PLASTIC ? state[i] : nullptr,
                                                   PLASTIC ? trial[i] : nullptr, dt, volume[i],
                                                   PLASTIC ? last_increment[i] : 0.0);
      W = mp.W;
      // plane strain: F and tau are block diagonal, so the in-plane block of P = tau F^-T
      // needs only the in-plane blocks
      Mat<3> P3;
      Mat<2> P2;
      ok = mp.ok && (D == 2 ? mps::first_piola<2>(mps::in_plane(F3), mps::in_plane(mp.tau), P2)
                            : mps::first_piola<3>(F3, mp.tau, P3));
      if (ok) {
        if (defgrad) {
          memcpy(kirchhoff[i], &mp.tau.a[0][0], 9 * sizeof(double));
          memcpy(defgrad[i], &Fm.a[0][0], 9 * sizeof(double));
        }
        for (int a = 0; a < D; a++)
          for (int b = 0; b < D; b++) P.a[a][b] = D == 2 ? P2.a[a][b] : P3.a[a][b];
        // the ring's hoop stress pulls it towards the axis: -V0 tau_tt / r (doc/theory.md)
        if constexpr (AXIS) {
          hoop[i] = mps::hoop_force(volume[i], mp.tau.a[2][2], x[i][0]);
          hoop_stretch = Fm.a[2][2];
        }
      }
    }
    if (!ok) {
      report_inverted(i, Fc, report);
      continue;
    }

    if (pass.limit_due) {
      const double scale = estimator.scale(itype), speed = estimator.signal_speed(v[i], itype);
      if constexpr (AXIS) {
        const double s = mps::smallest_stretch(Fs, hoop_stretch);
        limit.offer_stretch(scale, speed, s, tag[i]);
        record_step(i, scale, speed, s);
      } else {
        limit.offer(scale, speed, Fs, tag[i]);
        if (model.keep_steps)
          record_step(
              i, scale, speed,
              std::sqrt(std::max(0.0, mps::smallest_eigenvalue(mps::right_cauchy_green(Fs)))));
      }
      // a reference family stiffer than both the particle's family as first built and the
      // stiffest family the step factor was measured on (squeezed, or a few partners nearly on
      // a line after updates): the ratio of the stiffness indices stands for the reference's
      // compression, F's stretch for the deformation since
      const double *q0 = model.ref->family_q0;
      const double q_ok = q0 ? std::max(q0[i], estimator.family_reference()) : 0.0;
      if (q_ok > 0.0 && family_stiffness[i] > q_ok) {
        const double s =
            std::sqrt(q_ok / family_stiffness[i] *
                      std::max(0.0, mps::smallest_eigenvalue(mps::right_cauchy_green(F))));
        limit.offer_stretch(scale, speed, s, tag[i]);
        record_step(i, scale, speed, s);
      }
    }

    const auto c = mps::tensor_coefficients<D>(F, P, A, volume[i], hg_stiffness[i]);
    mps::store_tensor_coefficients<D>(c, coef[i]);
    if (transition.corrected(i)) transition.set_stress<D>(i, P, volume[i]);
    // the mirror images of this particle need its hourglass part apart (load_mirror_coefficients)
    if constexpr (AXIS)
      for (int k = 0; k < D * D; k++) coef[i][D * D + 1 + k] = hg_stiffness[i] * F.a[k / D][k % D];
    if (Kin::law_dimension == 2 && defgrad) {
      const Mat<3> F3 = mps::embed(Fc, 1.0);
      memcpy(defgrad[i], &F3.a[0][0], 9 * sizeof(double));
    }

    if constexpr (EFLAG)
      pass.tally.particle_energy(i, volume[i] * W + hourglass_energy(i, A, F, sum_wx2));
  }
  report.dt = limit.dt;
  report.stretch = limit.stretch;
  report.limit_tag = static_cast<tagint>(limit.id);
  return report;
}

void MPSTensor::forces(const MPSPass &pass)
{
  model.courier->forward({"tensor force coefficients", coef, nullptr, 0, ncoef});
  const bool periodic = model.families->periodic();
  const int dim = domain->dimension;
  mps_dispatch(
      [&](auto v, auto p, auto a) {
        constexpr bool V = decltype(v)::value, P = decltype(p)::value;
        constexpr bool A = decltype(a)::value;
        if (dim == 2)
          force_pass<2, V, P, A>(pass);
        else if constexpr (!A)
          force_pass<3, V, P, false>(pass);
      },
      pass.vflag, periodic, model.families->axis());
}

// Pass 2: forces on the owned particles (not on those of the fixed group, nor in free flight);
// in axisymmetry also each ring's hoop force
template <int D, bool VFLAG, bool PERIODIC, bool AXIS>
void MPSTensor::force_pass(const MPSPass &pass)
{
  const auto &fam = *model.families;
  const unsigned char *frozen = fam.frozen();
  auto skipped = [&](int i) { return (pass.skip_fixed && frozen[i]) || pass.idle_particle(i); };
  mps::tensor_forces<D, VFLAG>(
      atom->nlocal, fam.view(), fam.positions<PERIODIC, AXIS>(), coef, atom->f, skipped,
      [&](int i, const double *dx, const double *fij) { pass.tally.pair_virial<D>(i, dx, fij); });
  if constexpr (AXIS) {
    double **f = atom->f;
    for (int i = 0; i < atom->nlocal; i++)
      if (!skipped(i) && !fam.empty(i)) f[i][0] += hoop[i];
  } else if (transition.active()) {
    transition.forces<D, VFLAG>(fam.view(), fam.positions<PERIODIC, AXIS>(), atom->f, skipped,
                                pass.tally);
  }
}

// At a reference update: each particle's hourglass energy k_i/2 sum_j w |x_ij - F_i X_ij|^2 over
// the families about to be replaced (the new reference is the current configuration, where it
// is zero), given to fix mps/plastic as dissipated work and heat. Without it the energy left
// the run at every update (the plane-strain Taylor strip: 5 % of the impact energy in 14
// updates; doc/validation.md).
mps::ExactSum MPSTensor::release_reference_energy()
{
  mps::ExactSum sum;
  const bool periodic = model.families->periodic();
  const int dim = domain->dimension;
  mps_dispatch(
      [&](auto p, auto a) {
        constexpr bool P = decltype(p)::value, A = decltype(a)::value;
        if (dim == 2)
          sum = release_pass<2, P, A>();
        else if constexpr (!A)
          sum = release_pass<3, P, false>();
      },
      periodic, model.families->axis());
  return sum;
}

template <int D, bool PERIODIC, bool AXIS> mps::ExactSum MPSTensor::release_pass()
{
  mps::ExactSum sum;
  const auto &fam = *model.families;
  const auto view = fam.view();
  const auto pos = fam.positions<PERIODIC, AXIS>();
  const double *volume = fam.volume();
  for (int i = 0; i < atom->nlocal; i++) {
    if (fam.empty(i) || hg_stiffness[i] == 0.0) continue;
    double sum_wx2;
    const Mat<D> G = mps::tensor_gather<D, true>(view, pos, i, sum_wx2);
    const Mat<D> A = inverse_shape<D>(i);
    const double e = hourglass_energy(i, A, G * A, sum_wx2);
    if (e <= 0.0) continue;
    sum += e;
    if (model.plastic)
      model.plastic->absorb_work(i, e, (*model.laws)[model.type_material[atom->type[i]]],
                                 volume[i]);
  }
  return sum;
}

double MPSTensor::largest_family_stiffness() const
{
  double q = 0.0;
  for (int i = 0; i < atom->nlocal; i++) q = std::max(q, family_stiffness[i]);
  return q;
}

template <int D> mps::Mat<D> MPSTensor::inverse_shape(int i) const
{
  Mat<D> A;
  for (int a = 0; a < D; a++)
    for (int b = 0; b < D; b++) A.a[a][b] = shape_inv[i][3 * a + b];
  return A;
}

// particle i's hourglass energy at F = G A (sum_wx2: its sum of w |x_ij|^2)
template <int D>
double MPSTensor::hourglass_energy(int i, const Mat<D> &A, const Mat<D> &F, double sum_wx2) const
{
  Mat<D> K = Mat<D>::zero();
  mps::invert(A, K);
  return mps::hourglass_energy<D>(F, K, sum_wx2, hg_stiffness[i]);
}

void MPSTensor::deformation_gradient(int i, double *F) const
{
  if (!defgrad)
    error->one(FLERR, "pair mps/elastoplastic: F was not kept (no compute mps/strain at the run's "
                      "setup)");
  memcpy(F, defgrad[i], 9 * sizeof(double));
}

void MPSTensor::cauchy_stress(int i, double *sigma) const
{
  const double *F = defgrad[i];
  const double J = F[0] * (F[4] * F[8] - F[5] * F[7]) - F[1] * (F[3] * F[8] - F[5] * F[6]) +
                   F[2] * (F[3] * F[7] - F[4] * F[6]);
  for (int k = 0; k < 9; k++) sigma[k] = kirchhoff[i][k] / J;
}

double MPSTensor::memory_usage() const
{
  // per atom: the coefficients, A (9), the hourglass stiffness and the family's stiffness index,
  // kept F and tau (18), the hoop force (axisymmetric)
  return (double)nmax * (ncoef + 11 + (defgrad ? 18 : 0) + (hoop ? 1 : 0)) * sizeof(double) +
         transition.memory_usage();
}
