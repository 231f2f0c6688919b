// libFuzzer target of the material-file parser (src/kernel/material/material_file.h): any byte string
// is either a list of valid materials or a MaterialFileError naming the file and a line of the
// input. Anything else (another exception, a crash, a sanitizer report, a parsed material that
// breaks the documented rules) is a bug and aborts.
//
// Built by -D MPS_FUZZ=ON with clang (-fsanitize=fuzzer,address,undefined), run by tools/fuzz.sh;
// replay.cpp runs the same function on the seed corpus in every ctest run.
#include "kernel/material/material_file.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

const std::string file = "fuzz.mps";

[[noreturn]] void broken(const char *what, const std::string &detail = "")
{
  std::fprintf(stderr, "fuzz_material_file: %s %s\n", what, detail.c_str());
  std::abort();
}

void check(bool ok, const char *what, const std::string &detail = "")
{
  if (!ok) broken(what, detail);
}

// Lines as the parser counts them (std::getline: a last line without '\n' still counts).
int count_lines(const std::string &text)
{
  int n = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  if (!text.empty() && text.back() != '\n') n++;
  return n;
}

// The rules of doc/pair_mps_elastoplastic.rst for a material that parsed.
void check_material(const mps::Material &m, int nlines)
{
  check(!m.name.empty(), "empty material name");
  check(m.line >= 1 && m.line <= nlines, "material line out of range", m.name);
  check(std::isfinite(m.density) && m.density > 0, "density not positive", m.name);
  check(std::isfinite(m.youngs) && m.youngs > 0, "youngs_modulus not positive", m.name);
  check(m.poisson >= 0 && m.poisson < 0.5, "poisson_ratio outside [0, 0.5)", m.name);
  check(m.taylor_quinney >= 0 && m.taylor_quinney <= 1, "taylor_quinney outside [0, 1]", m.name);
  for (double v : {m.specific_heat, m.melting_temperature, m.reference_temperature,
                   m.tensile_strength})
    check(std::isfinite(v) && v >= 0, "thermal or strength value negative", m.name);
  const auto &curve = m.data<mps::CurveHardening>().points;
  for (size_t k = 0; k < curve.size(); k++) {
    const auto &p = curve[k];
    check(std::isfinite(p.strain) && std::isfinite(p.stress) && p.strain > 0 && p.stress > 0,
          "curve point not positive", m.name);
    if (k > 0) {
      check(p.strain > curve[k - 1].strain, "curve strain not increasing", m.name);
      check(p.stress >= curve[k - 1].stress, "curve stress falling", m.name);
    }
  }
  if (!curve.empty())
    check(std::fabs(curve[0].stress / curve[0].strain - m.youngs) <= 0.01 * m.youngs,
          "first curve point off the elastic line", m.name);
  const auto &jc = m.data<mps::JohnsonCookHardening>();
  if (jc.given())
    check(jc.p.A > 0 && jc.p.B >= 0 && jc.p.n > 0 && jc.p.C >= 0 && jc.p.m > 0 &&
              jc.p.rate0 > 0,
          "johnson_cook out of range", m.name);
  if (!m.hardening.empty())
    check(mps::Hardening::gives(m.hardening_data, m.hardening), "hardening names absent data",
          m.name);
}

// Parse; return the error line (0: parsed) and check the result either way.
int parse(const std::string &text, const std::string &units, std::vector<mps::Material> &out)
{
  const int nlines = count_lines(text);
  try {
    out = mps::parse_material_file(text, file, units);
  } catch (const mps::MaterialFileError &e) {
    const std::string what = e.what();
    check(e.line() >= 1 && e.line() <= std::max(nlines, 1), "error line out of range", what);
    const std::string prefix = file + ":" + std::to_string(e.line()) + ": ";
    check(what.compare(0, prefix.size(), prefix) == 0, "error does not start with file:line:",
          what);
    check(what.size() > prefix.size(), "error without a message", what);
    return e.line();
  }
  // any other exception escapes and aborts the fuzzer: the parser must throw only
  // MaterialFileError
  check(!out.empty(), "no material and no error");
  for (size_t i = 0; i < out.size(); i++) {
    check_material(out[i], nlines);
    for (size_t j = 0; j < i; j++)
      check(out[i].name != out[j].name, "material defined twice", out[i].name);
  }
  return 0;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  const std::string text(reinterpret_cast<const char *>(data), size);
  std::vector<mps::Material> si, metal;
  const int line_si = parse(text, "si", si);
  const int line_metal = parse(text, "metal", metal);
  // The simulation's units only matter for a UNITS: tag on line 1: if the two runs differ, one
  // of them stopped on line 1 (a tag naming the other units).
  if (line_si != line_metal || (line_si == 0 && si.size() != metal.size()))
    check(line_si == 1 || line_metal == 1, "units change the result beyond line 1");
  return 0;
}
