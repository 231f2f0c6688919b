// mps_coating: what a coating engineer reads off a LAMMPS `dump custom` text file of a cold-spray
// coating (bodies deposited onto a substrate): deposition efficiency, thickness, roughness,
// porosity and per-splat flattening. Exit status: 0 success, 2 usage or input error.
//
// Definitions (l0 = --spacing, ZS = --top, the substrate occupies z < ZS):
// - Bodies are molecules; --substrate MOL is the substrate. A body is deposited if the sum of its
//   --bonded column is > 0, or, without --bonded, if its centroid z is below --exit.
//   DE = deposited / arrived (--arrived, default the bodies present; 0 if none arrived).
// - Footprint: the box in x and y; positions on periodic (pp) lateral axes are wrapped into it.
//   z is never wrapped.
// - Height map: nx = max(1, round(Lx / C)) columns along x (same for y) of size Lx / nx.
//   h = max over the column's deposited-body atoms of z + l0/2; a column without one has
//   h = max(ZS, max over its substrate atoms of z + l0/2), or ZS if it has none either.
// - Thickness t = mean h - ZS; Ra = mean |h - mean h|; Rq = rms (h - mean h).
// - Porosity: voxels of edge Lx / max(1, round(Lx / V)) (same for y) by V in z, in each column
//   from ZS up: a voxel counts if its centre z is in [ZS, h) of the column holding its centre.
//   It is solid if its centre is within R of a substrate or deposited-body atom (minimum
//   image); porosity = empty / counted voxels (0 if none counted).
// - Splat (deposited body of N atoms): D0 = (6 N l0^3 / pi)^(1/3), width = (dx + dy) / 2 + l0,
//   height = dz + l0, flattening = width / D0. dz and the extent along a non-periodic lateral
//   axis are max - min. On a periodic lateral axis of length L the body's wrapped coordinates
//   are sorted and the largest gap between consecutive ones, the wrap-around gap (smallest + L -
//   largest) included, is taken as empty: the body occupies the rest, so its extent is L minus
//   that gap. This equals the minimum-image extent for a body narrower than L/2 and stays right
//   for a wider one (a splat of flattening ~3 is 60 um wide in a 100 um box).

#include "dump_text.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace {

using namespace mps_dump;

constexpr int kOk = 0;
constexpr int kError = 2;
constexpr double kPi = 3.14159265358979323846;

const char *const kUsage =
    "usage: mps_coating --spacing L0 --top ZS [options] DUMP\n"
    "  --spacing L0      particle spacing l0 (required, > 0)\n"
    "  --top ZS          z of the substrate's initial top surface (required; substrate at z < ZS)\n"
    "  --substrate MOL   molecule ID of the substrate (default 0)\n"
    "  --bonded NAME     column of bonded contact pairs per atom: a body is deposited if its sum\n"
    "                    is > 0\n"
    "  --exit Z          without --bonded: a body is deposited if its centroid z is below Z\n"
    "  --arrived N       bodies that arrived, for DE = deposited / N (default: bodies present)\n"
    "  --cell C          height-map column size (default l0)\n"
    "  --voxel V         porosity voxel edge (default l0/2)\n"
    "  --probe R         a voxel is solid if its centre is within R of an atom (default 0.87 l0)\n"
    "  --frame last|all  analyse the last snapshot (default) or every snapshot\n"
    "  --series FILE     one line per analysed snapshot:\n"
    "                    step bodies deposited DE thickness Ra Rq porosity\n"
    "  --splats FILE     one line per deposited body of the last analysed snapshot:\n"
    "                    mol atoms D0 width height flattening\n"
    "definitions:\n"
    "  height map: round(Lx/C) x round(Ly/C) columns over the box (periodic axes wrapped);\n"
    "    h = max z + l0/2 over the column's deposited atoms, else max(ZS, same over its\n"
    "    substrate atoms), else ZS\n"
    "  thickness = mean h - ZS; Ra = mean |h - mean h|; Rq = rms(h - mean h)\n"
    "  porosity = empty / counted voxels; a voxel counts if its centre z is in [ZS, h) of its\n"
    "    column, and is solid if its centre is within R of a substrate or deposited atom\n"
    "  splat: D0 = (6 N l0^3/pi)^(1/3), width = (dx + dy)/2 + l0, height = dz + l0, flattening =\n"
    "    width / D0; dz and non-periodic extents are max - min; a periodic extent is L minus\n"
    "    the largest gap between the body's sorted wrapped coordinates, wrap-around included\n"
    "lengths are in the dump's units (metres for SI)\n"
    "exit status: 0 success, 2 usage or input error\n";

// The field must be the whole token and finite: positions feed floor() and cell indices.
bool to_finite(std::string_view field, double &value)
{
  return to_double(field, value) && std::isfinite(value);
}
struct Snapshot {
  long long step = 0;
  std::array<double, 3> lo{}, hi{};
  std::array<bool, 2> periodic{}; // x, y
  std::vector<long long> id, mol;
  std::vector<double> x, y, z, bonded;

  size_t natoms() const { return id.size(); }
};

// Reads one snapshot at a time, so that --frame all never holds more than one.
class DumpReader {
 public:
  DumpReader(const std::string &path, const std::string &bonded) : in_(path), bonded_(bonded) {}

  bool next(Snapshot &s)
  {
    std::string line;
    do {
      if (!in_.next(line)) {
        if (!frames_) in_.fail("no snapshots");
        return false;
      }
      // dump_modify units/time yes put these before the timestep.
      if (line == "ITEM: UNITS" || line == "ITEM: TIME") {
        in_.require("a value");
        line.clear();
      }
    } while (split(line).empty());
    if (line != "ITEM: TIMESTEP") in_.fail("expected 'ITEM: TIMESTEP', found '" + line + "'");
    s.step = require_int("timestep");
    expect_item("ITEM: NUMBER OF ATOMS");
    long long natoms = require_int("number of atoms");
    if (natoms < 0) in_.fail("negative number of atoms");
    if (natoms == 0) in_.fail("zero atoms");
    read_box(s);
    read_atoms(s, natoms);
    ++frames_;
    return true;
  }

 private:
  long long require_int(const char *what)
  {
    const std::string line = in_.require(what);
    auto fields = split(line);
    long long value = 0;
    if (fields.size() != 1 || !to_int(fields[0], value)) in_.fail(std::string("bad ") + what);
    return value;
  }

  std::string expect_item(std::string_view item)
  {
    std::string line = in_.require(std::string(item).c_str());
    if (!starts_with(line, item))
      in_.fail("expected '" + std::string(item) + "', found '" + line + "'");
    return line;
  }

  void read_box(Snapshot &s)
  {
    const std::string header = expect_item("ITEM: BOX BOUNDS");
    std::vector<std::string_view> flags;
    for (auto word :
         split(std::string_view(header).substr(std::string_view("ITEM: BOX BOUNDS").size()))) {
      // Restricted (xy xz yz) and general (abc origin) triclinic boxes.
      if (word == "xy" || word == "abc") in_.fail("triclinic box is not supported");
      flags.push_back(word);
    }
    for (int axis = 0; axis < 3; ++axis) {
      std::string bounds = in_.require("box bounds");
      auto fields = split(bounds);
      if (fields.size() != 2 || !to_finite(fields[0], s.lo[axis]) ||
          !to_finite(fields[1], s.hi[axis]))
        in_.fail("bad box bounds line '" + bounds + "'");
      if (axis < 2) {
        if (!(s.hi[axis] > s.lo[axis])) in_.fail("empty box along " + std::string(1, "xy"[axis]));
        // Dumps written without boundary flags: take the axis as non-periodic.
        s.periodic[axis] = flags.size() == 3 && flags[axis] == "pp";
      }
    }
  }

  void read_atoms(Snapshot &s, long long natoms)
  {
    const std::string header = expect_item("ITEM: ATOMS");
    std::vector<std::string> names;
    for (auto name : split(std::string_view(header).substr(std::string_view("ITEM: ATOMS").size())))
      names.emplace_back(name);
    auto column = [&](const std::string &name, const std::string &why) {
      auto it = std::find(names.begin(), names.end(), name);
      if (it == names.end()) in_.fail("no '" + name + "' column" + why + " in '" + header + "'");
      return static_cast<size_t>(it - names.begin());
    };
    auto has = [&](const char *name) {
      return std::find(names.begin(), names.end(), name) != names.end();
    };
    if (!has("x") && !has("xu")) in_.fail("no 'x' (or 'xu') column in '" + header + "'");
    const bool unwrapped = !has("x");
    const char *suffix = unwrapped ? "u" : "";
    const size_t cid = column("id", ""), cmol = column("mol", "");
    const size_t cx = column(std::string("x") + suffix, ""),
                 cy = column(std::string("y") + suffix, ""),
                 cz = column(std::string("z") + suffix, "");
    const size_t cbonded = bonded_.empty() ? 0 : column(bonded_, " (--bonded)");

    for (auto *v : {&s.x, &s.y, &s.z, &s.bonded}) v->clear();
    s.id.clear();
    s.mol.clear();
    for (long long row = 0; row < natoms; ++row) {
      std::string text = in_.require("an atom row");
      auto fields = split(text);
      if (fields.size() != names.size())
        in_.fail("expected " + std::to_string(names.size()) + " values, found " +
                 std::to_string(fields.size()));
      auto integer = [&](size_t c) {
        long long v = 0;
        if (!to_int(fields[c], v))
          in_.fail(names[c] + ": not an integer: '" + std::string(fields[c]) + "'");
        return v;
      };
      auto number = [&](size_t c) {
        double v = 0;
        if (!to_finite(fields[c], v))
          in_.fail(names[c] + ": not a number: '" + std::string(fields[c]) + "'");
        return v;
      };
      s.id.push_back(integer(cid));
      s.mol.push_back(integer(cmol));
      s.x.push_back(number(cx));
      s.y.push_back(number(cy));
      s.z.push_back(number(cz));
      s.bonded.push_back(bonded_.empty() ? 0.0 : number(cbonded));
    }
  }

  LineReader in_;
  std::string bonded_;
  int frames_ = 0;
};

struct Options {
  std::string dump;
  double spacing = 0, top = 0;
  long long substrate = 0;
  std::string bonded;
  std::optional<double> exit_z, cell, voxel, probe;
  std::optional<long long> arrived;
  bool all_frames = false;
  std::string series, splats;
};

// A regular grid along one axis: height-map columns, voxels, or the atom bins.
struct Axis {
  double lo = 0, len = 0, size = 1;
  int n = 1;
  bool periodic = false;

  int cell(double v) const
  {
    double i = std::floor((v - lo) / size);
    return static_cast<int>(std::clamp(i, 0.0, static_cast<double>(n - 1)));
  }
  double centre(int i) const { return lo + (i + 0.5) * size; }
  // Into [lo, lo + len) on a periodic axis: a tiny negative remainder plus len, or lo plus a
  // remainder just under len, can round to lo + len.
  double wrap(double v) const
  {
    if (!periodic) return v;
    double w = std::fmod(v - lo, len);
    if (w < 0) w += len;
    double r = lo + w;
    return r < lo + len ? r : lo;
  }
  double separation(double d) const { return periodic ? d - len * std::round(d / len) : d; }
};

Axis grid(double lo, double len, double target, bool periodic)
{
  Axis a;
  a.lo = lo;
  a.len = len;
  a.periodic = periodic;
  a.n = static_cast<int>(std::max(1.0, std::round(len / target)));
  a.size = len / a.n;
  return a;
}

// Atoms binned in cells of edge >= R, so that a voxel looks at its 27 neighbouring cells only.
class Bins {
 public:
  Bins(const std::vector<std::array<double, 3>> &atoms, const std::array<Axis, 2> &lateral,
       double r)
      : atoms_(atoms), r2_(r * r)
  {
    for (int d = 0; d < 2; ++d) {
      axis_[d] = lateral[d];
      axis_[d].n = static_cast<int>(std::clamp(std::floor(axis_[d].len / r), 1.0, 1e6));
    }
    double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
    for (const auto &a : atoms) {
      zmin = std::min(zmin, a[2]);
      zmax = std::max(zmax, a[2]);
    }
    axis_[2].lo = atoms.empty() ? 0 : zmin;
    axis_[2].len = atoms.empty() ? 0 : zmax - zmin;
    axis_[2].n = static_cast<int>(std::clamp(std::floor(axis_[2].len / r), 1.0, 1e6));
    // A tiny probe must not make more cells than atoms; larger cells stay correct.
    const double max_cells = std::max(64.0, 2.0 * atoms.size());
    while (1.0 * axis_[0].n * axis_[1].n * axis_[2].n > max_cells) {
      Axis &widest = *std::max_element(axis_.begin(), axis_.end(),
                                       [](const Axis &a, const Axis &b) { return a.n < b.n; });
      widest.n = std::max(1, widest.n / 2);
    }
    for (auto &a : axis_) a.size = a.periodic ? a.len / a.n : std::max(a.len / a.n, r);

    std::vector<size_t> cell_of(atoms.size());
    first_.assign(static_cast<size_t>(axis_[0].n) * axis_[1].n * axis_[2].n + 1, 0);
    for (size_t i = 0; i < atoms.size(); ++i) {
      cell_of[i] =
          index(axis_[0].cell(atoms[i][0]), axis_[1].cell(atoms[i][1]), axis_[2].cell(atoms[i][2]));
      ++first_[cell_of[i] + 1];
    }
    for (size_t c = 1; c < first_.size(); ++c) first_[c] += first_[c - 1];
    order_.resize(atoms.size());
    std::vector<size_t> fill(first_.begin(), first_.end() - 1);
    for (size_t i = 0; i < atoms.size(); ++i) order_[fill[cell_of[i]]++] = i;
  }

  bool any_within(const std::array<double, 3> &p) const
  {
    std::array<Near, 3> near;
    for (int d = 0; d < 3; ++d) near[d] = neighbours(axis_[d], p[d]);
    for (int k = 0; k < near[2].count; ++k)
      for (int j = 0; j < near[1].count; ++j)
        for (int i = 0; i < near[0].count; ++i) {
          size_t c = index(near[0].cell[i], near[1].cell[j], near[2].cell[k]);
          for (size_t n = first_[c]; n < first_[c + 1]; ++n) {
            const auto &a = atoms_[order_[n]];
            double dx = axis_[0].separation(p[0] - a[0]), dy = axis_[1].separation(p[1] - a[1]);
            double dz = p[2] - a[2];
            if (dx * dx + dy * dy + dz * dz <= r2_) return true;
          }
        }
    return false;
  }

 private:
  size_t index(int i, int j, int k) const
  {
    return (static_cast<size_t>(k) * axis_[1].n + j) * axis_[0].n + i;
  }

  struct Near {
    std::array<int, 3> cell{};
    int count = 0;
  };

  // Cells that can hold an atom within R of v (cell edges are >= R; fewer than 3 periodic
  // cells are all neighbours).
  static Near neighbours(const Axis &a, double v)
  {
    Near out;
    if (a.periodic && a.n < 3) {
      for (int i = 0; i < a.n; ++i) out.cell[out.count++] = i;
    } else if (a.periodic) {
      int i = a.cell(v);
      out.cell = {(i + a.n - 1) % a.n, i, (i + 1) % a.n};
      out.count = 3;
    } else {
      int i = static_cast<int>(std::clamp(std::floor((v - a.lo) / a.size), -2.0, a.n + 1.0));
      for (int c = i - 1; c <= i + 1; ++c)
        if (c >= 0 && c < a.n) out.cell[out.count++] = c;
    }
    return out;
  }

  const std::vector<std::array<double, 3>> &atoms_;
  double r2_;
  std::array<Axis, 3> axis_;
  std::vector<size_t> first_, order_;
};

struct Splat {
  long long mol;
  size_t atoms;
  double d0, width, height, flattening;
};

struct Result {
  long long step = 0;
  size_t atoms = 0, bodies = 0, deposited = 0;
  long long arrived = 0;
  double de = 0;
  std::array<Axis, 2> columns, voxels;
  double voxel_z = 0, probe = 0;
  double thickness = 0, ra = 0, rq = 0;
  size_t counted = 0, empty = 0;
  double porosity = 0;
  std::vector<Splat> splats;
};

// A body's extent along one axis from its coordinates (sorted in place). On a periodic axis they
// are wrapped and the largest gap between neighbours, the wrap-around gap from the largest back
// to the smallest + L included, is where the body is not: it occupies the complement, from just
// after the gap round to just before it, so the extent is L minus the gap. The wrap-around gap
// wins ties, so a body that does not cross the boundary gets exactly max - min.
double extent(std::vector<double> &v, const Axis &a)
{
  if (a.periodic)
    for (double &c : v) c = a.wrap(c);
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  if (!a.periodic || n < 2) return v.back() - v.front();
  double gap = v.front() + a.len - v.back(), span = v.back() - v.front();
  for (size_t k = 0; k + 1 < n; ++k)
    if (v[k + 1] - v[k] > gap) {
      gap = v[k + 1] - v[k];
      // Unwrapped, the body runs from v[k + 1] up to v[k] + L.
      span = v[k] + a.len - v[k + 1];
    }
  return span;
}

Splat splat_of(const Snapshot &s, long long mol, const std::vector<size_t> &atoms,
               const std::array<Axis, 2> &box, double l0)
{
  std::array<std::vector<double>, 3> c;
  for (auto &v : c) v.reserve(atoms.size());
  for (size_t i : atoms) {
    c[0].push_back(s.x[i]);
    c[1].push_back(s.y[i]);
    c[2].push_back(s.z[i]);
  }
  const Axis z; // z is never wrapped
  Splat sp{mol, atoms.size(), std::cbrt(6.0 * atoms.size() * l0 * l0 * l0 / kPi), 0, 0, 0};
  sp.width = 0.5 * (extent(c[0], box[0]) + extent(c[1], box[1])) + l0;
  sp.height = extent(c[2], z) + l0;
  sp.flattening = sp.width / sp.d0;
  return sp;
}

Result analyse(const Snapshot &s, const Options &opt)
{
  const double l0 = opt.spacing, zs = opt.top;
  Result r;
  r.step = s.step;
  r.atoms = s.natoms();
  std::array<Axis, 2> box;
  for (int d = 0; d < 2; ++d) {
    box[d] = grid(s.lo[d], s.hi[d] - s.lo[d], s.hi[d] - s.lo[d], s.periodic[d]);
    r.columns[d] = grid(s.lo[d], box[d].len, opt.cell.value_or(l0), s.periodic[d]);
    r.voxels[d] = grid(s.lo[d], box[d].len, opt.voxel.value_or(0.5 * l0), s.periodic[d]);
  }
  r.voxel_z = opt.voxel.value_or(0.5 * l0);
  r.probe = opt.probe.value_or(0.87 * l0);

  // Bodies by molecule.
  std::map<long long, std::vector<size_t>> bodies;
  for (size_t i = 0; i < s.natoms(); ++i)
    if (s.mol[i] != opt.substrate) bodies[s.mol[i]].push_back(i);
  r.bodies = bodies.size();

  std::vector<std::array<double, 3>> solid; // wrapped positions of substrate and deposited atoms
  const size_t ncolumns = static_cast<size_t>(r.columns[0].n) * r.columns[1].n;
  std::vector<double> top_deposited(ncolumns, -std::numeric_limits<double>::infinity());
  std::vector<double> top_substrate = top_deposited;
  auto add = [&](size_t i, std::vector<double> &top) {
    std::array<double, 3> p = {box[0].wrap(s.x[i]), box[1].wrap(s.y[i]), s.z[i]};
    size_t c =
        static_cast<size_t>(r.columns[1].cell(p[1])) * r.columns[0].n + r.columns[0].cell(p[0]);
    top[c] = std::max(top[c], p[2] + 0.5 * l0);
    solid.push_back(p);
  };
  for (size_t i = 0; i < s.natoms(); ++i)
    if (s.mol[i] == opt.substrate) add(i, top_substrate);
  for (const auto &[mol, atoms] : bodies) {
    double bonded = 0, zsum = 0;
    for (size_t i : atoms) {
      bonded += s.bonded[i];
      zsum += s.z[i];
    }
    bool deposited = opt.bonded.empty() ? zsum / atoms.size() < *opt.exit_z : bonded > 0;
    if (!deposited) continue;
    ++r.deposited;
    for (size_t i : atoms) add(i, top_deposited);
    r.splats.push_back(splat_of(s, mol, atoms, box, l0));
  }
  r.arrived = opt.arrived.value_or(static_cast<long long>(r.bodies));
  if (r.arrived < static_cast<long long>(r.deposited))
    throw InputError("--arrived " + std::to_string(r.arrived) + " is less than the " +
                     std::to_string(r.deposited) + " bodies deposited at step " +
                     std::to_string(s.step));
  r.de = r.arrived ? static_cast<double>(r.deposited) / r.arrived : 0.0;

  std::vector<double> h(ncolumns);
  for (size_t c = 0; c < ncolumns; ++c)
    h[c] = std::isfinite(top_deposited[c]) ? top_deposited[c] : std::max(zs, top_substrate[c]);
  // Heights taken relative to the first column, so that a flat surface has Ra = Rq = 0 exactly.
  double mean = 0;
  for (double v : h) mean += v - h[0];
  mean /= ncolumns;
  for (double v : h) {
    r.ra += std::fabs(v - h[0] - mean);
    r.rq += (v - h[0] - mean) * (v - h[0] - mean);
  }
  r.thickness = h[0] - zs + mean;
  r.ra /= ncolumns;
  r.rq = std::sqrt(r.rq / ncolumns);

  const Bins bins(solid, box, r.probe);
  for (int j = 0; j < r.voxels[1].n; ++j)
    for (int i = 0; i < r.voxels[0].n; ++i) {
      std::array<double, 3> p = {r.voxels[0].centre(i), r.voxels[1].centre(j), 0};
      double top = h[static_cast<size_t>(r.columns[1].cell(p[1])) * r.columns[0].n +
                     r.columns[0].cell(p[0])];
      for (int k = 0; (p[2] = zs + (k + 0.5) * r.voxel_z) < top; ++k) {
        ++r.counted;
        if (!bins.any_within(p)) ++r.empty;
      }
    }
  r.porosity = r.counted ? static_cast<double>(r.empty) / r.counted : 0.0;
  return r;
}

void print_summary(const Result &r)
{
  const Axis &cx = r.columns[0], &cy = r.columns[1];
  const char *periodic = cx.periodic ? (cy.periodic ? "periodic x y" : "periodic x")
                                     : (cy.periodic ? "periodic y" : "not periodic");
  std::printf("mps_coating: step %lld, %zu atoms, box %.6g x %.6g (%s)\n", r.step, r.atoms, cx.len,
              cy.len, periodic);
  std::printf("bodies present %zu, deposited %zu, arrived %lld\n", r.bodies, r.deposited,
              r.arrived);
  std::printf("deposition efficiency %.4f\n", r.de);
  std::printf("thickness %.6g m (mean column height above the substrate top, %d x %d columns of "
              "%.6g x %.6g m)\n",
              r.thickness, cx.n, cy.n, cx.size, cy.size);
  std::printf("roughness Ra %.6g m Rq %.6g m\n", r.ra, r.rq);
  std::printf("porosity %.4f (voxel %.6g x %.6g x %.6g m, probe %.6g m, %zu of %zu voxels under "
              "the surface empty)\n",
              r.porosity, r.voxels[0].size, r.voxels[1].size, r.voxel_z, r.probe, r.empty,
              r.counted);
  if (r.splats.empty()) {
    std::printf("flattening none (0 splats)\n");
    return;
  }
  double sum = 0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto &sp : r.splats) {
    sum += sp.flattening;
    lo = std::min(lo, sp.flattening);
    hi = std::max(hi, sp.flattening);
  }
  std::printf("flattening mean %.4f min %.4f max %.4f (%zu splats)\n", sum / r.splats.size(), lo,
              hi, r.splats.size());
}

double parse_number(const std::string &text, const std::string &option, bool positive)
{
  double v = 0;
  if (!to_finite(text, v) || (positive && !(v > 0)))
    throw InputError(option + ": expected a " + (positive ? "positive " : "") + "number, got '" +
                     text + "'");
  return v;
}

Options parse_options(int argc, char **argv)
{
  Options opt;
  std::optional<double> spacing, top;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    std::string value;
    bool has_value = false;
    if (starts_with(arg, "--") && arg.find('=') != std::string::npos) {
      value = arg.substr(arg.find('=') + 1);
      arg = arg.substr(0, arg.find('='));
      has_value = true;
    }
    auto take_value = [&]() {
      if (has_value) return value;
      if (i + 1 >= argc) throw InputError(arg + ": missing value");
      return std::string(argv[++i]);
    };
    auto take_integer = [&]() {
      std::string text = take_value();
      long long v = 0;
      if (!to_int(text, v)) throw InputError(arg + ": expected an integer, got '" + text + "'");
      return v;
    };
    if (arg == "-h" || arg == "--help") {
      std::fputs(kUsage, stdout);
      std::exit(kOk);
    } else if (arg == "--spacing") {
      spacing = parse_number(take_value(), arg, true);
    } else if (arg == "--top") {
      top = parse_number(take_value(), arg, false);
    } else if (arg == "--substrate") {
      opt.substrate = take_integer();
    } else if (arg == "--bonded") {
      opt.bonded = take_value();
      if (opt.bonded.empty()) throw InputError("--bonded: empty column name");
    } else if (arg == "--exit") {
      opt.exit_z = parse_number(take_value(), arg, false);
    } else if (arg == "--arrived") {
      opt.arrived = take_integer();
      if (*opt.arrived < 0) throw InputError("--arrived: expected a count >= 0");
    } else if (arg == "--cell") {
      opt.cell = parse_number(take_value(), arg, true);
    } else if (arg == "--voxel") {
      opt.voxel = parse_number(take_value(), arg, true);
    } else if (arg == "--probe") {
      opt.probe = parse_number(take_value(), arg, true);
    } else if (arg == "--frame") {
      std::string which = take_value();
      if (which != "last" && which != "all")
        throw InputError("--frame: expected last or all, got '" + which + "'");
      opt.all_frames = which == "all";
    } else if (arg == "--series") {
      opt.series = take_value();
    } else if (arg == "--splats") {
      opt.splats = take_value();
    } else if (starts_with(arg, "-") && arg.size() > 1) {
      throw InputError("unknown option " + arg);
    } else {
      positional.push_back(arg);
    }
  }
  if (!spacing) throw InputError("--spacing L0 is required");
  if (!top) throw InputError("--top ZS is required");
  if (opt.bonded.empty() && !opt.exit_z)
    throw InputError("--bonded NAME or --exit Z is required to tell deposited bodies");
  if (positional.size() != 1) throw InputError("expected one dump file");
  opt.spacing = *spacing;
  opt.top = *top;
  opt.dump = positional[0];
  return opt;
}

// Output files are opened before the dump is read so that a bad path fails fast.
FILE *open_output(const std::string &path)
{
  if (path.empty()) return nullptr;
  FILE *f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError(path + ": cannot write");
  return f;
}

int run(const Options &opt)
{
  FILE *series = open_output(opt.series);
  FILE *splats = open_output(opt.splats);
  if (series)
    std::fprintf(series, "# step bodies deposited DE thickness[m] Ra[m] Rq[m] porosity\n");
  DumpReader reader(opt.dump, opt.bonded);
  Snapshot s, last;
  Result result;
  size_t analysed = 0;
  auto report = [&](const Snapshot &snap) {
    result = analyse(snap, opt);
    if (analysed++) std::printf("\n");
    print_summary(result);
    if (series)
      std::fprintf(series, "%lld %zu %zu %.6g %.6g %.6g %.6g %.6g\n", result.step, result.bodies,
                   result.deposited, result.de, result.thickness, result.ra, result.rq,
                   result.porosity);
  };
  while (reader.next(s)) {
    if (opt.all_frames)
      report(s);
    else
      std::swap(s, last);
  }
  if (!opt.all_frames) report(last);
  if (series) {
    std::fclose(series);
    std::printf("series: %zu snapshot%s written to %s\n", analysed, analysed == 1 ? "" : "s",
                opt.series.c_str());
  }
  if (splats) {
    std::fprintf(splats, "# step %lld: mol atoms D0[m] width[m] height[m] flattening\n",
                 result.step);
    for (const auto &sp : result.splats)
      std::fprintf(splats, "%lld %zu %.6g %.6g %.6g %.6g\n", sp.mol, sp.atoms, sp.d0, sp.width,
                   sp.height, sp.flattening);
    std::fclose(splats);
    std::printf("splats: %zu bodies of step %lld written to %s\n", result.splats.size(),
                result.step, opt.splats.c_str());
  }
  return kOk;
}

} // namespace

int main(int argc, char **argv)
{
  try {
    return run(parse_options(argc, argv));
  } catch (const std::exception &e) {
    std::fflush(stdout);
    std::fprintf(stderr, "mps_coating: ERROR: %s\n", e.what());
    return kError;
  }
}
