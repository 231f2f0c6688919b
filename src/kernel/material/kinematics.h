// The kinematics of a solid: how the particles' space maps onto the material law. A kinematics
// is a struct with name (its pair_style keyword), id, the space and law dimensions, what it
// supports (J2 plasticity of the tensor formulation, an updated reference), whether it is a
// section of a solid of revolution (axisymmetric: x = r >= 0, y the axis) and lambda(E, nu),
// the first Lame constant of its law. The tensor formulation's loops are instantiated per
// kinematics (MPSTensor). Adding one is a struct here (or a header of its own) and a line in the
// table.
#pragma once

#include "kernel/model_table.h"

#include <string>
#include <vector>

namespace mps {

enum class Kinematics { plane_stress, plane_strain, three_d, axisymmetric };

// 2D, no strain normal to the plane: the 3D law with F_zz = 1
struct PlaneStrain {
  static constexpr const char *name = "plane_strain";
  static constexpr Kinematics id = Kinematics::plane_strain;
  static constexpr int space_dimension = 2, law_dimension = 3;
  static constexpr bool plasticity = true, updated_reference = true;
  static constexpr bool axisymmetric = false;
  static double lambda(double E, double nu) { return nu * E / ((1.0 + nu) * (1.0 - 2.0 * nu)); }
};

// 2D, no stress normal to the plane: a 2D law with the plane-stress lambda* (the paper's eq. 2)
struct PlaneStress {
  static constexpr const char *name = "plane_stress";
  static constexpr Kinematics id = Kinematics::plane_stress;
  static constexpr int space_dimension = 2, law_dimension = 2;
  static constexpr bool plasticity = false, updated_reference = false;
  static constexpr bool axisymmetric = false;
  static double lambda(double E, double nu) { return nu * E / ((1.0 + nu) * (1.0 - nu)); }
};

struct ThreeD {
  static constexpr const char *name = "3d";
  static constexpr Kinematics id = Kinematics::three_d;
  static constexpr int space_dimension = 3, law_dimension = 3;
  static constexpr bool plasticity = true, updated_reference = true;
  static constexpr bool axisymmetric = false;
  static double lambda(double E, double nu) { return PlaneStrain::lambda(E, nu); }
};

// A solid of revolution as its section: x = r >= 0 (the axis at x = 0), y = z the axis, the
// 3D law with the hoop stretch F_tt = r / R; each particle is a ring of volume 2 pi R A
// (doc/theory.md, axisymmetric solids)
struct Axisymmetric {
  static constexpr const char *name = "axisymmetric";
  static constexpr Kinematics id = Kinematics::axisymmetric;
  static constexpr int space_dimension = 2, law_dimension = 3;
  static constexpr bool plasticity = true, updated_reference = true;
  static constexpr bool axisymmetric = true;
  static double lambda(double E, double nu) { return PlaneStrain::lambda(E, nu); }
};

template <class... Ks> struct KinematicsList : ModelTable<Ks...> {
  // body(ModelTag<K>{}) for the kinematics K of id k
  template <class Body> static auto with_id(Kinematics k, Body &&body)
  {
    int index = 0, found = 0;
    ((Ks::id == k ? (found = index, ++index) : ++index), ...);
    return KinematicsList::with_index(found, body);
  }
  // the keywords of the kinematics of space dimension dim, "a, b or c"
  static std::string of_dimension(int dim)
  {
    std::vector<std::string> names;
    ((Ks::space_dimension == dim ? names.push_back(Ks::name) : void()), ...);
    std::string s;
    for (size_t k = 0; k < names.size(); k++)
      s += (k == 0 ? "" : (k + 1 == names.size() ? " or " : ", ")) + names[k];
    return s;
  }
};

using KinematicsTable = KinematicsList<PlaneStrain, PlaneStress, ThreeD, Axisymmetric>;

inline const char *kinematics_name(Kinematics k)
{
  return KinematicsTable::with_id(k, [](auto t) { return decltype(t)::type::name; });
}
// dimension of the constitutive law: plane stress is a 2D law, plane strain embeds in 3D
inline int law_dimension(Kinematics k)
{
  return KinematicsTable::with_id(k, [](auto t) { return decltype(t)::type::law_dimension; });
}
inline int space_dimension(Kinematics k)
{
  return KinematicsTable::with_id(k, [](auto t) { return decltype(t)::type::space_dimension; });
}
inline bool supports_plasticity(Kinematics k)
{
  return KinematicsTable::with_id(k, [](auto t) { return decltype(t)::type::plasticity; });
}
inline bool is_axisymmetric(Kinematics k)
{
  return KinematicsTable::with_id(k, [](auto t) { return decltype(t)::type::axisymmetric; });
}
inline bool supports_updated_reference(Kinematics k)
{
  return KinematicsTable::with_id(k, [](auto t) { return decltype(t)::type::updated_reference; });
}

} // namespace mps
