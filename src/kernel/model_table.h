// A table of sub-models chosen by keyword, in the manner of LAMMPS's GRANULAR sub-models: each
// model is a struct with a static `name` (its keyword) and whatever its family of models needs
// (a hardening law parses its material-file lines and evaluates the flow stress, a bonding
// criterion resolves a threshold, ...); the table is the list of those structs, so adding a
// model is a header of its own and one entry in its family's table. Lookups by keyword hand the
// model to a generic body as a type tag: the hot loops are instantiated per model, with no
// virtual call.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace mps {

template <class T> struct ModelTag {
  using type = T;
};

template <class... Models> struct ModelTable {
  static constexpr std::size_t size = sizeof...(Models);

  static std::vector<std::string> names() { return {Models::name...}; }
  static bool known(const std::string &name) { return ((name == Models::name) || ...); }
  // position of the model called name in the table (-1: none)
  static int index(const std::string &name)
  {
    int k = 0, found = -1;
    ((name == Models::name ? (found = k, ++k) : ++k), ...);
    return found;
  }
  // "a, b or c": the keywords, for error messages
  static std::string choices()
  {
    const auto n = names();
    std::string s;
    for (std::size_t k = 0; k < n.size(); k++)
      s += (k == 0 ? "" : (k + 1 == n.size() ? " or " : ", ")) + n[k];
    return s;
  }
  // body(ModelTag<M>{}) for the model M called name; false if there is none
  template <class Body> static bool with_name(const std::string &name, Body &&body)
  {
    return ((name == Models::name ? (body(ModelTag<Models>{}), true) : false) || ...);
  }
  // body(ModelTag<M>{}) for the model at position k (k < size); returns what body returns
  template <class Body> static auto with_index(int k, Body &&body)
  {
    return dispatch<0, Models...>(k, body);
  }

 private:
  template <int K, class First, class... Rest, class Body> static auto dispatch(int k, Body &body)
  {
    if constexpr (sizeof...(Rest) == 0)
      return body(ModelTag<First>{});
    else
      return k == K ? body(ModelTag<First>{}) : dispatch<K + 1, Rest...>(k, body);
  }
};

} // namespace mps
