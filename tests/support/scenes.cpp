#include "tests/support/scenes.hpp"

#include "sim/engine/belt_assembly.hpp"
#include "sim/engine/step.hpp"
#include "sim/scenario/build_model.hpp"

namespace pushbelt::scenes {

Model reference_model(const std::vector<Override>& overrides) { return build_model(load_scenario(std::nullopt, overrides)); }

Model deformable_model(const std::vector<Override>& overrides) {
  std::vector<Override> sets{{"variator.primary.sheave.model", "plate"}, {"variator.secondary.sheave.model", "plate"}};
  sets.insert(sets.end(), overrides.begin(), overrides.end());
  return reference_model(sets);
}

Data loaded_belt(const Model& m, int steps) {
  Data d = make_data(m);
  assemble_belt(m, d);
  for (int k = 0; k < steps; ++k) step(m, d);
  return d;
}

double revolution_time(const Model& m) { return m.dims.belt_length / (m.pulley[primary].speed_target * m.path.Rp); }

}  // namespace pushbelt::scenes
