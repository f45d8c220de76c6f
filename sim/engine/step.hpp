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

// Starts the energy books of a run on the assembled state d: the stored energy (kinetic plus
// elastic) from one force evaluation on a copy, so the run itself is neither moved nor its
// spring-sliders advanced. The records start empty: the first step's trapezoid
// (contact/step_dissipation.hpp) takes the dampers and frictions before it as zero, half a step of
// their power, and the spring-sliders start unstretched.
void start_energy_books(const Model& m, Data& d);

}  // namespace pushbelt
