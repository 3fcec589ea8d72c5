// Scenes and the step cadence (scene/scene.hpp, protocol/cadence.hpp): every
// scene stamps its kind and holds the invariants of a state; the kind and
// the contact constants travel with a checkpoint; the cadence runs a loop's
// tasks in the order they were added, at their intervals, and stops.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include "granref/protocol/state.hpp"
#include "granref/engine/cell_list_engine.hpp"
#include "granref/engine/reference_engine.hpp"
#include "granref/io/checkpoint.hpp"
#include "granref/protocol/cadence.hpp"
#include "granref/scene/binary_collision.hpp"
#include "granref/scene/cooling.hpp"
#include "granref/scene/packing.hpp"
#include "granref/scene/toy_cage.hpp"
#include "support/scenes.hpp"

using namespace granref;

TEST_CASE("every scene stamps its kind on the state it builds", "[scene]") {
  const Params P = test::small_cell(20);
  CHECK(build_stick_slip(P).scene == SceneKind::stick_slip);
  CHECK(binary_collision(BinaryCollisionSpec{}).scene == SceneKind::collision);
  CoolingSpec gas;
  gas.N = 50;
  CHECK(cooling_gas(gas).scene == SceneKind::cooling);
  CHECK(toy_cage(ToyCageSpec{}).scene == SceneKind::toy);
  const System prepared = test::prepared<ReferenceEngine>(P);
  const System packed = packing(prepared, {0.3, 0.6, 3});
  CHECK(packed.scene == SceneKind::packing);
  CHECK(packed.history.size() == 0);  // every contact new
  CHECK(packed.p.vx[0] != prepared.p.vx[0]);
}

TEST_CASE("the collision scene builds its contact law and its oblique start from its own parameters", "[scene]") {
  BinaryCollisionSpec spec;
  spec.against_plate = true;
  spec.mu = 0.5;
  spec.gamma_t = 1.0;
  spec.damping = contact::Damping::mass_velocity;
  spec.v_extra = {0.0, 0.0, 0.25};
  spec.w0 = {0.0, -2.0, 0.0};
  const System s = binary_collision(spec);
  CHECK(s.contact.friction());
  CHECK(s.contact.tangential.k_t == spec.kt_over_kn * spec.k_n);
  // mass_velocity: the grain-fixed pair gets m_eff gamma_n with the grain-grain gamma_n
  const double gamma_n = s.contact.eta_grain_grain() / s.contact.m_eff_grain_grain();
  CHECK(s.contact.eta_of(Body::grain, Body::fixed) == s.contact.m_eff_of(Body::grain, Body::fixed) * gamma_n);
  CHECK(s.p.vz[0] == 0.25);
  CHECK(s.p.wy[0] == -2.0);
  CHECK(s.p.vx[0] == spec.speed);
}

TEST_CASE("a state that breaks an invariant is refused naming the scene", "[scene]") {
  System s = binary_collision(BinaryCollisionSpec{});
  SECTION("ranges out of order") {
    s.n_grains = 3;
    CHECK_THROWS_WITH(check_scene_state(s, SceneKind::collision),
                      Catch::Contains("scene 'collision'") && Catch::Contains("out of order"));
  }
  SECTION("a fixed sphere in the grain range") {
    s.p.body[1] = Body::fixed;
    s.n_grains = s.bottom_begin = s.bottom_end = 2;
    CHECK_THROWS_WITH(check_scene_state(s, SceneKind::collision), Catch::Contains("no grain"));
  }
  SECTION("no stiffness") {
    s.contact.k_n = 0.0;
    CHECK_THROWS_WITH(check_scene_state(s, SceneKind::collision), Catch::Contains("k_n > 0"));
  }
  SECTION("arrays of different lengths") {
    s.p.wz.pop_back();
    CHECK_THROWS_WITH(check_scene_state(s, SceneKind::collision), Catch::Contains("different lengths"));
  }
  CHECK(std::string(scene_name(parse_scene_kind("cooling"))) == "cooling");
  CHECK_THROWS_WITH(parse_scene_kind("sandpile"), Catch::Contains("accepted: stick_slip"));
}

TEST_CASE("a checkpoint keeps its scene kind and its own contact constants", "[scene][checkpoint]") {
  const Params P;  // the parameters describe no gas: the state's own table must survive
  CoolingSpec gas;
  gas.N = 40;
  gas.k_n = 250.0;
  gas.e = 0.7;
  const System s = cooling_gas(gas);
  const Checkpoint c = load_checkpoint_bytes(checkpoint_bytes(s, P, {{"kind", "test"}}), "gas");
  CHECK(c.system.scene == SceneKind::cooling);
  CHECK(c.system.contact.k_n == 250.0);
  CHECK(c.system.contact.eta_grain_grain() == s.contact.eta_grain_grain());
  CHECK(first_difference(c.system, s).empty());
  // The toy's power dashpot is a constant of its table too.
  ToyCageSpec toy;
  toy.eps = 0.2;
  const System t = toy_cage(toy);
  const Checkpoint ct = load_checkpoint_bytes(checkpoint_bytes(t, P, {{"kind", "test"}}), "toy");
  CHECK(ct.system.contact.dashpot_exponent == 0.4);
  CHECK(ct.system.scene == SceneKind::toy);
}

TEST_CASE("the cadence runs its tasks in order at their intervals and stops when told", "[scene][cadence]") {
  Cadence c(0.25);
  CHECK(c.steps_of(1.0) == 4);
  CHECK(c.steps_of(0.01) == 1);  // at least one step
  CHECK(c.steps_or_never(0.0) == 0);
  std::vector<std::string> log;
  int stepped = 0;
  c.each_step([&](long long k) { log.push_back("each " + std::to_string(k)); })
      .every(c.steps_of(0.5), [&](long long k) { log.push_back("half " + std::to_string(k)); })
      .every(c.steps_or_never(-1.0), [&](long long) { log.push_back("never"); });
  long long k = 3;  // a resumed loop: the count goes on from where it was
  const long long done = c.run(k, 6, [&] { ++stepped; });
  CHECK(done == 3);
  CHECK(k == 6);
  CHECK(stepped == 3);
  CHECK(log == std::vector<std::string>{"each 4", "half 4", "each 5", "each 6", "half 6"});
  log.clear();
  k = 0;
  c.run(k, 100, [&] { ++stepped; }, [&] { return k >= 2; });
  CHECK(k == 2);
  CHECK(log == std::vector<std::string>{"each 1", "each 2", "half 2"});
}

TEST_CASE("a frictionless preparation compresses as mu = 0 does and hands over a frictional packing at rest",
          "[scene][drive]") {
  // prepare.frictionless runs the compression on the frictionless model: the
  // packing must be bit for bit the one a mu = 0 scene prepares (same seed,
  // same normal law and damping), then carry the model's friction with no
  // history and no spin. Without the key the frictional compression differs.
  Params P0 = test::small_cell(60);
  Params P = P0;
  P.contact.mu = 0.5;
  P.prepare.frictionless = true;
  const System frictionless = test::prepared<CellListEngine>(P0);
  const System handed_over = test::prepared<CellListEngine>(P);
  CHECK(handed_over.contact.friction());
  CHECK(handed_over.contact.tangential.mu == 0.5);
  CHECK(handed_over.history.empty());
  CHECK(handed_over.p.x == frictionless.p.x);
  CHECK(handed_over.p.z == frictionless.p.z);
  CHECK(handed_over.top.Z == frictionless.top.Z);
  for (std::size_t i = 0; i < handed_over.n_grains; ++i) CHECK(handed_over.p.wx[i] == 0.0);
  P.prepare.frictionless = false;
  const System frictional = test::prepared<CellListEngine>(P);
  CHECK(frictional.top.Z != frictionless.top.Z);
}

TEST_CASE("the stick-slip scene refuses what it does not have, naming the keys", "[scene]") {
  // Its guard keeps grains from crossing a plate: the bound may not exceed the
  // plates' blocking overlap. It has no gravity, no flat wall, no material
  // constants (each for imported states). A case parses them; the scene refuses.
  Params P = test::small_cell(20);
  P.integrate.max_overlap = 0.2;
  CHECK_THROWS_WITH(build_stick_slip(P), Catch::Contains("integrate.max_overlap") && Catch::Contains("plate_block_overlap"));
  P = test::small_cell(20);
  P.gravity.z = -1.0;
  CHECK_THROWS_WITH(build_stick_slip(P), Catch::Contains("[gravity]"));
  P = test::small_cell(20);
  P.walls.push_back(WallParams{});
  CHECK_THROWS_WITH(build_stick_slip(P), Catch::Contains("[[wall]]"));
  P = test::small_cell(20);
  P.contact.normal = "hertz_material";
  P.contact.damping = "tsuji";
  P.materials.push_back(MaterialParams{1e4, 0.3});
  CHECK_THROWS_WITH(build_stick_slip(P), Catch::Contains("hertz_material"));
}
