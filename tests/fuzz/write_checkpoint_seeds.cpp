// Writes the checkpoint fuzzer's seed states into a folder (the repo's are
// tests/fuzz/corpus_checkpoint/; rewrite them when the format's version
// changes, which the replay test reports):
//   build/release/tests/write_checkpoint_seeds tests/fuzz/corpus_checkpoint
// Two tiny worlds, a few kB each, that between them fill every section of
// the format: a started one of plain discs (pairs, histories, the energy
// bookkeeping, loads), and one of clumps with bonds, a hand exclusion, a
// disabled wall and a rolling law over two materials.
#include "core/world.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace sb;

namespace {

constexpr double kBox = 0.01;  // m, side of the box of walls

void add_box(World& w, int material) {
  w.add_wall({Vec2(0, 0), Vec2(kBox, 0), Vec2(0, 0), material});
  w.add_wall({Vec2(kBox, 0), Vec2(kBox, kBox), Vec2(0, 0), material});
  w.add_wall({Vec2(kBox, kBox), Vec2(0, kBox), Vec2(0, 0), material});
  w.add_wall({Vec2(0, kBox), Vec2(0, 0), Vec2(0, 0), material});
}

LinearLaw::Params linear() {
  LinearLaw::Params p;
  p.normal = {1e6, 0.1, 0.0, true};
  p.tangential = {1e6, 0.0, 0.0, 0.5};
  return p;
}

// Nine discs settling in the box under gravity, touching from the start.
std::string discs() {
  WorldSettings s;
  s.gravity = Vec2(0.0, -200.0);  // m/s^2: contacts within the few steps
  s.local_damping = 0.05;
  World w(s);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      DiscDef d;
      d.radius = (1.6 + 0.1 * i) * 1e-3;
      d.position = Vec2((i + 0.5) * kBox / 3, (j + 0.5) * kBox / 3);
      d.omega = 1.0 * (i - j);
      w.add_disc(d);
    }
  add_box(w, 0);
  w.set_law(LawTable<LinearLaw>(1, linear()));
  w.track_work(true);
  w.set_loads([](World& world) { world.loads().force[0] += Vec2(0.01, 0.0); });
  w.run(40);
  std::ostringstream out;
  w.save(out, "seed: discs");
  return out.str();
}

// Four two-pebble clumps, three bonded discs of a second material, one
// pair excluded by hand, the left wall taken out; rolling friction.
std::string clumps() {
  WorldSettings s;
  s.gravity = Vec2(0.0, -200.0);
  World w(s);
  for (int i = 0; i < 4; ++i) {
    BodyDef b;
    b.position = Vec2(3e-3 + (i % 2) * 4e-3, 2.5e-3 + (i / 2) * 4e-3);
    b.angle = 0.4 * i;
    b.mass = 4e-5;     // kg, about two 1 mm discs of 2600 kg/m^3, 1 m thick
    b.inertia = 2e-11;  // kg m^2
    const Index body = w.add_body(b);
    w.add_shape({body, Vec2(-0.8e-3, 0.0), 1e-3, 0});
    w.add_shape({body, Vec2(0.8e-3, 0.0), 1e-3, 0});
  }
  Index prev = -1;
  for (int k = 0; k < 3; ++k) {
    DiscDef d;
    d.radius = 0.5e-3;
    d.position = Vec2(0.6e-3, 2e-3 + k * 1e-3);
    d.material = 1;
    const Index shape = w.bodies().first_shape[static_cast<std::size_t>(w.add_disc(d))];
    if (prev >= 0) w.add_bond({prev, shape, 1e5, 1e5, 1e50, 1e50});
    prev = shape;
  }
  w.exclude_pair(0, 2);  // a pebble of the first clump and one of the second
  add_box(w, 1);
  RollingFrictionLaw::Params p;
  p.normal = linear().normal;
  p.tangential = linear().tangential;
  p.rolling = {2e5, 0.5, 0.05, 0.05, 1e-5, 0.02};
  LawTable<RollingFrictionLaw> table(2, p);
  p.tangential.mu = 0.0;
  table.set(0, 1, p);
  table.set(1, 1, p);
  w.set_law(table);
  w.run(20);
  w.disable_wall(3);
  w.run(10);
  std::ostringstream out;
  w.save(out, "seed: clumps");
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: write_checkpoint_seeds <folder>\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  for (const auto& [name, bytes] : {std::pair{"discs.state", discs()}, std::pair{"clumps.state", clumps()}}) {
    std::ofstream(dir / name, std::ios::binary) << bytes;
    std::printf("%s: %zu bytes\n", (dir / name).c_str(), bytes.size());
  }
  return 0;
}
