// Bonding criteria of contact adhesion: when an interface pair of particles of different bodies
// bonds. A criterion reads one column of the plastic state (plastic_state.h) and resolves, for a
// pair of materials, the threshold it must reach: the pair bonds once the larger of its two
// particles' values reaches it (and stays bonded while the value stays there). A criterion is a
// struct with name (its keyword after 'adhesion strength'), nargs (0 or 1 number; argument says
// what it is), column,
// needs_thermal_softening, check(arg) and check_material(m) (an error text, or empty),
// threshold(arg, a, b) and describe(arg, threshold). Adding one is a struct (and its plastic-state
// column, if new) and a line in the table.
#pragma once

#include "kernel/material/material_constants.h"
#include "kernel/material/plastic_state.h"
#include "kernel/model_table.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace mps {

// what a criterion resolves to for one pair of materials
struct BondingRule {
  int column = plastic::instability;
  double threshold = 1.0;
};

// Adiabatic shear instability (Grujicic et al. 2004): the flag the particle update raises once
// the adiabatic tangent of the flow stress is <= 0 while the particle flows.
struct InstabilityCriterion {
  static constexpr const char *name = "instability";
  static constexpr int nargs = 0;
  static constexpr const char *argument = "";
  static constexpr int column = plastic::instability;
  static constexpr bool needs_thermal_softening = true;
  static std::string check(double) { return {}; }
  static std::string check_material(const MaterialConstants &) { return {}; }
  static double threshold(double, const MaterialConstants &, const MaterialConstants &)
  {
    return 1.0;
  }
  static std::string describe(double, double) { return "at adiabatic shear instability"; }
};

// A bonding plastic strain.
struct StrainCriterion {
  static constexpr const char *name = "strain";
  static constexpr int nargs = 1;
  static constexpr const char *argument = "a plastic strain";
  static constexpr int column = plastic::alpha;
  static constexpr bool needs_thermal_softening = false;
  static std::string check(double eps) { return eps < 0.0 ? "must be >= 0" : std::string(); }
  static std::string check_material(const MaterialConstants &) { return {}; }
  static double threshold(double eps, const MaterialConstants &, const MaterialConstants &)
  {
    return eps;
  }
  static std::string describe(double eps, double)
  {
    char s[64];
    std::snprintf(s, sizeof(s), "at plastic strain %.6g", eps);
    return s;
  }
};

// A homologous temperature (T - T_ref) / (T_m - T_ref) of the colder-melting material.
struct TemperatureCriterion {
  static constexpr const char *name = "temperature";
  static constexpr int nargs = 1;
  static constexpr const char *argument = "a homologous temperature";
  static constexpr int column = plastic::temperature;
  static constexpr bool needs_thermal_softening = false;
  static std::string check(double h)
  {
    if (h > 0.0 && h <= 1.0) return {};
    char s[96];
    std::snprintf(s, sizeof(s), "must lie in (0, 1], got %g", h);
    return s;
  }
  static std::string check_material(const MaterialConstants &m)
  {
    return m.melting_temperature > m.reference_temperature
               ? std::string()
               : "needs a melting_temperature above its reference_temperature";
  }
  static double threshold(double h, const MaterialConstants &a, const MaterialConstants &b)
  {
    auto at = [&](const MaterialConstants &m) {
      return m.reference_temperature + h * (m.melting_temperature - m.reference_temperature);
    };
    return std::min(at(a), at(b));
  }
  static std::string describe(double h, double threshold)
  {
    char s[96];
    std::snprintf(s, sizeof(s), "at temperature %.6g K (homologous %.6g)", threshold, h);
    return s;
  }
};

// The same threshold on the largest temperature a particle has had: a pair that bonded hot
// stays bonded as its interface cools (by conduction) below the threshold.
struct PeakTemperatureCriterion : TemperatureCriterion {
  static constexpr const char *name = "peak_temperature";
  static constexpr int column = plastic::peak_temperature;
  static std::string describe(double h, double threshold)
  {
    char s[112];
    std::snprintf(s, sizeof(s), "at peak temperature %.6g K (homologous %.6g)", threshold, h);
    return s;
  }
};

using BondingCriteria = ModelTable<InstabilityCriterion, StrainCriterion, TemperatureCriterion,
                                   PeakTemperatureCriterion>;

} // namespace mps
