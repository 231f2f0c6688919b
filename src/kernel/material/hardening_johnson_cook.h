// Johnson & Cook (1983) hardening, material-file line 'johnson_cook A B n C m rate0':
//   sigma_y = (A + B alpha^n) (1 + C ln(rate/rate0)) (1 - T*^m),
// T* = (T - T_ref) / (T_m - T_ref) clipped to [0, 1] (T_ref and T_m from the material's
// reference_temperature and melting_temperature); rates below rate0 count as rate0.
#pragma once

#include "kernel/material/material_constants.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace mps {

struct JohnsonCook {
  double A = 0, B = 0, n = 1, C = 0, m = 1, rate0 = 1;
};

struct JohnsonCookHardening {
  static constexpr const char *name = "johnson_cook";
  static constexpr bool thermal_softening = true;

  struct Data {
    JohnsonCook p;
    bool set = false;
    bool given() const { return set; }
  };
  template <class Fail>
  static bool read(const std::string &key, const std::vector<double> &v, Data &d, Fail &&fail)
  {
    if (key != "johnson_cook") return false;
    expect_values(key, v, 6, fail);
    if (v[0] <= 0 || v[1] < 0 || v[2] <= 0 || v[3] < 0 || v[4] <= 0 || v[5] <= 0)
      fail("johnson_cook needs A > 0, B >= 0, n > 0, C >= 0, m > 0, rate0 > 0");
    d.p = {v[0], v[1], v[2], v[3], v[4], v[5]};
    d.set = true;
    return true;
  }
  template <class Fail>
  static void check(const std::string &, const Data &, const MaterialConstants &, Fail &&)
  {
  }

  JohnsonCook p;
  double T_ref = 298.0, T_melt = 0.0;

  JohnsonCookHardening() = default;
  JohnsonCookHardening(const Data &d, const MaterialConstants &c)
      : p(d.p), T_ref(c.reference_temperature), T_melt(c.melting_temperature)
  {
  }

  std::string describe(const MaterialConstants &c) const
  {
    char s[256];
    std::snprintf(s, sizeof(s),
                  "Johnson-Cook A %.6g B %.6g n %.6g C %.6g m %.6g rate0 %.6g T_ref %.6g T_melt "
                  "%.6g, Taylor-Quinney %.3g",
                  p.A, p.B, p.n, p.C, p.m, p.rate0, T_ref, T_melt, c.taylor_quinney);
    return s;
  }

  double thermal(double T) const
  {
    if (T_melt <= T_ref) return 1.0;
    const double Ts = std::clamp((T - T_ref) / (T_melt - T_ref), 0.0, 1.0);
    return 1.0 - std::pow(Ts, p.m);
  }
  double rate_factor(double rate) const
  {
    return rate > p.rate0 ? 1.0 + p.C * std::log(rate / p.rate0) : 1.0;
  }
  // The flow stress of one step from plastic strain alpha_n at temperature T over time dt, as a
  // function of the increment da: the return mapping evaluates it several times per particle,
  // so the thermal factor is computed once per step and a^n once per evaluation.
  struct Increment {
    const JohnsonCookHardening &h;
    double alpha_n, dt, th;
    // sigma_y(alpha_n + da) at the rate da / dt and d sigma_y / d da, including the rate
    // term's derivative C / da above rate0
    void operator()(double da, double &sy, double &dsy) const
    {
      const double rate = dt > 0.0 ? da / dt : 0.0;
      const double a = alpha_n + da;
      const double fr = h.rate_factor(rate) * th;
      const double an = a > 0.0 ? std::pow(a, h.p.n) : 0.0;
      sy = (h.p.A + h.p.B * an) * fr;
      dsy = h.slope(a, an, fr);
      if (rate > h.p.rate0) dsy += (h.p.A + h.p.B * an) * th * h.p.C / da;
    }
  };
  Increment increment(double alpha_n, double dt, double T) const
  {
    return {*this, alpha_n, dt, thermal(T)};
  }
  // The adiabatic tangent of Grujicic et al. (Mater. Des. 25 (2004) 681): d sigma_y / d alpha at
  // constant rate plus d sigma_y / dT times the heating per unit strain, beta sigma_y / (rho c_p).
  // Where it is <= 0 further straining softens the material: adiabatic shear instability.
  double adiabatic_tangent(double a, double rate, double T, double beta, double rho_cp) const
  {
    const double fr = rate_factor(rate), th = thermal(T);
    const double an = a > 0.0 ? std::pow(a, p.n) : 0.0;
    const double hardening = (p.A + p.B * an) * fr;
    double dthermal = 0.0; // d th / dT
    if (T_melt > T_ref) {
      const double Ts = (T - T_ref) / (T_melt - T_ref);
      if (Ts >= 1.0) return 0.0; // molten: no strength left
      if (Ts > 0.0) dthermal = -p.m * std::pow(Ts, p.m - 1.0) / (T_melt - T_ref);
    }
    const double heating = rho_cp > 0.0 ? beta * hardening * th / rho_cp : 0.0;
    return slope(a, an, fr * th) + hardening * dthermal * heating;
  }
  // d sigma_y / d alpha at a (an = a^n, fr the rate and thermal factors); a^n has an infinite
  // slope at 0 for n < 1: the secant over a tiny step there
  double slope(double a, double an, double fr) const
  {
    return a > 1e-12 ? p.B * p.n * an / a * fr : p.B * std::pow(1e-12, p.n - 1.0) * fr;
  }
};

} // namespace mps
