// Fixture and helpers of the style tests: a LAMMPS instance on MPI_COMM_WORLD with the plugin,
// blocks of particles, and per-atom data gathered by atom ID onto every rank (so that every
// rank makes the same assertions and takes the same path through the collective calls).
#pragma once

#include "exceptions.h"
#include "lammps.h"
#include "lmptype.h"

#include <mpi.h>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

#include <array>
#include <string>
#include <vector>

namespace mpstest {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<Vec3, 3>;

// potentials/copper.mps, material Cu_OFHC, and the lattice spacing of every block
constexpr double E_CU = 124e9, NU_CU = 0.34, RHO_CU = 8960.0, L0 = 1e-3;

// Lame constants of the law the pair style uses for a kinematics (plane_stress: lambda*).
struct Lame {
  double lambda, mu;
};
Lame copper_lame(const std::string &kinematics);

std::string num(double v); // text of v that reads back exactly, for commands

int rank();
int nprocs();

// A path in the temporary folder, the same on every rank and unique to this process group.
std::string temp_path(const std::string &stem);
void write_text_file(const std::string &path, const std::string &text); // rank 0, then barrier
std::string read_text_file(const std::string &path); // read on rank 0, broadcast ("" if absent)
void remove_file(const std::string &path);

Mat3 multiply(const Mat3 &A, const Mat3 &B);
Mat3 transpose(const Mat3 &A);
Vec3 apply(const Mat3 &A, const Vec3 &x);
double norm(const Vec3 &v);
double max_norm(const std::vector<Vec3> &v);
double max_abs_difference(const std::vector<Vec3> &a, const std::vector<Vec3> &b);

class MPSStyleTest : public ::testing::Test {
 protected:
  void SetUp() override { open(); }
  void TearDown() override;

  // A fresh instance ("-log <logfile> -screen none"); the previous one, if any, is deleted.
  // open_on: on another communicator (MPI_COMM_SELF: each rank runs the deck on its own, to
  // compare with the instance on all ranks); its commands must not use the collective helpers
  // (make_block, material_file, positions, ...), which act on MPI_COMM_WORLD.
  void open(const std::string &logfile = "none");
  void open_on(MPI_Comm comm, const std::string &logfile = "none");
  void close();

  void command(const std::string &line);
  void commands(const std::vector<std::string> &lines);
  void load_plugin();
  // LAMMPS 12Jun2025 and later keep loaded plugins across `clear` and new instances (and
  // restore them there); earlier versions unload them. close() unloads them in both, so that
  // every test starts without the plugin.
  static constexpr int PLUGINS_PERSIST_SINCE = 20250612;
  bool plugins_persist() const;
  static std::string copper(); // "<potentials>/copper.mps Cu_OFHC"

  // (nx+1) x (ny+1) square lattice (2D) or (nx+1) x (ny+1) x (nz+1) cubic lattice (3D) of
  // copper particles with spacing L0 at (i, j, k) L0, IDs in lattice order; no pair style yet.
  void make_2d_block(int nx, int ny, const std::string &boundary = "s s p");
  void make_3d_block(int nx, int ny, int nz, const std::string &boundary = "s s s");
  void make_block(int dim, int nx, int ny, int nz, const std::string &boundary);
  // the data file of such a block (written on rank 0, kept until the test ends), and the
  // commands that read it into the instance (collective on the instance's ranks only)
  std::string block_data(int dim, int nx, int ny, int nz);
  void read_block(const std::string &data, int dim, const std::string &boundary);
  // options of the blocks made after they are set
  std::string units = "si";
  bool atom_map = true; // atom_modify map array
  int ntypes = 1;       // all atoms have type 1, every type has the mass of a copper particle

  // pair_style mps/elastoplastic <args> and pair_coeff * * with copper
  void set_pair(const std::string &args);
  // a material file in the temporary folder with this text, removed when the test ends
  std::string material_file(const std::string &stem, const std::string &text);

  int dimension() const;
  LAMMPS_NS::bigint natoms() const;
  double force_scale() const;  // E l0^(d-1): the force of a unit strain on one particle
  double energy_scale() const; // E V: the energy of a unit strain in one particle

  // Per-atom data indexed by atom ID - 1, identical on every rank.
  std::vector<Vec3> positions() const;
  std::vector<Vec3> forces() const;
  std::vector<std::vector<double>> peratom(const std::string &compute_id);

  // Equal-style expression, e.g. "pe" or "v_etotal".
  double evaluate(const std::string &expr);
  // x -> G x for every atom (no run: follow with "run 0").
  void map_positions(const Mat3 &G);
  // IDs - 1 of the atoms of reference configuration x0 farther than margin from every
  // non-periodic face of its bounding box
  std::vector<int> interior(const std::vector<Vec3> &x0, double margin) const;

  LAMMPS_NS::LAMMPS *lmp = nullptr;

 private:
  std::vector<std::string> temporary_files;
};

} // namespace mpstest

// Run the statements, which must throw a LAMMPS error whose message matches the regex.
#define EXPECT_LAMMPS_ERROR(regex, ...)                                                            \
  do {                                                                                             \
    std::string mesg_;                                                                             \
    bool thrown_ = false;                                                                          \
    try {                                                                                          \
      __VA_ARGS__;                                                                                 \
    } catch (LAMMPS_NS::LAMMPSException & e_) {                                                    \
      thrown_ = true;                                                                              \
      mesg_ = e_.what();                                                                           \
    }                                                                                              \
    EXPECT_TRUE(thrown_) << "no error raised, expected one matching: " << (regex);                 \
    if (thrown_) {                                                                                 \
      EXPECT_THAT(mesg_, ::testing::ContainsRegex(regex));                                         \
    }                                                                                              \
  } while (0)
