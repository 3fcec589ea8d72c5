#pragma once
// Scenes (docs/design.md "Scenes and the one loop"). A scene builds a
// state: its particles, its box and its contact constants, from its own
// parameters (a spec), and knows no engine, integrator or loop; the protocol
// layer (protocol/) prepares, drives and measures it with one step cadence
// (protocol/cadence.hpp).
//
// A scene is a spec type S with
//   static constexpr SceneKind kind;
//   System build(const S&);            (a free function, found by lookup)
// make_scene(spec) builds it, stamps System::scene with S::kind and checks
// what every state must hold. The scenes: StickSlipSpec (stick_slip.hpp),
// BinaryCollisionSpec (binary_collision.hpp), CoolingSpec (cooling.hpp),
// ToyCageSpec (toy_cage.hpp); PackingSpec (packing.hpp) is built from a
// prepared stick-slip state, since a dense packing is made by dynamics.
#include <type_traits>
#include <utility>

#include "granref/core/scene_kind.hpp"
#include "granref/core/system.hpp"

namespace granref {

// Throws std::logic_error naming the scene if s breaks an invariant every
// state holds: particle arrays of one length, ranges inside them (grains
// first, then the fixed spheres, then the top plate's members), a positive
// box, a contact distance and k_n > 0.
void check_scene_state(const System& s, SceneKind kind);

template <class Spec, class = void>
struct is_scene : std::false_type {};
template <class Spec>
struct is_scene<Spec, std::void_t<decltype(Spec::kind), decltype(build(std::declval<const Spec&>()))>>
    : std::is_same<decltype(build(std::declval<const Spec&>())), System> {};

template <class Spec>
System make_scene(const Spec& spec) {
  static_assert(is_scene<Spec>::value, "a scene spec has a static kind and a free System build(const Spec&)");
  System s = build(spec);
  s.scene = Spec::kind;
  check_scene_state(s, Spec::kind);
  return s;
}

}  // namespace granref
