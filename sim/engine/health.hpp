// The health check that stops a diverging run with a diagnosis (sim/run/run.cpp calls it every
// few steps).
#pragma once

#include <string>

#include "sim/engine/data.hpp"
#include "sim/engine/model.hpp"

namespace pushbelt {

// Empty when the state is healthy; otherwise what went wrong, naming the body and the quantity
// (a non-finite value, a penetration beyond what the contact model can mean).
std::string check_health(const Model& m, const Data& d);

}  // namespace pushbelt
