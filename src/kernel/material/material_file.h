// Material files: LAMMPS potential-file style text (comments after '#', a "UNITS: si" tag in the
// first line), one block per material:
//
//   material Cu_OFHC
//     density               8960      # kg/m^3
//     youngs_modulus        124e9     # Pa
//     poisson_ratio         0.34
//     curve                 6.05e-4 75e6   # points of the uniaxial stress-strain curve
//     johnson_cook          90e6 292e6 0.31 0.025 1.09 1.0   # A B n C m rate0
//     hardening             johnson_cook   # the law, when the block gives data of several
//   end
//
// The lines of the hardening laws are read by the laws themselves (hardening.h).
// Parsing is pure (text in, structs out) so it can be unit-tested and fuzzed without LAMMPS;
// every error carries the line number.
#pragma once

#include "kernel/material/hardening.h"
#include "kernel/material/material_constants.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mps {

struct Material : MaterialConstants {
  std::string name;
  std::string file;               // the material file it was read from
  int line = 0;                   // line of the "material" keyword
  Hardening::Data hardening_data; // what the block gives of each hardening law
  std::string hardening;          // the law its 'hardening' line names ("": none)
  int hardening_line = 0;

  // the data of hardening law L (e.g. data<CurveHardening>().points)
  template <class L> const typename L::Data &data() const
  {
    return std::get<typename L::Data>(hardening_data);
  }
};

class MaterialFileError : public std::runtime_error {
 public:
  MaterialFileError(const std::string &file, int line, const std::string &msg)
      : std::runtime_error(file + ":" + std::to_string(line) + ": " + msg), line_(line)
  {
  }
  int line() const { return line_; }

 private:
  int line_;
};

namespace detail {

inline std::vector<std::string> split_words(const std::string &s)
{
  std::vector<std::string> w;
  std::istringstream in(s);
  std::string t;
  while (in >> t) w.push_back(t);
  return w;
}

inline bool parse_number(const std::string &s, double &v)
{
  if (s.empty()) return false;
  char *end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(v);
}

} // namespace detail

// The units tag of a potential file's first line ("UNITS: si"), or "" when there is none.
inline std::string units_tag(const std::string &first_line)
{
  const auto w = detail::split_words(first_line);
  for (size_t i = 0; i + 1 < w.size(); ++i)
    if (w[i] == "UNITS:") return w[i + 1];
  return "";
}

inline std::vector<Material> parse_material_file(const std::string &text, const std::string &file,
                                                 const std::string &units = "si")
{
  std::vector<Material> out;
  std::istringstream in(text);
  std::string raw;
  int lineno = 0;
  Material *cur = nullptr;
  auto fail = [&](const std::string &msg) { throw MaterialFileError(file, lineno, msg); };

  while (std::getline(in, raw)) {
    ++lineno;
    if (raw.find('\0') != std::string::npos) fail("binary data in material file");
    if (lineno == 1) {
      const std::string tag = units_tag(raw);
      if (!tag.empty() && tag != units)
        fail("material file has UNITS: " + tag + " but the simulation uses " + units);
    }
    const auto hash = raw.find('#');
    const auto w = detail::split_words(hash == std::string::npos ? raw : raw.substr(0, hash));
    if (w.empty()) continue;
    const std::string &key = w[0];
    std::vector<double> v;
    for (size_t i = 1; i < w.size() && key != "material" && key != "hardening"; ++i) {
      double x;
      if (!detail::parse_number(w[i], x))
        fail("value '" + w[i] + "' of keyword '" + key + "' is not a number");
      v.push_back(x);
    }
    auto want = [&](size_t n) { expect_values(key, v, n, fail); };

    if (key == "material") {
      if (cur) fail("material '" + cur->name + "' is not closed by 'end' before a new one");
      if (w.size() != 2) fail("'material' takes one name");
      for (const auto &m : out)
        if (m.name == w[1]) fail("material '" + w[1] + "' defined twice");
      out.emplace_back();
      cur = &out.back();
      cur->name = w[1];
      cur->file = file;
      cur->line = lineno;
      continue;
    }
    if (!cur) fail("keyword '" + key + "' outside a 'material ... end' block");
    if (key == "hardening") {
      if (w.size() != 2) fail("'hardening' takes one law: " + Hardening::choices());
      if (!Hardening::known(w[1]))
        fail("unknown hardening law '" + w[1] + "': use " + Hardening::choices());
      cur->hardening = w[1];
      cur->hardening_line = lineno;
    } else if (key == "end") {
      if (w.size() != 1) fail("'end' takes no value");
      if (cur->density <= 0) fail("material '" + cur->name + "' has no positive density");
      if (cur->youngs <= 0) fail("material '" + cur->name + "' has no positive youngs_modulus");
      if (cur->poisson < 0) fail("material '" + cur->name + "' has no poisson_ratio");
      if ((cur->latent_heat > 0 || cur->melt_viscosity > 0) && cur->melting_temperature <= 0)
        fail("material '" + cur->name +
             "' gives latent_heat_fusion or melt_viscosity but no melting_temperature");
      cur = nullptr;
    } else if (key == "density") {
      want(1);
      if (v[0] <= 0) fail("density must be positive");
      cur->density = v[0];
    } else if (key == "youngs_modulus") {
      want(1);
      if (v[0] <= 0) fail("youngs_modulus must be positive");
      cur->youngs = v[0];
    } else if (key == "poisson_ratio") {
      want(1);
      if (v[0] < 0 || v[0] >= 0.5) fail("poisson_ratio must lie in [0, 0.5)");
      cur->poisson = v[0];
    } else if (key == "specific_heat") {
      want(1);
      if (v[0] <= 0) fail("specific_heat must be positive");
      cur->specific_heat = v[0];
    } else if (key == "melting_temperature") {
      want(1);
      if (v[0] <= 0) fail("melting_temperature must be positive");
      cur->melting_temperature = v[0];
    } else if (key == "reference_temperature") {
      want(1);
      if (v[0] <= 0) fail("reference_temperature must be positive");
      cur->reference_temperature = v[0];
    } else if (key == "tensile_strength") {
      want(1);
      if (v[0] <= 0) fail("tensile_strength must be positive");
      cur->tensile_strength = v[0];
    } else if (key == "thermal_conductivity") {
      want(1);
      if (v[0] <= 0) fail("thermal_conductivity must be positive");
      cur->thermal_conductivity = v[0];
    } else if (key == "latent_heat_fusion") {
      want(1);
      if (v[0] < 0) fail("latent_heat_fusion must be >= 0");
      cur->latent_heat = v[0];
    } else if (key == "melt_viscosity") {
      want(1);
      if (v[0] < 0) fail("melt_viscosity must be >= 0");
      cur->melt_viscosity = v[0];
    } else if (key == "taylor_quinney") {
      want(1);
      if (v[0] < 0 || v[0] > 1) fail("taylor_quinney must lie in [0, 1]");
      cur->taylor_quinney = v[0];
    } else if (!Hardening::read(key, v, cur->hardening_data, fail)) {
      fail("unknown keyword '" + key + "'");
    }
  }
  if (cur) {
    lineno = cur->line;
    fail("material '" + cur->name + "' is not closed by 'end' (truncated file?)");
  }
  // each law's data as a whole (the curve starts on the elastic line), and the law a block names
  for (const auto &m : out) {
    lineno = m.line;
    Hardening::check(m.name, m.hardening_data, m, fail);
    if (!m.hardening.empty() && !Hardening::gives(m.hardening_data, m.hardening)) {
      lineno = m.hardening_line;
      fail("material '" + m.name + "' names hardening " + m.hardening + " but gives no " +
           m.hardening + " data");
    }
  }
  if (out.empty()) {
    lineno = std::max(lineno, 1);
    fail("no material in file");
  }
  return out;
}

} // namespace mps
