// Scenes of the simulated belt: from the live state of a run (for frames during `pushbelt run`)
// or from what a run directory saved (scenario.yaml, blocks.csv with each block's pose and fields,
// rings.csv with every node and its tension). Fields come from the simulator: block compression,
// flank normal force, slip speed and radial position on the blocks, segment tension on the rings.
#pragma once

#include <string>

#include "render/fields.hpp"
#include "render/scene.hpp"
#include "sim/engine/data.hpp"
#include "sim/engine/model.hpp"
#include "sim/scenario/scenario.hpp"

namespace pushbelt {

// The belt as the run has it now; the scenario gives what the Model does not keep (the block
// mesh, the sheave outlines).
Scene build_simulated_scene(const Scenario& sc, const Model& m, const Data& d, Field field, CameraPreset camera);

// The belt as a run directory saved it at its end. Throws InputError naming the file when one is
// missing or not the format `pushbelt run` writes.
Scene build_run_directory_scene(const std::string& run_dir, Field field, CameraPreset camera);

}  // namespace pushbelt
