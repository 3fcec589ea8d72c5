// Rattler/backbone classification (docs/protocol.md "Rattlers and backbone") on constructed
// configurations, and the Q rescaling of rattler velocities (Protocol 6).
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>

#include "granref/core/random.hpp"
#include "granref/engine/reference_engine.hpp"
#include "granref/observe/rattlers.hpp"
#include "granref/scene/stick_slip.hpp"
#include "support/scenes.hpp"

using namespace granref;

TEST_CASE("persistence counts samples exactly at the threshold", "[rattlers]") {
  PersistentContacts pc;
  for (int k = 0; k < 10; ++k) {
    std::vector<std::pair<int, int>> c = {{0, 1}};
    if (k < 9) c.emplace_back(0, 2);  // 9 of 10 samples: persistent at 0.9
    if (k < 8) c.emplace_back(1, 2);  // 8 of 10: not
    pc.add_sample(c);
  }
  CHECK(pc.n_samples() == 10);
  CHECK(pc.persistent(0.9) == std::vector<std::pair<int, int>>{{0, 1}, {0, 2}});
  CHECK(pc.persistent(0.8) == std::vector<std::pair<int, int>>{{0, 1}, {0, 2}, {1, 2}});
  CHECK(pc.persistent(1.0) == std::vector<std::pair<int, int>>{{0, 1}});
}

TEST_CASE("removing a grain below 4 contacts cascades to its neighbours and stops at the backbone", "[rattlers]") {
  // Plates 0-3; grain A = 4 touches all four plates; B = 5 touches A and
  // plates 0, 1 and C; C = 6 touches B and plates 2, 3 (3 contacts).
  // C goes first, which leaves B with 3: B goes too; A keeps its 4 plates.
  // Plate grain 7 touches nothing and still is no rattler.
  std::vector<Body> body = {Body::fixed, Body::fixed, Body::top_plate, Body::top_plate,
                            Body::grain,        Body::grain,        Body::grain,     Body::fixed};
  const std::vector<std::pair<int, int>> pc = {{0, 4}, {1, 4}, {2, 4}, {3, 4}, {4, 5}, {0, 5},
                                               {1, 5}, {5, 6}, {2, 6}, {3, 6}};
  const auto r = classify_rattlers(body, pc, 4);
  CHECK(r == std::vector<int>{0, 0, 0, 0, 0, 1, 1, 0});
  // Without C's deficit (one more plate contact) nothing cascades.
  auto pc2 = pc;
  pc2.emplace_back(1, 6);
  CHECK(classify_rattlers(body, pc2, 4) == std::vector<int>{0, 0, 0, 0, 0, 0, 0, 0});
  // The limit is a parameter: with 5 required, A (4 plates) goes as well.
  CHECK(classify_rattlers(body, pc2, 5) == std::vector<int>{0, 0, 0, 0, 1, 1, 1, 0});
}

TEST_CASE("a grain in a slightly expanded cage inside a compressed crystal is the only rattler", "[rattlers]") {
  // FCC crystal, nearest neighbours at a = 0.99 d (every contact compressed by
  // 0.01 d), 4 x 4 x 4 cubic cells, periodic in x and y; the two lowest and
  // two highest layers are plate grains. The 12 neighbours of a central grain
  // are pushed radially out by 0.03 d: the centre loses every contact, each
  // shell grain loses 5 of 12 and keeps 7 > 4.
  Params P;
  const double a = 0.99, c = a * std::sqrt(2.0);
  const int nc = 4;
  P.scene.Lx = P.scene.Ly = nc * c;
  System s;
  s.box = {P.scene.Lx, P.scene.Ly};
  s.contact = contact_model_for(P);
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  for (int iz = 0; iz < nc; ++iz)
    for (int iy = 0; iy < nc; ++iy)
      for (int ix = 0; ix < nc; ++ix)
        for (const auto& b : basis) {
          const double z = (iz + b[2]) * c;
          const Body kind = z < c - 1e-9 ? Body::fixed : z > (nc - 1) * c - 0.5 * c + 1e-9 ? Body::top_plate
                                                                                              : Body::grain;
          s.p.add((ix + b[0]) * c, (iy + b[1]) * c, z, kind);
        }
  s.n_grains = s.p.size();  // every particle is "mobile" for the kinetic helpers; plates by body
  const double cx = 2 * c, cy = 2 * c, cz = 2 * c;  // a lattice site in the middle
  int centre = -1;
  for (std::size_t i = 0; i < s.p.size(); ++i)
    if (std::abs(s.p.x[i] - cx) + std::abs(s.p.y[i] - cy) + std::abs(s.p.z[i] - cz) < 1e-9) centre = int(i);
  REQUIRE(centre >= 0);
  REQUIRE(s.p.body[centre] == Body::grain);
  int shell = 0;
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    const double dx = s.p.x[i] - cx, dy = s.p.y[i] - cy, dz = s.p.z[i] - cz;
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (r > 1e-9 && r < a + 1e-9) {
      ++shell;
      s.p.x[i] += 0.03 * dx / r; s.p.y[i] += 0.03 * dy / r; s.p.z[i] += 0.03 * dz / r;
    }
  }
  REQUIRE(shell == 12);

  ReferenceEngine engine({s.box, s.contact, P.integrate.skin});
  PersistentContacts pc;
  for (int k = 0; k < 10; ++k) pc.add_sample(engine.contact_pairs(s.p));  // a static crystal: every sample alike
  const auto persistent = pc.persistent(0.9);
  const auto r = classify_rattlers(s.p.body, persistent, 4);
  int n_rattlers = 0;
  for (std::size_t i = 0; i < r.size(); ++i) n_rattlers += r[i];
  CHECK(r[centre] == 1);
  CHECK(n_rattlers == 1);
  // Undo the expansion of the cage: the centre is caged tightly, no rattler left.
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    const double dx = s.p.x[i] - cx, dy = s.p.y[i] - cy, dz = s.p.z[i] - cz;
    const double r0 = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (r0 > 1e-9 && r0 < a + 0.03 + 1e-9) {
      s.p.x[i] -= 0.03 * dx / r0; s.p.y[i] -= 0.03 * dy / r0; s.p.z[i] -= 0.03 * dz / r0;
    }
  }
  PersistentContacts tight;
  tight.add_sample(engine.contact_pairs(s.p));
  const auto r2 = classify_rattlers(s.p.body, tight.persistent(0.9), 4);
  CHECK(std::count(r2.begin(), r2.end(), 1) == 0);
}

TEST_CASE("Q rescaling touches only rattlers and scales their kinetic energy by Q squared", "[rattlers][property]") {
  const Params P = test::small_cell(60);
  const System base = build_stick_slip(P);
  rc::prop("any Q, any set of rattlers", [&] {
    const double Q = *rc::gen::map(rc::gen::inRange(1, 4000), [](int k) { return k / 400.0; });  // (0, 10]
    const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1u << 30);
    System s = base;
    Rng rng(seed, 5);
    std::vector<int> flag(s.p.size(), 0);
    for (std::size_t i = 0; i < s.n_grains; ++i) {
      s.p.vx[i] = rng.normal(); s.p.vy[i] = rng.normal(); s.p.vz[i] = rng.normal();
      flag[i] = rng.uniform() < 0.2;
    }
    const System before = s;
    const double K_r = kinetic_energy_of(s, flag, GrainSet::rattlers);
    const double K_b = kinetic_energy_of(s, flag, GrainSet::backbone);
    rescale_rattlers(s, flag, Q);
    // Each velocity component is one multiplication (relative error <= 2^-53);
    // the sum of squares then agrees to a few ulps: 1e-14 relative is ~50 ulps.
    RC_ASSERT(std::abs(kinetic_energy_of(s, flag, GrainSet::rattlers) - Q * Q * K_r) <= 1e-14 * Q * Q * K_r);
    RC_ASSERT(kinetic_energy_of(s, flag, GrainSet::backbone) == K_b);
    for (std::size_t i = 0; i < s.p.size(); ++i) {
      if (flag[i]) {
        RC_ASSERT(s.p.vx[i] == Q * before.p.vx[i]);
      } else {
        RC_ASSERT(s.p.vx[i] == before.p.vx[i]);
        RC_ASSERT(s.p.vy[i] == before.p.vy[i]);
        RC_ASSERT(s.p.vz[i] == before.p.vz[i]);
      }
      RC_ASSERT(s.p.x[i] == before.p.x[i]);
    }
  });
}
