// `pushbelt scenario`: check a scenario and print it resolved (every key, its value and its origin),
// print the reference scenario, or the key documentation (docs/scenario.md).
#include <iostream>

#include "sim/cli/cli.hpp"
#include "sim/run/run.hpp"
#include "sim/scenario/build_model.hpp"

namespace pushbelt {
namespace {

struct ScenarioOptions {
  ScenarioArgs scenario;
  bool doc = false;
  bool reference = false;
};

int run_scenario(const ScenarioOptions& o) {
  if (o.doc) {
    std::cout << scenario_documentation();
  } else if (o.reference) {
    std::cout << reference_scenario_text();
  } else {
    // The checks of `pushbelt run` too (the model's build and the run's length), so a scenario this
    // command accepts is one run accepts.
    const std::string text = resolved_scenario_yaml(o.scenario.file_or_reference(), o.scenario.overrides());
    check_run_plan(build_model(o.scenario.load()));
    std::cout << text;
  }
  return 0;
}

}  // namespace

Command add_scenario_command(CLI::App& parent) {
  auto o = std::make_shared<ScenarioOptions>();
  CLI::App* app = parent.add_subcommand("scenario", "Check a scenario and print it resolved, with the origin of every value");
  o->scenario.add_to(app);
  app->add_flag("--doc", o->doc, "Print the documentation of every key (Markdown, docs/scenario.md)");
  app->add_flag("--reference", o->reference, "Print the embedded reference scenario (assets/scenarios/p811.yaml)");
  return {app, [o] { return run_scenario(*o); }};
}

}  // namespace pushbelt
