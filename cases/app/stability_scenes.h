// The scenes of `shearband stability` (stability.h), one function each,
// and the pieces they share: a hexagonal packing in a box of walls
// (cases/specimens/scene.h) pressed by its top platen, and the run that
// tracks the energy ledger while the scene steps.
#pragma once

#include "cases/app/stability.h"
#include "cases/specimens/scene.h"
#include "core/world.h"

#include <functional>
#include <memory>
#include <vector>

namespace sb::cases {

// How big the scenes are.
struct SceneSize {
  int columns = 10;         // discs in a long row of the packings (short rows hold one less)
  int rows = 10;            // rows of the packings
  std::int64_t steps = 2000;  // tracked steps
};

// A scene's world, built and ready to step.
struct SceneWorld {
  std::unique_ptr<World> world;
  // Steps before the ledger starts (radius expansion), may be empty.
  std::function<void(World&)> prepare;
};

// One row of the table: its name, its description, and how it runs.
struct Scene {
  std::string name;
  std::string what;
  std::function<void(SceneOutcome&, const SceneSize&)> run;
};

std::vector<Scene> stability_scenes();

// Builds the world (an InputError here stops the scene before its first
// step), prepares it, then takes size.steps steps with the energy ledger
// on; fills o from what happened.
void run_tracked(SceneOutcome& o, const SceneSize& size, const std::function<SceneWorld()>& build);

}  // namespace sb::cases
