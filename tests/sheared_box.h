// A small dissipative scene for the energy ledger's budget, shared by the
// tests of each law that books energy: 144 discs (radii 1-1.25 mm, seeded)
// on a 12 x 12 grid in a 3 cm box of four walls, local damping 0.3, dt
// safety 0.3; 30,000 steps compressed from the top and the right, then
// 30,000 sheared (top moving along x, right moving out). Contacts form,
// slide and break, so friction, the rolling terms, the dashpots and the
// damping all work.
#pragma once

#include "core/energy_ledger.h"
#include "core/world.h"

#include <random>

namespace sb::test {

// Runs the scene with `law` and returns its ledger; each_step(World&) is
// called after every step (for measures of the test's own).
template <class Law, class EachStep>
EnergyLedger run_sheared_box(const typename Law::Params& law, EachStep&& each_step) {
  WorldSettings s;
  s.local_damping = 0.3;
  s.dt_safety = 0.3;
  World w(s);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double L = 0.03;  // m
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) {
      DiscDef d;
      d.radius = 1.0e-3 + 0.25e-3 * u(rng);
      d.position = Vec2((i + 0.5) * L / 12, (j + 0.5) * L / 12);
      w.add_disc(d);
    }
  w.add_wall({Vec2(-0.01, 0), Vec2(L + 0.01, 0), Vec2(0, 0), 0});
  const Index top = w.add_wall({Vec2(-0.01, L), Vec2(L + 0.01, L), Vec2(0, 0), 0});
  const Index left = w.add_wall({Vec2(0, -0.01), Vec2(0, L + 0.01), Vec2(0, 0), 0});
  const Index right = w.add_wall({Vec2(L, -0.01), Vec2(L, L + 0.01), Vec2(0, 0), 0});
  w.set_law(LawTable<Law>(1, law));
  w.track_work(true);
  EnergyLedger ledger;
  for (int i = 0; i < 60000; ++i) {
    const bool shear = i > 30000;
    w.walls().vel[top] = Vec2(shear ? 0.001 : 0.0, -0.002);     // m/s
    w.walls().vel[right] = Vec2(shear ? 0.001 : -0.002, 0.0);  // m/s
    w.walls().vel[left] = Vec2(0.0, 0.0);
    w.step();
    ledger.add(w.step_work());
    each_step(w);
  }
  return ledger;
}

}  // namespace sb::test
