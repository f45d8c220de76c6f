// The translation of a Scenario (the user's SI parameters) into the engine's immutable Model:
// block and ring models, pulleys, contact laws, deformable sheaves, the time step.
#pragma once

#include "sim/engine/model.hpp"
#include "sim/scenario/scenario.hpp"

namespace pushbelt {

// Sets up the deformable sheaves of both pulleys from the scenario (the block and contact models
// must be built). Throws InputError for an influence table that cannot be used.
void build_sheave_deflection(const Scenario& s, Model& m);

// Builds the Model. Throws InputError for what cannot be simulated (naming the scenario key): a
// time step above the critical estimate, a belt that cannot be assembled.
Model build_model(const Scenario& s);

// Tension of both ring packs together at assembly, S = 2 F tan(beta) / wrap for the clamping force
// of the force-controlled pulley at zero torque: the state in which the belt has its play [N].
double assembly_tension(const Scenario& s, const BeltPath& path);

}  // namespace pushbelt
