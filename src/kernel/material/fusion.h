// Melting with latent heat, as an enthalpy: a material point carries its temperature T and its
// molten fraction f in [0, 1]. Heat q (J per unit volume, either sign) moves the enthalpy
//   h = rho c_p (T - T_m) + rho L f      (0: solid at the melting temperature),
// and (T, f) follow from h: below 0 the point is solid (f = 0, T < T_m), between 0 and rho L it
// melts at T = T_m, above rho L it is liquid (f = 1, T > T_m). Cooling runs the same path back,
// so a molten point solidifies. Without latent heat (L = 0) the point is molten as soon as it
// passes T_m; without a melting temperature it never melts and q only heats it.
// The molten fraction takes the strength away (MaterialLaw::with_flow): the flow stress is
// (1 - f) sigma_y of the solid plus the viscous stress 3 eta dalpha / dt of the melt.
#pragma once

namespace mps {

struct Fusion {
  double T_melt = 0.0; // K; 0: the material does not melt
  double rho_cp = 0.0; // J/(m^3 K)
  double rho_L = 0.0;  // J/m^3, latent heat of fusion per unit volume

  bool melts() const { return T_melt > 0.0 && rho_cp > 0.0; }

  void add_heat(double q, double &T, double &f) const
  {
    if (!(rho_cp > 0.0)) return;
    if (!melts()) {
      T += q / rho_cp;
      return;
    }
    const double h = enthalpy(T, f) + q;
    if (h <= 0.0) {
      T = T_melt + h / rho_cp;
      f = 0.0;
    } else if (h < rho_L) {
      T = T_melt;
      f = h / rho_L;
    } else {
      T = T_melt + (h - rho_L) / rho_cp;
      f = 1.0;
    }
  }

  // the enthalpy relative to the solid at T_m; (T, f) of a consistent state give one value
  double enthalpy(double T, double f) const
  {
    if (f > 0.0) return rho_L * f + (f >= 1.0 ? rho_cp * (T - T_melt) : 0.0);
    return rho_cp * (T - T_melt);
  }
};

} // namespace mps
