// The shared scenes of the tests and the benchmarks: the reference Model with overrides, and a
// loaded belt a few hundred steps in. Both build from the embedded reference scenario, so a test
// and a benchmark of the same scene measure the same thing.
#pragma once

#include <vector>

#include "sim/engine/data.hpp"
#include "sim/engine/model.hpp"
#include "sim/scenario/scenario.hpp"

namespace pushbelt::scenes {

// The embedded reference scenario (P811, MED) with `overrides`, as a Model.
Model reference_model(const std::vector<Override>& overrides = {});
// The reference scenario with deformable (plate) sheaves on both pulleys.
Model deformable_model(const std::vector<Override>& overrides = {});
// The assembled belt after `steps` steps: contacts closed, friction working.
Data loaded_belt(const Model& m, int steps = 300);
// Simulated time of one belt revolution at the model's primary speed, L / (omega_p Rp) [s].
double revolution_time(const Model& m);

}  // namespace pushbelt::scenes
