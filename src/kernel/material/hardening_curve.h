// Tabulated hardening: the measured uniaxial stress-strain curve, given point by point in the
// material file ('curve strain stress', repeated; (0, 0) implied). Point k (total strain eps_k,
// stress s_k) sits at plastic strain eps_k - s_k / E; sigma_y is piecewise linear between points
// and flat beyond the last one. The first point lies on the elastic line, so it is the yield
// point. Rate and temperature do not enter.
#pragma once

#include "kernel/material/material_constants.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace mps {

struct CurvePoint {
  double strain, stress;
};

struct CurveHardening {
  static constexpr const char *name = "curve";
  static constexpr bool thermal_softening = false;

  struct Data {
    std::vector<CurvePoint> points;
    bool given() const { return !points.empty(); }
  };
  // a material-file line: false if the keyword is not this law's
  template <class Fail>
  static bool read(const std::string &key, const std::vector<double> &v, Data &d, Fail &&fail)
  {
    if (key != "curve") return false;
    expect_values(key, v, 2, fail);
    if (v[0] <= 0 || v[1] <= 0) fail("curve points must have positive strain and stress");
    if (!d.points.empty()) {
      const CurvePoint &p = d.points.back();
      if (v[0] <= p.strain) fail("curve strains must increase strictly");
      if (v[1] < p.stress) fail("curve stress falls below the previous point's");
    }
    d.points.push_back({v[0], v[1]});
    return true;
  }
  // the data as a whole against the material's constants (at the end of the file)
  template <class Fail>
  static void check(const std::string &material, const Data &d, const MaterialConstants &c,
                    Fail &&fail)
  {
    const double e1 = d.points[0].stress / d.points[0].strain;
    if (std::fabs(e1 - c.youngs) > 0.01 * c.youngs)
      fail("the first curve point of '" + material + "' is not on the elastic line (slope " +
           std::to_string(e1) + " vs youngs_modulus " + std::to_string(c.youngs) + ")");
  }

  std::vector<double> alpha, sigma;

  CurveHardening() = default;
  CurveHardening(const std::vector<CurvePoint> &curve, double youngs)
  {
    for (const auto &p : curve) {
      alpha.push_back(std::max(0.0, p.strain - p.stress / youngs));
      sigma.push_back(p.stress);
    }
    alpha[0] = 0.0;
  }
  CurveHardening(const Data &d, const MaterialConstants &c) : CurveHardening(d.points, c.youngs) {}

  std::string describe(const MaterialConstants &) const
  {
    char s[128];
    std::snprintf(s, sizeof(s), "tabulated hardening from %zu curve points, yield %.6g",
                  sigma.size(), sigma[0]);
    return s;
  }

  // flow stress and d sigma_y / d alpha
  void eval(double a, double &sy, double &dsy) const
  {
    const size_t n = alpha.size();
    if (n == 1 || a >= alpha[n - 1]) {
      sy = sigma[n - 1];
      dsy = 0.0;
      return;
    }
    size_t k = std::upper_bound(alpha.begin(), alpha.end(), a) - alpha.begin();
    k = std::max<size_t>(k, 1);
    const double da = alpha[k] - alpha[k - 1];
    dsy = da > 0.0 ? (sigma[k] - sigma[k - 1]) / da : 0.0;
    sy = sigma[k - 1] + dsy * (a - alpha[k - 1]);
  }

  // The flow stress of one step from plastic strain alpha_n as a function of the increment da
  // (the return mapping's argument).
  struct Increment {
    const CurveHardening &h;
    double alpha_n;
    void operator()(double da, double &sy, double &dsy) const { h.eval(alpha_n + da, sy, dsy); }
  };
  Increment increment(double alpha_n, double /*dt*/, double /*T*/) const
  {
    return {*this, alpha_n};
  }
};

} // namespace mps
