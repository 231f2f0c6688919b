#include "mps_fixture.h"

#include "atom.h"
#include "compute.h"
#include "domain.h"
#include "input.h"
#include "library.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mpi.h>
#include <sstream>
#include <unistd.h>

using LAMMPS_NS::bigint;
using LAMMPS_NS::LAMMPS;

namespace mpstest {

Lame copper_lame(const std::string &kinematics)
{
  const double mu = E_CU / (2.0 * (1.0 + NU_CU));
  const double lambda = kinematics == "plane_stress"
                            ? NU_CU * E_CU / ((1.0 + NU_CU) * (1.0 - NU_CU))
                            : NU_CU * E_CU / ((1.0 + NU_CU) * (1.0 - 2.0 * NU_CU));
  return {lambda, mu};
}

int rank()
{
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me;
}

int nprocs()
{
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

std::string temp_path(const std::string &stem)
{
  static int counter = 0;
  long pid = static_cast<long>(getpid());
  MPI_Bcast(&pid, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  const auto dir = std::filesystem::temp_directory_path();
  return (dir /
          ("mps_styles_" + std::to_string(pid) + "_" + std::to_string(counter++) + "_" + stem))
      .string();
}

void write_text_file(const std::string &path, const std::string &text)
{
  if (rank() == 0) std::ofstream(path) << text;
  MPI_Barrier(MPI_COMM_WORLD);
}

std::string read_text_file(const std::string &path)
{
  std::string text;
  if (rank() == 0) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  int len = static_cast<int>(text.size());
  MPI_Bcast(&len, 1, MPI_INT, 0, MPI_COMM_WORLD);
  text.resize(len);
  MPI_Bcast(text.data(), len, MPI_CHAR, 0, MPI_COMM_WORLD);
  return text;
}

void remove_file(const std::string &path)
{
  MPI_Barrier(MPI_COMM_WORLD);
  if (rank() == 0) std::remove(path.c_str());
}

Mat3 multiply(const Mat3 &A, const Mat3 &B)
{
  Mat3 C{};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      for (int k = 0; k < 3; k++) C[i][j] += A[i][k] * B[k][j];
  return C;
}

Mat3 transpose(const Mat3 &A)
{
  Mat3 T{};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) T[i][j] = A[j][i];
  return T;
}

Vec3 apply(const Mat3 &A, const Vec3 &x)
{
  Vec3 y{};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) y[i] += A[i][j] * x[j];
  return y;
}

double norm(const Vec3 &v)
{
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

double max_norm(const std::vector<Vec3> &v)
{
  double m = 0.0;
  for (const auto &a : v) m = std::max(m, norm(a));
  return m;
}

double max_abs_difference(const std::vector<Vec3> &a, const std::vector<Vec3> &b)
{
  if (a.size() != b.size()) return INFINITY;
  double m = 0.0;
  for (size_t i = 0; i < a.size(); i++)
    for (int k = 0; k < 3; k++) m = std::max(m, std::fabs(a[i][k] - b[i][k]));
  return m;
}

std::string num(double v)
{
  char buf[32];
  snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

/* ---------------------------------------------------------------------- */

void MPSStyleTest::open(const std::string &logfile)
{
  open_on(MPI_COMM_WORLD, logfile);
}

void MPSStyleTest::open_on(MPI_Comm comm, const std::string &logfile)
{
  close();
  LAMMPS::argv args = {"test_mps_styles", "-log", logfile,  "-echo", "none",
                       "-screen",         "none", "-nocite"};
  lmp = new LAMMPS(args, comm);
}

void MPSStyleTest::close()
{
  if (lmp) command("plugin clear");
  delete lmp;
  lmp = nullptr;
}

void MPSStyleTest::command(const std::string &line)
{
  lmp->input->one(line);
}

void MPSStyleTest::commands(const std::vector<std::string> &lines)
{
  for (const auto &line : lines) command(line);
}

bool MPSStyleTest::plugins_persist() const
{
  return lammps_version(lmp) >= PLUGINS_PERSIST_SINCE;
}

void MPSStyleTest::load_plugin()
{
  command("plugin load " MPS_PLUGIN_PATH);
}

std::string MPSStyleTest::copper()
{
  return MPS_POTENTIALS_DIR "/copper.mps Cu_OFHC";
}

// The block is read from a data file with IDs in lattice order (x fastest), so that the IDs,
// and with them the order of every family sum, do not depend on the domain decomposition.
// (create_atoms numbers atoms by rank, and reset_atoms id sort yes is not decomposition
// independent either: ResetAtomsID::sort() widens the bounding box of a rank whose atoms lie in
// one plane by 0.5 length units before reducing it, which changes the bins.)
void MPSStyleTest::make_block(int dim, int nx, int ny, int nz, const std::string &boundary)
{
  const std::string data = block_data(dim, nx, ny, nz);
  read_block(data, dim, boundary);
  remove_file(data);
  temporary_files.pop_back();
}

std::string MPSStyleTest::block_data(int dim, int nx, int ny, int nz)
{
  const int mx = nx + 1, my = ny + 1, mz = dim == 2 ? 1 : nz + 1;
  std::string text = "LAMMPS data file: block of the mps style tests\n\n";
  text += std::to_string(mx * my * mz) + " atoms\n" + std::to_string(ntypes) + " atom types\n\n";
  text += "0 " + num(nx * L0) + " xlo xhi\n0 " + num(ny * L0) + " ylo yhi\n";
  text += dim == 2 ? num(-0.5 * L0) + " " + num(0.5 * L0) + " zlo zhi\n"
                   : "0 " + num(nz * L0) + " zlo zhi\n";
  text += "\nMasses\n\n";
  for (int t = 1; t <= ntypes; t++)
    text += std::to_string(t) + " " + num(RHO_CU * std::pow(L0, dim)) + "\n";
  text += "\nAtoms # atomic\n\n";
  int id = 0;
  for (int k = 0; k < mz; k++)
    for (int j = 0; j < my; j++)
      for (int i = 0; i < mx; i++)
        text += std::to_string(++id) + " 1 " + num(i * L0) + " " + num(j * L0) + " " + num(k * L0) +
                "\n";
  temporary_files.push_back(temp_path("block.data"));
  write_text_file(temporary_files.back(), text);
  return temporary_files.back();
}

void MPSStyleTest::read_block(const std::string &data, int dim, const std::string &boundary)
{
  commands({"units " + units, "dimension " + std::to_string(dim), "boundary " + boundary,
            "atom_style atomic"});
  if (atom_map) command("atom_modify map array");
  command("read_data " + data);
}

void MPSStyleTest::make_2d_block(int nx, int ny, const std::string &boundary)
{
  make_block(2, nx, ny, 0, boundary);
}

void MPSStyleTest::make_3d_block(int nx, int ny, int nz, const std::string &boundary)
{
  make_block(3, nx, ny, nz, boundary);
}

void MPSStyleTest::TearDown()
{
  close();
  for (const auto &f : temporary_files) remove_file(f);
  temporary_files.clear();
}

std::string MPSStyleTest::material_file(const std::string &stem, const std::string &text)
{
  temporary_files.push_back(temp_path(stem));
  write_text_file(temporary_files.back(), text);
  return temporary_files.back();
}

void MPSStyleTest::set_pair(const std::string &args)
{
  command("pair_style mps/elastoplastic " + args);
  command("pair_coeff * * " + copper());
}

int MPSStyleTest::dimension() const
{
  return lmp->domain->dimension;
}

bigint MPSStyleTest::natoms() const
{
  return lmp->atom->natoms;
}

double MPSStyleTest::force_scale() const
{
  return E_CU * std::pow(L0, dimension() - 1);
}

double MPSStyleTest::energy_scale() const
{
  return E_CU * std::pow(L0, dimension());
}

// Gather ncol values per atom, by ID, onto every rank.
template <typename Get> static std::vector<double> gather(LAMMPS *lmp, int ncol, Get get)
{
  const auto n = static_cast<size_t>(lmp->atom->natoms);
  std::vector<double> all(n * ncol, 0.0);
  for (int i = 0; i < lmp->atom->nlocal; i++) {
    const auto id = static_cast<size_t>(lmp->atom->tag[i]);
    if (id < 1 || id > n) continue; // IDs are 1..natoms in every test deck
    get(i, &all[(id - 1) * ncol]);
  }
  MPI_Allreduce(MPI_IN_PLACE, all.data(), static_cast<int>(all.size()), MPI_DOUBLE, MPI_SUM,
                lmp->world);
  return all;
}

static std::vector<Vec3> as_vectors(const std::vector<double> &flat)
{
  std::vector<Vec3> v(flat.size() / 3);
  for (size_t i = 0; i < v.size(); i++) v[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  return v;
}

std::vector<Vec3> MPSStyleTest::positions() const
{
  double **x = lmp->atom->x;
  return as_vectors(gather(lmp, 3, [x](int i, double *out) {
    for (int k = 0; k < 3; k++) out[k] = x[i][k];
  }));
}

std::vector<Vec3> MPSStyleTest::forces() const
{
  double **f = lmp->atom->f;
  return as_vectors(gather(lmp, 3, [f](int i, double *out) {
    for (int k = 0; k < 3; k++) out[k] = f[i][k];
  }));
}

std::vector<std::vector<double>> MPSStyleTest::peratom(const std::string &compute_id)
{
  auto *c = lmp->modify->get_compute_by_id(compute_id);
  if (!c || !c->peratom_flag) {
    ADD_FAILURE() << "no per-atom compute " << compute_id;
    return {};
  }
  if (c->invoked_peratom != lmp->update->ntimestep) c->compute_peratom();
  const int ncol = c->size_peratom_cols == 0 ? 1 : c->size_peratom_cols;
  auto flat = gather(lmp, ncol, [c, ncol](int i, double *out) {
    for (int k = 0; k < ncol; k++)
      out[k] = c->size_peratom_cols == 0 ? c->vector_atom[i] : c->array_atom[i][k];
  });
  std::vector<std::vector<double>> v(flat.size() / ncol);
  for (size_t i = 0; i < v.size(); i++) v[i].assign(&flat[i * ncol], &flat[(i + 1) * ncol]);
  return v;
}

double MPSStyleTest::evaluate(const std::string &expr)
{
  return lmp->input->variable->compute_equal(expr);
}

void MPSStyleTest::map_positions(const Mat3 &G)
{
  double **x = lmp->atom->x;
  for (int i = 0; i < lmp->atom->nlocal; i++) {
    const Vec3 y = apply(G, {x[i][0], x[i][1], x[i][2]});
    for (int k = 0; k < 3; k++) x[i][k] = y[k];
  }
}

std::vector<int> MPSStyleTest::interior(const std::vector<Vec3> &x0, double margin) const
{
  Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (const auto &p : x0)
    for (int k = 0; k < 3; k++) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  std::vector<int> ids;
  for (size_t i = 0; i < x0.size(); i++) {
    bool inside = true;
    for (int k = 0; k < dimension(); k++)
      if (!lmp->domain->periodicity[k])
        inside = inside && x0[i][k] - lo[k] > margin && hi[k] - x0[i][k] > margin;
    if (inside) ids.push_back(static_cast<int>(i));
  }
  return ids;
}

} // namespace mpstest
