// Scenes of the belt from a scenario: the assembled initial belt on the rigid path (blocks evenly
// spaced on the pitch line at the operating ratio, every ring layer on its offset curve, the four
// sheaves), and the sheave shapes the mesh generator writes. The simulator's state will fill the
// same Scene from its per-block poses and fields and its ring nodes.
#pragma once

#include "pulleys/sheave_mesh.hpp"
#include "render/fields.hpp"
#include "render/scene.hpp"
#include "sim/scenario/scenario.hpp"

namespace pushbelt {

enum class PulleyRole { primary, secondary };

// The drawn sheave of a pulley set: bore just inside the lowest block bottom at the smallest
// running radius, rim above the saddles at the largest, face at the wedge angle. The scenario
// has no sheave dimensions beyond these, so they are derived and documented here:
// inner = min radius + block bottom (negative) - 3 mm, outer = max radius + saddle height + 1 mm
// (both rims scaled down together if they would touch across the centre distance), 6 mm of body
// behind the face at the rim.
SheaveShape sheave_shape(const Scenario& scenario, PulleyRole pulley);

// The pulleys at the scenario's operating ratio: axes at the origin and at (a, 0, 0), belt planes
// shifted by the misalignment (zero at the aligned ratio), each pulley's two sheaves placed so the
// groove is the block's pitch width at the running radius.
std::vector<PulleyDrawing> pulley_drawings(const Scenario& scenario);

// The block mesh a scenario's belt uses: the mesh file of belt.block.mesh, or the parametric block.
TriangleMesh scenario_block_mesh(const Scenario& scenario);

// The assembled belt before any simulation: block_count() blocks at even pitch-line spacing along
// the belt curve, both ring packs (layer k at saddle_height + (k + 1/2) ring thickness outside the
// pitch line, packs at +-(neck_width + rings.width)/2 across), the sheaves. Radial position is the
// distance from the nearer pulley axis; the other fields are zero until the simulator gives them.
Scene build_initial_belt_scene(const Scenario& scenario, Field field = Field::radial_position,
                               CameraPreset camera = CameraPreset::isometric);

// Copies label, unit and display scale of `field` into the scene.
void set_scene_field(Scene& scene, Field field);

}  // namespace pushbelt
