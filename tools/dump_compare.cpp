// mps_dump_compare: compare two LAMMPS `dump custom` text files value by value, atoms matched by
// their id (row order depends on the rank count). Exit status: 0 match, 1 mismatch, 2 usage or
// input error.

#include "dump_text.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace {

using namespace mps_dump;

constexpr int kMatch = 0;
constexpr int kMismatch = 1;
constexpr int kError = 2;

const char *const kUsage =
    "usage: mps_dump_compare [options] REFERENCE TEST\n"
    "  --rtol X               relative tolerance (default 1e-9)\n"
    "  --atol X               absolute tolerance (default 0); a value passes if\n"
    "                         |test - ref| <= atol + rtol * |ref|\n"
    "  --col NAME:RTOL:ATOL   tolerances for one column (repeatable)\n"
    "  --columns a,b,c        compare only these columns (default: the reference's, except id)\n"
    "  --frame last|all|STEP  compare the last frames, all frames (default; timesteps must\n"
    "                         match pairwise) or the frames of timestep STEP\n"
    "exit status: 0 match, 1 mismatch, 2 usage or input error\n";

struct Frame {
  long long timestep = 0;
  std::vector<std::string> columns;
  std::vector<double> values; // row-major, one row per atom in file order, id column included
  std::vector<long long> ids;
  std::unordered_map<long long, size_t> row_of_id;

  size_t natoms() const { return ids.size(); }
  double value(size_t row, size_t col) const { return values[row * columns.size() + col]; }
  int column(const std::string &name) const
  {
    for (size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<int>(i);
    return -1;
  }
};

long long require_int(LineReader &in, const char *what)
{
  std::string line = in.require(what);
  auto fields = split(line);
  long long value = 0;
  if (fields.size() != 1 || !to_int(fields[0], value)) in.fail(std::string("bad ") + what);
  return value;
}

std::string expect_item(LineReader &in, std::string_view item)
{
  std::string line = in.require(std::string(item).c_str());
  if (!starts_with(line, item))
    in.fail("expected '" + std::string(item) + "', found '" + line + "'");
  return line;
}

std::vector<Frame> read_dump(const std::string &path)
{
  LineReader in(path);
  std::vector<Frame> frames;
  std::string line;
  while (in.next(line)) {
    if (split(line).empty()) continue;
    // dump_modify units/time yes put these before the timestep.
    if (line == "ITEM: UNITS" || line == "ITEM: TIME") {
      in.require("a value");
      continue;
    }
    if (line != "ITEM: TIMESTEP") in.fail("expected 'ITEM: TIMESTEP', found '" + line + "'");
    Frame f;
    f.timestep = require_int(in, "timestep");
    expect_item(in, "ITEM: NUMBER OF ATOMS");
    long long natoms = require_int(in, "number of atoms");
    if (natoms < 0) in.fail("negative number of atoms");
    expect_item(in, "ITEM: BOX BOUNDS");
    for (int i = 0; i < 3; ++i) {
      std::string bounds = in.require("box bounds");
      auto fields = split(bounds);
      double v = 0;
      bool ok = fields.size() >= 2 && fields.size() <= 4;
      for (auto field : fields) ok = ok && to_double(field, v);
      if (!ok) in.fail("bad box bounds line '" + bounds + "'");
    }
    const std::string header = expect_item(in, "ITEM: ATOMS");
    for (auto name : split(std::string_view(header).substr(std::string_view("ITEM: ATOMS").size())))
      f.columns.emplace_back(name);
    for (size_t i = 0; i < f.columns.size(); ++i)
      for (size_t j = 0; j < i; ++j)
        if (f.columns[i] == f.columns[j]) in.fail("column '" + f.columns[i] + "' appears twice");
    int id_col = f.column("id");
    if (id_col < 0) in.fail("no 'id' column");

    f.values.reserve(natoms * f.columns.size());
    for (long long row = 0; row < natoms; ++row) {
      std::string text = in.require("an atom row");
      auto fields = split(text);
      if (fields.size() != f.columns.size())
        in.fail("expected " + std::to_string(f.columns.size()) + " values, found " +
                std::to_string(fields.size()));
      for (auto field : fields) {
        double v = 0;
        if (!to_double(field, v)) in.fail("not a number: '" + std::string(field) + "'");
        f.values.push_back(v);
      }
      long long id = 0;
      if (!to_int(fields[id_col], id)) in.fail("bad atom id '" + std::string(fields[id_col]) + "'");
      if (!f.row_of_id.emplace(id, f.ids.size()).second)
        in.fail("atom id " + std::to_string(id) + " appears twice in this frame");
      f.ids.push_back(id);
    }
    frames.push_back(std::move(f));
  }
  if (frames.empty()) in.fail("no frames");
  return frames;
}

struct Tolerance {
  double rtol = 1e-9;
  double atol = 0.0;
};

struct Options {
  Tolerance tol;
  std::map<std::string, Tolerance> column_tol;
  std::vector<std::string> columns; // empty: the reference's columns except id
  enum class Frames { All, Last, Step } frames = Frames::All;
  long long step = 0;
  std::string reference, test;
};

double parse_tolerance(std::string_view text, const std::string &option)
{
  double v = 0;
  if (!to_double(text, v) || !(v >= 0) || std::isinf(v))
    throw InputError(option + ": expected a non-negative number, got '" + std::string(text) + "'");
  return v;
}

Options parse_options(int argc, char **argv)
{
  Options opt;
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
    if (arg == "-h" || arg == "--help") {
      std::fputs(kUsage, stdout);
      std::exit(kMatch);
    } else if (arg == "--rtol") {
      opt.tol.rtol = parse_tolerance(take_value(), arg);
    } else if (arg == "--atol") {
      opt.tol.atol = parse_tolerance(take_value(), arg);
    } else if (arg == "--col") {
      std::string spec = take_value();
      auto parts = split(spec, ':');
      if (parts.size() != 3 || parts[0].empty())
        throw InputError("--col: expected NAME:RTOL:ATOL, got '" + spec + "'");
      opt.column_tol[std::string(parts[0])] = {parse_tolerance(parts[1], "--col " + spec),
                                               parse_tolerance(parts[2], "--col " + spec)};
    } else if (arg == "--columns") {
      std::string list = take_value();
      for (auto name : split(list, ','))
        if (!name.empty()) opt.columns.emplace_back(name);
      if (opt.columns.empty()) throw InputError("--columns: empty list");
    } else if (arg == "--frame") {
      std::string which = take_value();
      if (which == "all") {
        opt.frames = Options::Frames::All;
      } else if (which == "last") {
        opt.frames = Options::Frames::Last;
      } else if (to_int(which, opt.step)) {
        opt.frames = Options::Frames::Step;
      } else {
        throw InputError("--frame: expected last, all or a timestep, got '" + which + "'");
      }
    } else if (starts_with(arg, "-") && arg.size() > 1) {
      throw InputError("unknown option " + arg);
    } else {
      positional.push_back(arg);
    }
  }
  if (positional.size() != 2) throw InputError("expected two files, REFERENCE and TEST");
  opt.reference = positional[0];
  opt.test = positional[1];
  return opt;
}

struct Worst {
  double excess = -1; // |t - r| / tolerance; infinite for non-finite values or zero tolerance
  long long timestep = 0, id = 0;
  std::string column;
  double ref = 0, test = 0, abs = 0, rel = 0, tol = 0;
};

struct ColumnStats {
  std::string name;
  double max_abs = 0, max_rel = 0;
};

class Comparison {
 public:
  explicit Comparison(const Options &opt) : opt_(opt)
  {
    for (const auto &name : opt.columns) stats_for(name);
  }

  // Compares one frame pair and prints its summary line; false if it does not match.
  bool compare(const Frame &ref, const Frame &test)
  {
    std::vector<std::string> names = opt_.columns;
    if (names.empty())
      for (const auto &name : ref.columns)
        if (name != "id") names.push_back(name);
    for (const auto &entry : opt_.column_tol)
      if (std::find(names.begin(), names.end(), entry.first) == names.end())
        throw InputError("--col " + entry.first + ": column is not compared");

    std::vector<std::string> problems;
    if (ref.timestep != test.timestep)
      problems.push_back("test timestep is " + std::to_string(test.timestep));
    if (ref.natoms() != test.natoms())
      problems.push_back("atom count differs (reference " + std::to_string(ref.natoms()) +
                         ", test " + std::to_string(test.natoms()) + ")");
    list_missing(ref, test, "test", problems);
    list_missing(test, ref, "reference", problems);

    size_t failed = 0, compared = 0;
    for (const auto &name : names) {
      int rc = ref.column(name), tc = test.column(name);
      if (rc < 0 || tc < 0) {
        problems.push_back("column " + name + " missing in " + (rc < 0 ? "reference" : "test"));
        continue;
      }
      auto it = opt_.column_tol.find(name);
      const Tolerance tol = it == opt_.column_tol.end() ? opt_.tol : it->second;
      ColumnStats &stats = stats_for(name);
      for (size_t row = 0; row < ref.natoms(); ++row) {
        auto found = test.row_of_id.find(ref.ids[row]);
        if (found == test.row_of_id.end()) continue;
        double r = ref.value(row, rc), t = test.value(found->second, tc);
        double abs = std::fabs(t - r);
        double rel = abs == 0 ? 0 : abs / std::fabs(r);
        double allowed = tol.atol + tol.rtol * std::fabs(r);
        ++compared;
        // NaN compares false, so NaN in either file lands in the failure branch.
        if (std::isfinite(t) && abs <= allowed) {
          stats.max_abs = std::max(stats.max_abs, abs);
          stats.max_rel = std::max(stats.max_rel, rel);
          continue;
        }
        ++failed;
        stats.max_abs = std::isnan(abs) ? abs : std::max(stats.max_abs, abs);
        stats.max_rel = std::isnan(rel) ? rel : std::max(stats.max_rel, rel);
        // Non-finite test values rank first; a zero tolerance must not hide a larger error.
        double excess = std::isfinite(t) && std::isfinite(abs)
                            ? abs / std::max(allowed, std::numeric_limits<double>::min())
                            : std::numeric_limits<double>::infinity();
        if (excess > worst_.excess)
          worst_ = {excess, ref.timestep, ref.ids[row], name, r, t, abs, rel, allowed};
      }
    }
    failed_values_ += failed;
    compared_values_ += compared;

    std::printf("timestep %lld: %zu atoms, %zu columns, %zu values: ", ref.timestep, ref.natoms(),
                names.size(), compared);
    if (problems.empty() && failed == 0) {
      std::printf("ok\n");
      return true;
    }
    ++failed_frames_;
    std::printf("FAIL");
    if (failed) std::printf(", %zu of %zu values beyond tolerance", failed, compared);
    for (const auto &p : problems) std::printf("; %s", p.c_str());
    std::printf("\n");
    if (first_problem_.empty() && !problems.empty())
      first_problem_ = "timestep " + std::to_string(ref.timestep) + ": " + problems.front();
    return false;
  }

  void print_stats() const
  {
    std::printf("max abs/rel error:");
    for (const auto &s : stats_) std::printf(" %s %.3g/%.3g", s.name.c_str(), s.max_abs, s.max_rel);
    std::printf("\n");
  }

  void print_failure(size_t nframes) const
  {
    std::printf("FAIL: %zu of %zu frames differ, %zu of %zu values beyond tolerance\n",
                failed_frames_, nframes, failed_values_, compared_values_);
    if (!first_problem_.empty()) std::printf("first problem: %s\n", first_problem_.c_str());
    if (worst_.excess < 0) return;
    std::printf("worst: timestep %lld atom id %lld column %s: reference %.17g test %.17g ",
                worst_.timestep, worst_.id, worst_.column.c_str(), worst_.ref, worst_.test);
    if (std::isfinite(worst_.test))
      std::printf("abs error %.3g rel error %.3g (allowed %.3g)\n", worst_.abs, worst_.rel,
                  worst_.tol);
    else
      std::printf("(non-finite test value)\n");
  }

 private:
  ColumnStats &stats_for(const std::string &name)
  {
    for (auto &s : stats_)
      if (s.name == name) return s;
    stats_.push_back({name});
    return stats_.back();
  }

  static void list_missing(const Frame &from, const Frame &in, const char *where,
                           std::vector<std::string> &problems)
  {
    size_t count = 0;
    long long first = 0;
    for (long long id : from.ids)
      if (!in.row_of_id.count(id) && count++ == 0) first = id;
    if (count)
      problems.push_back(std::to_string(count) + " atom ids missing in " + where + " (first: id " +
                         std::to_string(first) + ")");
  }

  const Options &opt_;
  std::vector<ColumnStats> stats_;
  Worst worst_;
  std::string first_problem_;
  size_t failed_frames_ = 0, failed_values_ = 0, compared_values_ = 0;
};

std::string timesteps(const std::vector<Frame> &frames)
{
  std::string out;
  for (const auto &f : frames) out += (out.empty() ? "" : " ") + std::to_string(f.timestep);
  return out;
}

const Frame *find_step(const std::vector<Frame> &frames, long long step)
{
  for (const auto &f : frames)
    if (f.timestep == step) return &f;
  return nullptr;
}

int run(const Options &opt)
{
  const std::vector<Frame> ref = read_dump(opt.reference);
  const std::vector<Frame> test = read_dump(opt.test);

  std::vector<std::pair<const Frame *, const Frame *>> pairs;
  switch (opt.frames) {
  case Options::Frames::All:
    if (timesteps(ref) != timesteps(test)) {
      std::printf("FAIL: frame timesteps differ\n  reference: %s\n  test:      %s\n",
                  timesteps(ref).c_str(), timesteps(test).c_str());
      return kMismatch;
    }
    for (size_t i = 0; i < ref.size(); ++i) pairs.emplace_back(&ref[i], &test[i]);
    break;
  case Options::Frames::Last:
    pairs.emplace_back(&ref.back(), &test.back());
    break;
  case Options::Frames::Step: {
    const Frame *r = find_step(ref, opt.step);
    if (!r) throw InputError(opt.reference + ": no frame at timestep " + std::to_string(opt.step));
    const Frame *t = find_step(test, opt.step);
    if (!t) {
      std::printf("FAIL: %s has no frame at timestep %lld (it has %s)\n", opt.test.c_str(),
                  opt.step, timesteps(test).c_str());
      return kMismatch;
    }
    pairs.emplace_back(r, t);
    break;
  }
  }

  Comparison cmp(opt);
  bool ok = true;
  for (const auto &[r, t] : pairs) ok = cmp.compare(*r, *t) && ok;
  cmp.print_stats();
  if (ok) {
    std::printf("PASS: %zu frames match\n", pairs.size());
    return kMatch;
  }
  cmp.print_failure(pairs.size());
  return kMismatch;
}

} // namespace

int main(int argc, char **argv)
{
  try {
    return run(parse_options(argc, argv));
  } catch (const InputError &e) {
    std::fflush(stdout);
    std::fprintf(stderr, "mps_dump_compare: error: %s\n", e.what());
    if (argc < 3) std::fputs(kUsage, stderr);
    return kError;
  } catch (const std::exception &e) {
    std::fflush(stdout);
    std::fprintf(stderr, "mps_dump_compare: error: %s\n", e.what());
    return kError;
  }
}
