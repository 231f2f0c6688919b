/* -*- c++ -*- ----------------------------------------------------------
   lammps-mps: MPS elastic-plastic solids for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_MPS_TRANSITION_H
#define LMP_MPS_TRANSITION_H

#include "pointers.h"

#include "mps_channel.h"
#include "mps_tally.h"

#include "kernel/discretisation/transition.h"
#include "kernel/math/small_matrix.h"

#include <vector>

namespace LAMMPS_NS {

class FixMPSReference;
class MPSFamilies;

// The correction of the tensor formulation where the particle spacing changes inside a body
// (src/kernel/discretisation/transition.h), a part of MPSTensor. At each refresh of the families
// it finds the particles whose family mixes spacings, the band of `hops` family steps around
// them without the particles at a face, and solves for their vectors b (Jacobi sweeps, forwarded
// to the ghosts between sweeps; stops at the same sweep on every rank). Inactive, and costing
// nothing, in a body of one spacing.
class MPSTransition : protected Pointers {
 public:
  static constexpr int hops = 5; // the band: particles within 5 family steps of a mixed family

  MPSTransition(LAMMPS *lmp, MPSForwarder *courier) : Pointers(lmp), courier(courier) {}
  ~MPSTransition() override;

  void grow(int nmax);
  // at a refresh, after the owned particles' inverse shape tensors (3x3 row-major rows; forwarded
  // here): the band and its vectors b (collective)
  void build(const MPSFamilies &fam, FixMPSReference *ref, double **shape_inv,
             const double *type_spacing);
  bool active() const { return on; }
  // whether owned particle i's gradient is corrected (b_i != 0)
  bool corrected(int i) const { return on && constrained[i]; }
  // F^LS + h_i (x) b_i of owned particle i in the band
  template <int D, class Fam, class Pos>
  mps::Mat<D> gradient(const Fam &fam, const Pos &pos, int i, const mps::Mat<D> &F) const;
  // beta_i = V_i P_i b_i (P the first Piola stress of the corrected F), and 0 for a particle that
  // carries no stress
  template <int D> void set_stress(int i, const mps::Mat<D> &P, double volume);
  void clear_stress(int i)
  {
    if (on) beta[i][0] = beta[i][1] = beta[i][2] = 0.0;
  }
  // beta to the ghosts, then the correction's pair forces on the owned particles that skip(i)
  // leaves (with the virial when vflag)
  template <int D, bool VFLAG, class Fam, class Pos, class Skip>
  void forces(const Fam &fam, const Pos &pos, double **f, Skip &&skip, const MPSTally &tally);

  double memory_usage() const;

 private:
  MPSForwarder *courier;
  bool on = false;
  bool reported = false;
  int nmax = 0;
  double **b = nullptr;    // owned and ghost
  double **c = nullptr;    // c_i = A_i m_i, owned and ghost
  double **m = nullptr;    // m_i, owned
  double **beta = nullptr; // owned and ghost
  double *flag = nullptr;  // a forwarded flag per atom (mixed, band, face)
  std::vector<char> constrained, near;

  template <int D, class Pos>
  void solve(const MPSFamilies &fam, const Pos &pos, FixMPSReference *ref, double **shape_inv,
             const double *type_spacing, std::vector<char> &mixed);
  // set grows by one family step (through: only into the particles it flags); forwarded
  void spread(const MPSFamilies &fam, std::vector<char> &set, const std::vector<char> *through);
  void forward_flags(std::vector<char> &set);
};

template <int D, class Fam, class Pos>
mps::Mat<D> MPSTransition::gradient(const Fam &fam, const Pos &pos, int i,
                                    const mps::Mat<D> &F) const
{
  mps::Vec<D> mi, bi;
  for (int a = 0; a < D; a++) {
    mi.v[a] = m[i][a];
    bi.v[a] = b[i][a];
  }
  return mps::corrected_gradient<D>(F, mps::nonaffine_moment<D>(fam, pos, i, F, mi), bi);
}

template <int D> void MPSTransition::set_stress(int i, const mps::Mat<D> &P, double volume)
{
  for (int a = 0; a < D; a++) {
    double s = 0.0;
    for (int q = 0; q < D; q++) s += P.a[a][q] * b[i][q];
    beta[i][a] = volume * s;
  }
}

template <int D, bool VFLAG, class Fam, class Pos, class Skip>
void MPSTransition::forces(const Fam &fam, const Pos &pos, double **f, Skip &&skip,
                           const MPSTally &tally)
{
  courier->forward({"transition stresses", beta, nullptr, 0, 3});
  mps::transition_forces<D, VFLAG>(
      static_cast<int>(near.size()), fam, pos, beta, c, f,
      [&](int i) { return near[i] && !skip(i); },
      [&](int i, const double *dx, const double *fij) { tally.pair_virial<D>(i, dx, fij); });
}

} // namespace LAMMPS_NS

#endif
