/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "mps_contact.h"

#include "mps_bodies.h"
#include "mps_partner_order.h"

#include "kernel/material/plastic_state.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "math_const.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

MPSContact::MPSContact(LAMMPS *lmp) : Pointers(lmp) {}

MPSContact::~MPSContact()
{
  if (table) {
    delete[] table[0];
    delete[] table;
    delete[] law[0];
    delete[] law;
  }
}

void MPSContact::allocate(int n)
{
  ntypes = n;
  table = new Settings *[n + 1];
  table[0] = new Settings[(n + 1) * (n + 1)];
  law = new mps::ContactLaw *[n + 1];
  law[0] = new mps::ContactLaw[(n + 1) * (n + 1)];
  for (int i = 1; i <= n; i++) {
    table[i] = table[0] + i * (n + 1);
    law[i] = law[0] + i * (n + 1);
  }
}

// pair_coeff I J contact [normal law] [range f] [stiffness c] [damping zeta] [friction mu]
//                        [slip v] [adhesion strength|tensile [criterion]] [bond_range f]
// law: a name of mps::NormalLaws (penalty, the default); criterion: a name of
// mps::BondingCriteria with its number if it takes one (instability, the default), or a bare
// number (the bonding plastic strain)
void MPSContact::parse(int ilo, int ihi, int jlo, int jhi, int narg, char **arg, int **setflag)
{
  Settings c;
  c.set = true;
  for (int iarg = 0; iarg < narg; iarg++) {
    const std::string key = arg[iarg];
    auto value = [&](const char *what) {
      if (iarg + 1 >= narg)
        error->all(FLERR, "pair_coeff contact keyword '{}' needs {}", key, what);
      return utils::numeric(FLERR, arg[++iarg], false, lmp);
    };
    if (key == "normal") {
      if (iarg + 1 >= narg)
        error->all(FLERR, "pair_coeff contact keyword 'normal' needs a law: {}",
                   mps::NormalLaws::choices());
      c.normal = mps::NormalLaws::index(arg[++iarg]);
      if (c.normal < 0)
        error->all(FLERR, "Unknown pair_coeff contact normal law '{}': use {}", arg[iarg],
                   mps::NormalLaws::choices());
    } else if (key == "range") {
      c.range = value("a value");
      if (c.range <= 0.0) error->all(FLERR, "pair_coeff contact range must be > 0");
    } else if (key == "stiffness") {
      c.stiffness = value("a value");
      if (c.stiffness <= 0.0) error->all(FLERR, "pair_coeff contact stiffness must be > 0");
    } else if (key == "damping") {
      c.zeta = value("a value");
      if (c.zeta < 0.0) error->all(FLERR, "pair_coeff contact damping must be >= 0");
    } else if (key == "friction") {
      c.friction = value("a value");
      if (c.friction < 0.0) error->all(FLERR, "pair_coeff contact friction must be >= 0");
    } else if (key == "slip") {
      c.slip = value("a value");
      if (c.slip <= 0.0) error->all(FLERR, "pair_coeff contact slip must be > 0");
    } else if (key == "adhesion") {
      if (iarg + 1 < narg && strcmp(arg[iarg + 1], "tensile") == 0) {
        c.tensile = true;
        c.strength = 1.0; // resolved from the materials
        iarg++;
      } else {
        c.strength = value("a strength (Pa or 'tensile')");
        if (c.strength < 0.0)
          error->all(FLERR, "pair_coeff contact adhesion strength must be >= 0");
      }
      parse_criterion(c, iarg, narg, arg);
    } else if (key == "bond_range") {
      c.bond_range = value("a value");
      if (c.bond_range <= 0.0) error->all(FLERR, "pair_coeff contact bond_range must be > 0");
    } else {
      error->all(FLERR, "Unknown pair_coeff contact keyword '{}'", key);
    }
  }
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      table[i][j] = table[j][i] = c;
      setflag[i][j] = 1;
    }
}

// The bonding criterion after 'adhesion strength': a name of mps::BondingCriteria with its
// number if it takes one, a bare number (the bonding plastic strain), or nothing (the first of
// the table, instability).
void MPSContact::parse_criterion(Settings &c, int &iarg, int narg, char **arg)
{
  if (iarg + 1 >= narg) return;
  const std::string next = arg[iarg + 1];
  if (utils::is_double(next)) {
    c.criterion = mps::BondingCriteria::index(mps::StrainCriterion::name);
    next_criterion_number(c, iarg, narg, arg, mps::StrainCriterion::name);
    return;
  }
  const int k = mps::BondingCriteria::index(next);
  if (k < 0) return; // another contact keyword
  c.criterion = k;
  iarg++;
  mps::BondingCriteria::with_index(k, [&](auto criterion) {
    using C = typename decltype(criterion)::type;
    if constexpr (C::nargs == 1) {
      if (iarg + 1 >= narg)
        error->all(FLERR, "pair_coeff contact adhesion criterion {} needs {}", next, C::argument);
      next_criterion_number(c, iarg, narg, arg, next);
    }
  });
}

// the criterion's number at arg[iarg + 1], checked by the criterion
void MPSContact::next_criterion_number(Settings &c, int &iarg, int, char **arg,
                                       const std::string &name)
{
  c.criterion_arg = utils::numeric(FLERR, arg[++iarg], false, lmp);
  const std::string problem = mps::BondingCriteria::with_index(
      c.criterion, [&](auto t) { return decltype(t)::type::check(c.criterion_arg); });
  if (!problem.empty()) error->all(FLERR, "pair_coeff contact adhesion {} {}", name, problem);
}

bool MPSContact::init(const MPSBodies &b)
{
  bodies = &b;
  bool any = false;
  needs_velocity = adhesion = false;
  column_first = 0;
  column_last = -1;
  for (int i = 1; i <= ntypes; i++)
    for (int j = b.molecule() ? i : i + 1; j <= ntypes; j++) {
      if (!b.may_differ(i, j)) continue;
      const auto &c = table[i][j];
      if (!c.set)
        error->all(FLERR, "Types {} and {} {} and need 'pair_coeff {} {} contact ...'", i, j,
                   b.molecule() ? std::string("can belong to different bodies (bodies molecule: "
                                              "each molecule is a body)")
                                : fmt::format("belong to different bodies ({} and {})",
                                              b.type_body_of(i), b.type_body_of(j)),
                   i, j);
      any = true;
      if (c.zeta > 0.0 || c.friction > 0.0) needs_velocity = true;
      if (c.strength <= 0.0) continue;
      adhesion = true;
      // the columns of the plastic state the ghosts need for this criterion
      const int col = mps::BondingCriteria::with_index(
          c.criterion, [](auto t) { return decltype(t)::type::column; });
      column_first = column_last < column_first ? col : std::min(column_first, col);
      column_last = std::max(column_last, col);
    }
  return any;
}

double MPSContact::resolve(int i, int j, const mps::Material &mi, const mps::Material &mj,
                           double li, double lj, int dim)
{
  const auto &cs = table[i][j];
  const double l0 = 0.5 * (li + lj);
  const double Estar = 2.0 * mi.youngs * mj.youngs / (mi.youngs + mj.youngs);
  mps::ContactLaw c;
  c.distance = cs.range * l0;
  c.stiffness = cs.stiffness * Estar * std::pow(l0, dim - 2);
  const double m_i = mi.density * std::pow(li, dim);
  const double m_j = mj.density * std::pow(lj, dim);
  c.damping = 2.0 * cs.zeta * std::sqrt(m_i * m_j / (m_i + m_j) * c.stiffness);
  c.friction = cs.friction;
  c.slip_speed = cs.slip;
  double strength = cs.strength;
  if (cs.tensile) {
    if (mi.tensile_strength <= 0.0 || mj.tensile_strength <= 0.0)
      error->all(FLERR,
                 "pair_coeff {} {} contact adhesion tensile: material {} has no tensile_strength "
                 "in its material file",
                 i, j, mi.tensile_strength <= 0.0 ? mi.name : mj.name);
    strength = std::min(mi.tensile_strength, mj.tensile_strength);
  }
  c.bond_force = strength * std::pow(l0, dim - 1);
  c.bond_range = cs.bond_range * l0;
  c.normal = cs.normal;
  std::string rule;
  mps::BondingCriteria::with_index(cs.criterion, [&](auto criterion) {
    using C = typename decltype(criterion)::type;
    if (cs.strength <= 0.0) return;
    for (const auto *m : {&mi, &mj}) {
      const std::string problem = C::check_material(*m);
      if (!problem.empty())
        error->all(FLERR, "pair_coeff {} {} contact adhesion {}: material {} {}", i, j, C::name,
                   m->name, problem);
    }
    c.bond_column = C::column;
    c.bond_threshold = C::threshold(cs.criterion_arg, mi, mj);
    rule = C::describe(cs.criterion_arg, c.bond_threshold);
  });
  law[i][j] = law[j][i] = c;
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "pair mps/elastoplastic contact {} {}: {}distance {:.6g} stiffness {:.6g} "
                   "damping {:.6g} friction {:.6g} (slip {:.6g}) adhesion {}\n",
                   i, j,
                   c.normal == 0 ? std::string()
                                 : fmt::format("normal {}, ", mps::NormalLaws::names()[c.normal]),
                   c.distance, c.stiffness, c.damping, c.friction, c.slip_speed,
                   c.bond_force > 0.0 ? fmt::format("strength {:.6g} Pa {}, range {:.6g}", strength,
                                                    rule, c.bond_range)
                                      : std::string("off"));
  return c.distance + (c.bond_force > 0.0 ? c.bond_range : 0.0);
}

void MPSContact::refresh(NeighList *list)
{
  mps_partners_by_id(list, atom->tag, atom->x, atom->nlocal, offset, partner);
  if (!bodies->molecule()) return; // by type the list holds no pair of one body
  int m = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    const int begin = offset[i];
    offset[i] = m;
    for (int c = begin; c < offset[i + 1]; c++)
      if (!bodies->same(i, partner[c])) partner[m++] = partner[c];
  }
  offset[atom->nlocal] = m;
  partner.resize(m);
}

template <int D, bool EFLAG, bool VFLAG>
tagint MPSContact::compute(const double *const *interface_state,
                           const double *const *committed_state, const MPSTally &t, Counts &counts,
                           std::string &message) const
{
  const int nlocal = atom->nlocal;
  double **x = atom->x, **v = atom->v, **f = atom->f;
  const int *type = atom->type;
  tagint bad = 0;
  for (int i = 0; i < nlocal; i++) {
    const int itype = type[i];
    double fi[D] = {};
    for (int c = offset[i]; c < offset[i + 1]; c++) {
      const int j = partner[c];
      const mps::ContactLaw &lw = law[itype][type[j]];
      // ghost velocities are communicated only when damping or friction needs them
      // (comm_modify vel yes): otherwise theirs are stale or uninitialised, and not read
      double dx[D], dv[D] = {}, r2 = 0.0;
      for (int a = 0; a < D; a++) {
        dx[a] = x[j][a] - x[i][a];
        if (needs_velocity) dv[a] = v[j][a] - v[i][a];
        r2 += dx[a] * dx[a];
      }
      const double reach = lw.distance + (lw.bond_force > 0.0 ? lw.bond_range : 0.0);
      if (r2 >= reach * reach) continue;
      const double r = std::sqrt(r2);
      if (r == 0.0) { // no direction to push along: the caller stops, on every rank
        if (bad == 0 || atom->tag[i] < bad) {
          bad = atom->tag[i];
          message = fmt::format("Step {}: atoms {} and {} of different bodies coincide",
                                update->ntimestep, atom->tag[i], atom->tag[j]);
        }
        continue;
      }
      const double indicator = interface_state ? criterion_value(interface_state, lw, i, j) : 0.0;
      // each pair is seen from both ends: count halves
      if (r < lw.distance) counts.touching += 0.5;
      const bool bonded_now = mps::bonded(lw, indicator);
      if (bonded_now) counts.bonded += 0.5;
      // bonded or unbonded since the step before: the pair's cohesive energy appeared or went
      // at once, with no force (compute pair [8] counts it, MPSBondWells)
      if (committed_state &&
          bonded_now != mps::bonded(lw, criterion_value(committed_state, lw, i, j))) {
        double well;
        mps::cohesive_force(lw, r, well);
        if (axis) well *= MathConst::MY_PI * (x[i][0] + x[j][0]);
        counts.wells += (bonded_now ? -0.5 : 0.5) * well;
      }
      double fij[D], e;
      mps::contact_force<D>(lw, dx, dv, r, indicator, fij, e);
      // axisymmetry: the pair is two rings touching along a circle of radius rbar = (x_i +
      // x_j) / 2; its force and energy are the planar ones (per unit length) times 2 pi rbar,
      // plus the radial -dE/dx_i = -pi e of the circle's length
      if (axis) mps::ring_contact<D>(x[i][0], x[j][0], fij, e);
      for (int a = 0; a < D; a++) fi[a] += fij[a];
      if constexpr (EFLAG) t.particle_energy(i, 0.5 * e);
      if constexpr (VFLAG) t.pair_virial<D>(i, dx, fij);
    }
    for (int a = 0; a < D; a++) f[i][a] += fi[a];
  }
  return bad;
}

bool MPSContact::needs_thermal_softening(int i, int j) const
{
  const auto &c = table[i][j];
  return c.strength > 0.0 && mps::BondingCriteria::with_index(c.criterion, [](auto t) {
           return decltype(t)::type::needs_thermal_softening;
         });
}

bool MPSContact::bonded(const double *const *interface_state, int i, int j) const
{
  if (!interface_state) return false;
  const mps::ContactLaw &lw = law[atom->type[i]][atom->type[j]];
  return mps::bonded(lw, criterion_value(interface_state, lw, i, j));
}

// A particle within the contact distance of another body's would be pushed off by the contact
// stiffness at once, far from any physical state (fix deposit's near, or the insertion region,
// leaves too little room).
tagint MPSContact::newborn_overlap(const std::vector<char> &born, std::string &message) const
{
  double **x = atom->x;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  tagint bad = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!born[i]) continue;
    for (int c = offset[i]; c < offset[i + 1]; c++) {
      const int j = partner[c];
      const double d = law[type[i]][type[j]].distance;
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      if (r >= d || (bad > 0 && tag[i] >= bad)) continue;
      bad = tag[i];
      message =
          fmt::format("Step {}: atom {} of body {}, just created (fix deposit, create_atoms), "
                      "lies {:.6g} from atom {} of body {}, within the contact distance "
                      "{:.6g}: the new body overlaps another (leave more room: fix deposit "
                      "near, or the insertion region)",
                      update->ntimestep, tag[i], bodies->of(i), r, tag[j], bodies->of(j), d);
    }
  }
  return bad;
}

void MPSContact::count_pairs(const double *const *interface_state, int i, int &touching,
                             int &bonds) const
{
  touching = bonds = 0;
  double **x = atom->x;
  const int *type = atom->type;
  for (int c = offset[i]; c < offset[i + 1]; c++) {
    const int j = partner[c];
    const mps::ContactLaw &lw = law[type[i]][type[j]];
    const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double reach = lw.distance + (lw.bond_force > 0.0 ? lw.bond_range : 0.0);
    if (r2 >= reach * reach) continue;
    if (r2 < lw.distance * lw.distance) touching++;
    if (interface_state && mps::bonded(lw, criterion_value(interface_state, lw, i, j))) bonds++;
  }
}

// the loops the pair style runs: one per dimension and tally combination
#define MPS_CONTACT_INSTANCE(D, E, V)                                                              \
  template tagint MPSContact::compute<D, E, V>(const double *const *, const double *const *,       \
                                               const MPSTally &, Counts &, std::string &) const;
MPS_CONTACT_INSTANCE(2, false, false)
MPS_CONTACT_INSTANCE(2, false, true)
MPS_CONTACT_INSTANCE(2, true, false)
MPS_CONTACT_INSTANCE(2, true, true)
MPS_CONTACT_INSTANCE(3, false, false)
MPS_CONTACT_INSTANCE(3, false, true)
MPS_CONTACT_INSTANCE(3, true, false)
MPS_CONTACT_INSTANCE(3, true, true)
