// The scalar constants of a material as its file gives them (SI), which every law may read.
#pragma once

#include <string>
#include <vector>

namespace mps {

struct MaterialConstants {
  double density = 0, youngs = 0, poisson = -1;
  double specific_heat = 0, melting_temperature = 0, reference_temperature = 298.0;
  double tensile_strength = 0, taylor_quinney = 0.9;
  double thermal_conductivity = 0; // W/(m K); 0: not given (fix mps/heat needs it)
  double latent_heat = 0;          // J/kg, of fusion; 0: melting takes no heat
  double melt_viscosity = 0;       // Pa s, of the molten material
};

// What a sub-model's material-file reader calls on a bad line: fail(message) throws with the
// file and line. A line with the wrong number of values gets the parser's own message.
template <class Fail>
inline void expect_values(const std::string &key, const std::vector<double> &v, std::size_t n,
                          Fail &&fail)
{
  if (v.size() != n)
    fail("keyword '" + key + "' takes " + std::to_string(n) + " value(s), found " +
         std::to_string(v.size()));
}

} // namespace mps
