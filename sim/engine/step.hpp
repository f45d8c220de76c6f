// One time step of the element-level simulator, stage by stage (sim/step.cpp shows the whole
// pipeline), and the health check that stops a diverging run with a diagnosis.
#pragma once

#include <string>

#include "sim/engine/data.hpp"
#include "sim/engine/model.hpp"

namespace pushbelt {

// Advances d by one time step m.opt.dt.
void step(const Model& m, Data& d);

// Empty when the state is healthy; otherwise what went wrong, naming the body and the quantity
// (a non-finite value, a penetration beyond what the contact model can mean).
std::string check_health(const Model& m, const Data& d);

// Elastic energy stored in every contact and ring segment right now [J].
double elastic_energy(const Model& m, const Data& d);

}  // namespace pushbelt
