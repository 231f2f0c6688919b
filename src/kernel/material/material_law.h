// A material as the force loops use it: the constants of the material file resolved for the
// kinematics, its hardening law (hardening.h) when fix mps/plastic is defined, and the heating
// and instability flag of a plastic step (rows named in plastic_state.h).
#pragma once

#include "kernel/material/elastic.h"
#include "kernel/material/hardening.h"
#include "kernel/material/material_file.h"
#include "kernel/material/plastic_state.h"

#include <optional>
#include <string>
#include <type_traits>

namespace mps {

struct MaterialLaw {
  Material data;
  ElasticConstants elastic;
  double bulk_pairwise = 0.0; // lambda + 2 mu / d for the pairwise model in space dimension d
  std::optional<Hardening::Law> hardening; // empty: elastic (no fix mps/plastic)

  bool plastic() const { return hardening.has_value(); }
  std::string hardening_name() const
  {
    return hardening ? std::visit([](const auto &h) { return std::string(h.name); }, *hardening)
                     : std::string();
  }
  // whether the flow stress falls with the temperature (the instability criterion needs it)
  bool thermal_softening() const
  {
    return hardening && std::visit([](const auto &h) { return h.thermal_softening; }, *hardening);
  }
  std::string describe() const
  {
    return std::visit([&](const auto &h) { return h.describe(data); }, *hardening);
  }

  // body(flow) with the flow stress functor flow(da, sigma_y, dsigma_y/dda) of this law at
  // the committed plastic strain alpha_n and temperature T_n, over a step dt
  template <class Body> auto with_flow(double alpha_n, double T_n, double dt, Body &&body) const
  {
    return std::visit([&](const auto &h) { return body(h.increment(alpha_n, dt, T_n)); },
                      *hardening);
  }

  // Temperature, plastic work and instability flag of the trial state after a plastic strain
  // increment dalpha at flow stress sigma_y over dt in a particle of volume V: adiabatic heating
  // by the Taylor-Quinney fraction; the flag is raised (and kept) once the adiabatic tangent of
  // a thermally softening law at the new state is <= 0 while the particle flows.
  void heat(const double *state, double *trial, double sigma_y, double dalpha, double dt,
            double volume) const
  {
    const double rho_cp = data.density * data.specific_heat;
    const double work = sigma_y * dalpha;
    const double T =
        state[plastic::temperature] + (rho_cp > 0.0 ? data.taylor_quinney * work / rho_cp : 0.0);
    trial[plastic::temperature] = T;
    trial[plastic::work] = state[plastic::work] + volume * work;
    double flag = state[plastic::instability];
    if (flag < 1.0 && dalpha > 0.0 && dt > 0.0 &&
        std::visit(
            [&](const auto &h) {
              if constexpr (std::decay_t<decltype(h)>::thermal_softening)
                return h.adiabatic_tangent(state[plastic::alpha] + dalpha, dalpha / dt, T,
                                           data.taylor_quinney, rho_cp) <= 0.0;
              else
                return false;
            },
            *hardening))
      flag = 1.0;
    trial[plastic::instability] = flag;
  }
};

} // namespace mps
