/* ----------------------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#include "fix_mps_reference.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

FixMPSReference::FixMPSReference(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), built(false), maxpartner(1), npartner(nullptr), partner(nullptr),
      coded(nullptr), x0(nullptr), nbroken(0), npairvalues(0), pairvalues(nullptr), fref(nullptr),
      family_q0(nullptr), transition(nullptr), reach(0.0), step_factor(-1.0),
      family_reference(-1.0), step_key(0), reach_wanted(0.0)
{
  if (narg != 3) error->all(FLERR, "Illegal fix MPS_REFERENCE command: it is internal");
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1; // atoms created later wait for their family (set_arrays)
  comm_border = 3;
  comm_forward = 3;
  prd0[0] = prd0[1] = prd0[2] = 0.0;
  maxexchange_dynamic = 1;
  maxexchange = 5 + maxpartner;
  // grow_reach forces a rebuild through next_reneighbor
  force_reneighbor = 1;
  next_reneighbor = -1;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  atom->add_callback(Atom::BORDER);
  for (int i = 0; i < atom->nmax; i++) npartner[i] = coded[i] = 0;
}

FixMPSReference::~FixMPSReference()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  atom->delete_callback(id, Atom::BORDER);
  memory->destroy(npartner);
  memory->destroy(partner);
  memory->destroy(coded);
  memory->destroy(x0);
  memory->destroy(pairvalues);
  memory->destroy(fref);
  memory->destroy(family_q0);
  memory->destroy(transition);
}

void FixMPSReference::set_maxpartner(int n)
{
  int all;
  MPI_Allreduce(&n, &all, 1, MPI_INT, MPI_MAX, world);
  if (all <= maxpartner) return;
  // pair values are laid out by slot: move each atom's values to the wider stride
  if (npairvalues > 0) {
    double **grown = nullptr;
    memory->create(grown, atom->nmax, all * npairvalues, "mps/reference:pairvalues");
    for (int i = 0; i < atom->nmax; i++) {
      memcpy(grown[i], pairvalues[i], sizeof(double) * maxpartner * npairvalues);
      memset(grown[i] + maxpartner * npairvalues, 0,
             sizeof(double) * (all - maxpartner) * npairvalues);
    }
    memory->destroy(pairvalues);
    pairvalues = grown;
  }
  // the owned rows keep their families at the wider stride, the last moving first (only rows
  // in use are touched: the block's other pages stay unmapped until an atom needs them)
  const int narrow = maxpartner;
  maxpartner = all;
  maxexchange = 5 + nowned_values() + maxpartner * (1 + npairvalues);
  memory->grow(partner, atom->nmax, maxpartner, "mps/reference:partner");
  tagint *rows = partner[0];
  for (int i = atom->nlocal - 1; i > 0; i--)
    if (family_size(i) > 0)
      memmove(rows + (size_t)i * maxpartner, rows + (size_t)i * narrow,
              sizeof(tagint) * family_size(i));
}

void FixMPSReference::set_pair_values(int n)
{
  if (n <= npairvalues) return;
  memory->destroy(pairvalues);
  npairvalues = n;
  memory->create(pairvalues, atom->nmax, maxpartner * npairvalues, "mps/reference:pairvalues");
  for (int i = 0; i < atom->nmax; i++)
    memset(pairvalues[i], 0, sizeof(double) * maxpartner * npairvalues);
  maxexchange = 5 + nowned_values() + maxpartner * (1 + npairvalues);
}

void FixMPSReference::enable_fref()
{
  if (fref) return;
  memory->create(fref, atom->nmax, 9, "mps/reference:fref");
  memory->create(family_q0, atom->nmax, "mps/reference:family_q0");
  for (int i = 0; i < atom->nmax; i++) {
    for (int k = 0; k < 9; k++) fref[i][k] = (k % 4 == 0) ? 1.0 : 0.0;
    family_q0[i] = -1.0;
  }
  maxexchange = 5 + nowned_values() + maxpartner * (1 + npairvalues);
  // ghosts need it too: the families are chosen, and weighted, in the initial metric
  comm_border = comm_forward = 3 + nextra_values();
}

void FixMPSReference::enable_transition()
{
  if (transition) return;
  memory->create(transition, atom->nmax, 3, "mps/reference:transition");
  for (int i = 0; i < atom->nmax; i++) transition[i][0] = transition[i][1] = transition[i][2] = NAN;
  maxexchange = 5 + nowned_values() + maxpartner * (1 + npairvalues);
}

void FixMPSReference::copy_pair_value(int from, int to)
{
  for (int i = 0; i < atom->nlocal; i++) {
    double *v = pairvalues[i];
    for (int k = 0; k < npartner[i]; k++) v[k * npairvalues + to] = v[k * npairvalues + from];
  }
}

void FixMPSReference::build(const std::vector<int> &offset, const std::vector<tagint> &ids,
                            bool newborn)
{
  const int nlocal = atom->nlocal;
  int largest = 0;
  for (int i = 0; i < nlocal; i++) largest = MAX(largest, offset[i + 1] - offset[i]);
  start_build(largest, newborn);
  for (int i = 0; i < nlocal; i++) {
    if (newborn && !pending(i)) continue;
    std::copy(ids.begin() + offset[i], ids.begin() + offset[i + 1], partner[i]);
    finish_row(i, offset[i + 1] - offset[i]);
  }
  finish_build();
}

void FixMPSReference::start_build(int largest, bool newborn)
{
  set_maxpartner(MAX(largest, 1));
  // a newborn body is referred to the box of the first build, as its partners are near
  if (!newborn) {
    prd0[0] = domain->xprd;
    prd0[1] = domain->yprd;
    prd0[2] = domain->zprd;
  }
}

void FixMPSReference::finish_row(int i, int n)
{
  if (fref && !built) {
    for (int k = 0; k < 9; k++) fref[i][k] = (k % 4 == 0) ? 1.0 : 0.0;
    family_q0[i] = -1.0;
  }
  if (transition) transition[i][0] = transition[i][1] = transition[i][2] = NAN;
  double **x = atom->x;
  x0[i][0] = x[i][0];
  x0[i][1] = x[i][1];
  x0[i][2] = x[i][2];
  tagint *p = partner[i];
  // ID order makes every sum over a family independent of the domain decomposition
  std::sort(p, p + n);
  npartner[i] = static_cast<int>(std::unique(p, p + n) - p);
  coded[i] = 0;
}

void FixMPSReference::finish_build()
{
  // ghosts need the reference positions of their owners at once, before the next borders()
  comm->forward_comm(this);
  built = true;
}

void FixMPSReference::drop_partner(int i, int k)
{
  const int last = --npartner[i];
  partner[i][k] = partner[i][last];
  for (int v = 0; v < npairvalues; v++)
    pairvalues[i][k * npairvalues + v] = pairvalues[i][last * npairvalues + v];
  nbroken++;
}

double FixMPSReference::memory_usage()
{
  const int nmax = atom->nmax;
  return (double)nmax * (sizeof(int) + 1) + (double)nmax * maxpartner * sizeof(tagint) +
         (double)slot_tag.capacity() * sizeof(tagint) + (double)nmax * 3 * sizeof(double) +
         (double)nmax * maxpartner * npairvalues * sizeof(double) +
         (double)nmax * nowned_values() * sizeof(double);
}

void FixMPSReference::grow_arrays(int nmax)
{
  memory->grow(npartner, nmax, "mps/reference:npartner");
  memory->grow(partner, nmax, maxpartner, "mps/reference:partner");
  memory->grow(coded, nmax, "mps/reference:coded");
  memory->grow(x0, nmax, 3, "mps/reference:x0");
  if (npairvalues > 0)
    memory->grow(pairvalues, nmax, maxpartner * npairvalues, "mps/reference:pairvalues");
  if (fref) {
    memory->grow(fref, nmax, 9, "mps/reference:fref");
    memory->grow(family_q0, nmax, "mps/reference:family_q0");
  }
  if (transition) memory->grow(transition, nmax, 3, "mps/reference:transition");
}

void FixMPSReference::copy_arrays(int i, int j, int /*delflag*/)
{
  npartner[j] = npartner[i];
  coded[j] = coded[i];
  memcpy(partner[j], partner[i], sizeof(tagint) * family_size(i));
  memcpy(x0[j], x0[i], 3 * sizeof(double));
  if (npairvalues > 0)
    memcpy(pairvalues[j], pairvalues[i], sizeof(double) * family_size(i) * npairvalues);
  if (fref) {
    memcpy(fref[j], fref[i], 9 * sizeof(double));
    family_q0[j] = family_q0[i];
  }
  if (transition) memcpy(transition[j], transition[i], 3 * sizeof(double));
}

// An atom created during a run (fix deposit, fix pour, create_atoms between runs): its family is
// built at the next force evaluation, from the atoms of its body then within re.
void FixMPSReference::set_arrays(int i)
{
  npartner[i] = -1;
  coded[i] = 0;
  x0[i][0] = atom->x[i][0];
  x0[i][1] = atom->x[i][1];
  x0[i][2] = atom->x[i][2];
  if (npairvalues > 0) memset(pairvalues[i], 0, sizeof(double) * maxpartner * npairvalues);
  if (fref) {
    for (int k = 0; k < 9; k++) fref[i][k] = (k % 4 == 0) ? 1.0 : 0.0;
    family_q0[i] = -1.0;
  }
  if (transition) transition[i][0] = transition[i][1] = transition[i][2] = NAN;
}

int FixMPSReference::pack_exchange(int i, double *buf)
{
  int m = 0;
  buf[m++] = x0[i][0];
  buf[m++] = x0[i][1];
  buf[m++] = x0[i][2];
  buf[m++] = npartner[i];
  for (int k = 0; k < npartner[i]; k++) buf[m++] = ubuf(partner_id(i, k)).d;
  for (int v = 0; v < npartner[i] * npairvalues; v++) buf[m++] = pairvalues[i][v];
  if (fref) {
    for (int k = 0; k < 9; k++) buf[m++] = fref[i][k];
    buf[m++] = family_q0[i];
  }
  if (transition)
    for (int k = 0; k < 3; k++) buf[m++] = transition[i][k];
  return m;
}

int FixMPSReference::unpack_exchange(int nlocal, double *buf)
{
  int m = 0;
  x0[nlocal][0] = buf[m++];
  x0[nlocal][1] = buf[m++];
  x0[nlocal][2] = buf[m++];
  npartner[nlocal] = static_cast<int>(buf[m++]);
  for (int k = 0; k < npartner[nlocal]; k++) partner[nlocal][k] = (tagint)ubuf(buf[m++]).i;
  coded[nlocal] = 0;
  for (int v = 0; v < npartner[nlocal] * npairvalues; v++) pairvalues[nlocal][v] = buf[m++];
  if (fref) {
    for (int k = 0; k < 9; k++) fref[nlocal][k] = buf[m++];
    family_q0[nlocal] = buf[m++];
  }
  if (transition)
    for (int k = 0; k < 3; k++) transition[nlocal][k] = buf[m++];
  return m;
}

int FixMPSReference::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  return pack_border(n, list, buf);
}

void FixMPSReference::unpack_forward_comm(int n, int first, double *buf)
{
  unpack_border(n, first, buf);
}

int FixMPSReference::pack_border(int n, int *list, double *buf)
{
  int m = 0;
  for (int ii = 0; ii < n; ii++) {
    const int i = list[ii];
    buf[m++] = x0[i][0];
    buf[m++] = x0[i][1];
    buf[m++] = x0[i][2];
    if (fref)
      for (int k = 0; k < 9; k++) buf[m++] = fref[i][k];
  }
  return m;
}

int FixMPSReference::unpack_border(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    x0[i][0] = buf[m++];
    x0[i][1] = buf[m++];
    x0[i][2] = buf[m++];
    if (fref)
      for (int k = 0; k < 9; k++) fref[i][k] = buf[m++];
  }
  return m;
}

int FixMPSReference::setmask()
{
  return FixConst::PRE_EXCHANGE;
}

void FixMPSReference::grow_reach(double r)
{
  reach_wanted = r;
  next_reneighbor = update->ntimestep + 1;
}

// At the rebuild grow_reach asked for (or the setup of the next run, if the run ended first),
// before the atoms are exchanged and the ghosts made: the ghosts (and the neighbour bins, which
// cover them) reach the new distance from this rebuild on. What Verlet does after a box change.
void FixMPSReference::pre_exchange()
{
  if (reach_wanted <= 0.0) return;
  reach = MAX(reach, reach_wanted);
  reach_wanted = 0.0;
  next_reneighbor = -1;
  comm->cutghostuser = MAX(comm->cutghostuser, reach + neighbor->skin);
  comm->setup();
  if (neighbor->style) neighbor->setup_bins();
}

void FixMPSReference::post_run()
{
  if (at_end_of_run) at_end_of_run();
}

void FixMPSReference::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  // list[0] is the layout version: 2 appends the grown reach, 3 the free-flight table, 4 the
  // reach growth not yet applied and the step factor with its key (after the table), 5 the
  // families' stiffness index the step factor was measured on, 6 whether the atoms carry the
  // vectors b of a change of spacing
  std::vector<double> list = {
      6.0,     built ? 1.0 : 0.0,   (double)maxpartner, prd0[0], prd0[1],
      prd0[2], (double)npairvalues, fref ? 1.0 : 0.0,   reach,   (double)flight_state.size()};
  for (size_t k = 0; k < flight_state.size(); k++) {
    list.push_back(flight_state[k]);
    for (int a = 0; a < 3; a++) list.push_back(flight_velocity[3 * k + a]);
  }
  list.push_back(reach_wanted);
  list.push_back(step_factor);
  list.push_back(ubuf(static_cast<bigint>(step_key)).d);
  list.push_back(family_reference);
  list.push_back(transition ? 1.0 : 0.0);
  int size = static_cast<int>(list.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list.data(), sizeof(double), list.size(), fp);
}

void FixMPSReference::restart(char *buf)
{
  auto *list = reinterpret_cast<double *>(buf);
  built = list[1] > 0.5;
  set_maxpartner(static_cast<int>(list[2]));
  for (int d = 0; d < 3; d++) prd0[d] = list[3 + d];
  set_pair_values(static_cast<int>(list[6]));
  if (list[7] > 0.5) enable_fref();
  reach = list[0] > 1.5 ? list[8] : 0.0;
  // without the table (older layouts) every body counts as awake: computed, as then
  const auto n = list[0] > 2.5 ? static_cast<size_t>(list[9]) : 0;
  flight_state.assign(n, 0);
  flight_velocity.assign(3 * n, 0.0);
  for (size_t k = 0; k < n; k++) {
    flight_state[k] = static_cast<unsigned char>(list[10 + 4 * k]);
    for (int a = 0; a < 3; a++) flight_velocity[3 * k + a] = list[11 + 4 * k + a];
  }
  if (list[0] > 3.5) {
    const double *tail = list + 10 + 4 * n;
    reach_wanted = tail[0]; // applied at the setup of the run (setup_pre_exchange)
    step_factor = tail[1];
    step_key = static_cast<uint64_t>(ubuf(tail[2]).i);
    family_reference = list[0] > 4.5 ? tail[3] : -1.0;
    if (list[0] > 5.5 && tail[4] > 0.5) enable_transition();
  }
}

int FixMPSReference::pack_restart(int i, double *buf)
{
  // buf[0] is the count of values including itself, as all fixes' restart data are chained
  int m = 1;
  buf[m++] = x0[i][0];
  buf[m++] = x0[i][1];
  buf[m++] = x0[i][2];
  buf[m++] = npartner[i];
  for (int k = 0; k < npartner[i]; k++) buf[m++] = ubuf(partner_id(i, k)).d;
  for (int v = 0; v < npartner[i] * npairvalues; v++) buf[m++] = pairvalues[i][v];
  if (fref) {
    for (int k = 0; k < 9; k++) buf[m++] = fref[i][k];
    buf[m++] = family_q0[i];
  }
  if (transition)
    for (int k = 0; k < 3; k++) buf[m++] = transition[i][k];
  buf[0] = m;
  return m;
}

void FixMPSReference::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const int count = static_cast<int>(extra[nlocal][m++]);
  const int start = m;
  x0[nlocal][0] = extra[nlocal][m++];
  x0[nlocal][1] = extra[nlocal][m++];
  x0[nlocal][2] = extra[nlocal][m++];
  npartner[nlocal] = static_cast<int>(extra[nlocal][m++]);
  for (int k = 0; k < npartner[nlocal]; k++)
    partner[nlocal][k] = (tagint)ubuf(extra[nlocal][m++]).i;
  coded[nlocal] = 0;
  for (int v = 0; v < npartner[nlocal] * npairvalues; v++)
    pairvalues[nlocal][v] = extra[nlocal][m++];
  if (fref) {
    for (int k = 0; k < 9; k++) fref[nlocal][k] = extra[nlocal][m++];
    // files written before the stiffness index was kept end here: it is taken anew
    family_q0[nlocal] = m - start + 1 < count ? extra[nlocal][m++] : -1.0;
  }
  if (transition)
    for (int k = 0; k < 3; k++)
      transition[nlocal][k] = m - start + 1 < count ? extra[nlocal][m++] : NAN;
}

int FixMPSReference::size_restart(int i)
{
  return 5 + nowned_values() + family_size(i) * (1 + npairvalues);
}

int FixMPSReference::maxsize_restart()
{
  return 5 + nowned_values() + maxpartner * (1 + npairvalues);
}
