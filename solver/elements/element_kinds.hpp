#pragma once
// The one list of finite-element kinds (solver/elements/element_kind.hpp).
// Everything that handles elements generically (the model's arrays, the
// element-forces stage and the gather, the run report, the stable-step
// check, the checkpoint, the outputs) loops over it at compile time: no
// virtual call in a hot loop, and a kind added here is handled everywhere
// that loops, or fails to compile where its interface is incomplete.
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <vector>

#include "solver/elements/shell_kind.hpp"
#include "solver/elements/tet/tet_kind.hpp"

namespace gfem {

template <ElementKind... Kinds>
struct KindList {
  static constexpr std::size_t size = sizeof...(Kinds);
};

// The order is the checkpoint's (tasks/checkpoint.hpp): a kind is appended.
using ElementKinds = KindList<ShellKind, TetKind>;

inline constexpr std::size_t kElementKindCount = ElementKinds::size;

namespace detail {
template <class Kind, class List>
struct IndexOf;
template <class Kind, class... Kinds>
struct IndexOf<Kind, KindList<Kinds...>> {
  static constexpr std::size_t value = [] {
    constexpr bool same[] = {std::is_same_v<Kind, Kinds>...};
    for (std::size_t k = 0; k < sizeof...(Kinds); ++k)
      if (same[k]) return k;
    return sizeof...(Kinds);
  }();
  static_assert(value < sizeof...(Kinds), "not an element kind of ElementKinds");
};
template <template <class> class Of, class List>
struct TupleOf;
template <template <class> class Of, class... Kinds>
struct TupleOf<Of, KindList<Kinds...>> {
  using type = std::tuple<Of<Kinds>...>;
};
}  // namespace detail

// The kind's place in ElementKinds: indexes per-kind arrays (run report,
// failure records).
template <class Kind>
inline constexpr std::size_t kind_index = detail::IndexOf<Kind, ElementKinds>::value;

// Calls body.template operator()<Kind>() for each kind, in list order:
//   for_each_element_kind([&]<class Kind>() { ... });
template <class Body>
void for_each_element_kind(Body&& body) {
  [&]<class... Kinds>(KindList<Kinds...>) { (body.template operator()<Kinds>(), ...); }(ElementKinds{});
}

// One value per kind, of a type that depends on it, looked up by kind.
template <template <class> class Of>
struct PerElementKind {
  typename detail::TupleOf<Of, ElementKinds>::type values;
  template <class Kind>
  Of<Kind>& of() {
    return std::get<kind_index<Kind>>(values);
  }
  template <class Kind>
  const Of<Kind>& of() const {
    return std::get<kind_index<Kind>>(values);
  }
};

template <class Kind>
using ArraysOf = typename Kind::Elements;
template <class Kind>
using StatesOf = std::vector<typename Kind::State>;
template <class Kind>
using CornerLoadsOf = CornerLoads<Kind::corners>;

// Every kind's element arrays: Model::elements.
using ElementArrays = PerElementKind<ArraysOf>;

}  // namespace gfem
