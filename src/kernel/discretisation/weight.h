// MPS weight functions w(r; re). Pure kernel: no LAMMPS dependency.
#pragma once

namespace mps {

enum class WeightKind { standard, cubic };

// standard: the paper's (and Koshizuka's) w = re/r - 1 for r < re.
// cubic:    w = (1 - r/re)^3, finite at r = 0 and smooth at re.
template <WeightKind W> inline double weight(double r, double re)
{
  if (r >= re) return 0.0;
  if constexpr (W == WeightKind::standard) {
    return re / r - 1.0;
  } else {
    const double s = 1.0 - r / re;
    return s * s * s;
  }
}

inline double weight(WeightKind kind, double r, double re)
{
  return kind == WeightKind::standard ? weight<WeightKind::standard>(r, re)
                                      : weight<WeightKind::cubic>(r, re);
}

} // namespace mps
