/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "mps_step_estimator.h"

#include "mps_exact_sum.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "modify.h"
#include "update.h"

#include <cstdint>

using namespace LAMMPS_NS;

void MPSStepEstimator::init(std::vector<double> c, const double *type_spacing)
{
  wave_speed = std::move(c);
  spacing = type_spacing;
  local = {INFINITY, 1.0, 0};
  global_dt = INFINITY;
}

std::string MPSStepEstimator::start_run()
{
  double vmax = 0.0, vmax_all = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    const double *v = atom->v[i];
    vmax = MAX(vmax, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
  }
  MPI_Allreduce(&vmax, &vmax_all, 1, MPI_DOUBLE, MPI_MAX, world);
  double dtmin = INFINITY;
  for (int t = 1; t <= atom->ntypes; t++)
    if (spacing[t] > 0.0) dtmin = MIN(dtmin, spacing[t] / (wave_speed[t] + vmax_all));
  const auto dt_fixes = modify->get_fix_by_style("^mps/dt$");
  adaptive = !dt_fixes.empty();
  setup_estimate = dtmin;
  setup_vmax = vmax_all;
  // the estimate costs 2.6 % of the instructions of a step (callgrind, paper's scene): computed
  // every step that fix mps/dt reads it, else every LIMIT_CHECK_EVERY steps for the warning
  limit_every = adaptive ? dt_fixes[0]->nevery : LIMIT_CHECK_EVERY;
  // a time step set to the printed estimate (6 digits) counts as at or above it: runs at the
  // estimate can gain energy (doc/stability.md)
  above_at_start = update->dt > (1.0 - PRINT_PRECISION) * dtmin;
  warned = above_at_start; // no second warning from the run's checks (every rank)
  std::string s = fmt::format("  stable dt estimate {:.6g} with the fastest particle ({:.6g} m/s): "
                              "min over types of l0 / (c + v)\n",
                              dtmin, vmax_all);
  if (adaptive) s += "  the time step is set by fix mps/dt\n";
  return s;
}

void MPSStepEstimator::warn_at_start()
{
  if (comm->me == 0 && above_at_start && !adaptive)
    error->warning(FLERR,
                   "Time step {} exceeds the mps/elastoplastic stable estimate {} (l0 / (c + v) "
                   "with the fastest particle at {} m/s)",
                   update->dt, setup_estimate, setup_vmax);
}

bool MPSStepEstimator::begin_evaluation()
{
  limit_due = !in_measurement && (update->setupflag || update->ntimestep % limit_every == 0);
  return limit_due;
}

// The lowest atom ID among the particles at the global estimate, and its stretch; in tagint
// (64 bits with LAMMPS_BIGBIG), so that no ID is cut to an int.
MPSStepEstimator::Limit MPSStepEstimator::limiting_particle() const
{
  const bool mine = local.dt == global_dt;
  const tagint offer = mine ? local.tag : MAXTAGINT;
  tagint tag = 0;
  MPI_Allreduce(&offer, &tag, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  const double s = mine && local.tag == tag ? local.stretch : INFINITY;
  Limit all = {global_dt, 0.0, tag == MAXTAGINT ? 0 : tag};
  MPI_Allreduce(&s, &all.stretch, 1, MPI_DOUBLE, MPI_MIN, world);
  return all;
}

// Compressed particles need smaller steps than the setup's l0 / (c + v): checked at every
// running estimate until the first warning of the run.
bool MPSStepEstimator::step_exceeded(double local_dt) const
{
  return limit_due && !warned && !adaptive && update->dt > (1.0 - PRINT_PRECISION) * local_dt;
}

void MPSStepEstimator::warn_step()
{
  const auto lim = limiting_particle();
  warned = true;
  if (comm->me == 0)
    error->warning(
        FLERR,
        "Step {}: the time step {:.6g} exceeds the mps/elastoplastic stable estimate {:.6g} "
        "set by atom {} (smallest principal stretch {:.4g}): use fix mps/dt or a "
        "smaller time step",
        update->ntimestep, update->dt, lim.dt, lim.tag, lim.stretch);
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
// iteration on the internal forces at x + eps u (K u = -(f(x + eps u) - f(x)) / eps, so that a
// body measured in a deformed state is measured right; the Rayleigh quotient rises to
// omega_max^2 from below). Free surfaces, corners, jitter and mixed materials put it below the
// lattice value l0 / c (doc/stability.md); step_factor = min(1, its ratio to min l0 / c) scales
// every estimate. Contact is left out (bodies are apart or just touching at setup); held
// particles (keyword fixed) and detached ones do not move.
double MPSStepEstimator::take_family_reference(double local_q)
{
  MPI_Allreduce(&local_q, &family_ref, 1, MPI_DOUBLE, MPI_MAX, world);
  return family_ref;
}

void MPSStepEstimator::measure(const std::function<void()> &evaluate,
                               const std::function<bool(int)> &moving)
{
  const int nlocal = atom->nlocal, dim = domain->dimension;
  double **x = atom->x, **f = atom->f;
  const int *type = atom->type;
  auto mass_of = [&](int i) { return atom->rmass ? atom->rmass[i] : atom->mass[type[i]]; };
  double l0c = INFINITY, l0min = INFINITY;
  for (int t = 1; t <= atom->ntypes; t++)
    if (spacing[t] > 0.0) {
      l0c = MIN(l0c, spacing[t] / wave_speed[t]);
      l0min = MIN(l0min, spacing[t]);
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
    double local_max = 0.0, all = 0.0;
    for (const auto c : u) local_max = MAX(local_max, std::fabs(c));
    MPI_Allreduce(&local_max, &all, 1, MPI_DOUBLE, MPI_MAX, world);
    const double s = all > 0.0 ? 1.0 / all : 0.0;
    for (auto &c : u) c *= s;
    return all > 0.0;
  };
  double omega2 = 0.0;
  int iterations = 0;
  in_measurement = true;
  limit_due = false;
  // the forces at the particles as they are (none in an undeformed body, but not so in a body
  // measured again after a change of settings): K u is the change from them
  std::vector<double> f0(3 * nlocal, 0.0);
  auto forces_at = [&](double scale) {
    for (int i = 0; i < nlocal; i++)
      for (int a = 0; a < 3; a++) {
        x[i][a] = x0[3 * i + a] + scale * u[3 * i + a];
        f[i][a] = 0.0;
      }
    comm->forward_comm();
    evaluate();
    for (int i = 0; i < nlocal; i++)
      for (int a = 0; a < 3; a++) f[i][a] -= f0[3 * i + a];
  };
  forces_at(0.0);
  for (int i = 0; i < nlocal; i++)
    for (int a = 0; a < 3; a++) f0[3 * i + a] = f[i][a];
  if (normalise()) {
    for (; iterations < LINEAR_LIMIT_ITERATIONS; iterations++) {
      forces_at(eps);
      // u.K u and u.M u, summed exactly: the factor below is then the same on any decomposition
      mps::ExactSum uKu, uMu;
      for (int i = 0; i < nlocal; i++)
        for (int a = 0; a < 3; a++) {
          uKu.add(-u[3 * i + a] * f[i][a] / eps);
          uMu.add(mass_of(i) * u[3 * i + a] * u[3 * i + a]);
        }
      const double all[2] = {mps_exact_sum(world, uKu), mps_exact_sum(world, uMu)};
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
  in_measurement = false;

  // the Rayleigh quotient converges from below: a margin on omega; three digits
  const double dt_linear =
      omega2 > 0.0 ? 2.0 / (LINEAR_LIMIT_MARGIN * std::sqrt(omega2)) : INFINITY;
  measured_limit = dt_linear;
  step_factor = std::isfinite(l0c) ? std::floor(1000.0 * MIN(1.0, dt_linear / l0c)) / 1000.0 : 1.0;
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "pair mps/elastoplastic: linear limit of the particles as set up 2/omega_max "
                   "{:.6g} ({:.4g} min l0/c, {} force evaluations): the estimates are scaled "
                   "by {:.4g}, stable dt estimate {:.6g} with the fastest particle\n",
                   dt_linear, dt_linear / l0c, iterations + 1, step_factor,
                   step_factor * setup_estimate);
}
