// One time step of the element-level simulator, stage by stage (sim/engine/step.cpp shows the
// whole pipeline, its barriers and its switches).
#pragma once

#include <string>

#include "sim/engine/data.hpp"
#include "sim/engine/health.hpp"
#include "sim/engine/model.hpp"

namespace pushbelt {

// Advances d by one time step m.opt.dt.
void step(const Model& m, Data& d);

// Every contact and ring force of the current state, without moving anything (serial: call it
// outside a parallel region). The energy books and the pulleys are not touched.
void evaluate_forces(const Model& m, Data& d);

// Elastic energy stored in every contact and ring segment right now [J].
double elastic_energy(const Model& m, const Data& d);

}  // namespace pushbelt
