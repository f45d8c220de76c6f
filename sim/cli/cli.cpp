#include "sim/cli/cli.hpp"

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "sim/core/input_error.hpp"
#include "sim/core/output_file.hpp"

namespace pushbelt {

void ScenarioArgs::add_to(CLI::App* app) {
  app->add_option("scenario", file, "Scenario file (YAML); without it the embedded P811 reference scenario");
  app->add_option("--set", sets, "Override a scenario key: key.path=value (repeatable)")->take_all()->allow_extra_args(false);
}

std::optional<std::string> ScenarioArgs::file_or_reference() const {
  if (file.empty()) return std::nullopt;
  return file;
}

std::vector<Override> ScenarioArgs::overrides() const {
  std::vector<Override> out;
  for (const std::string& s : sets) out.push_back(parse_override(s));
  return out;
}

Scenario ScenarioArgs::load() const { return load_scenario(file_or_reference(), overrides()); }

void bad_option(const std::string& option, const std::string& problem, const std::string& allowed) {
  throw InputError("command line", 0, option, problem, allowed);
}

void prepare_output_directory(const std::string& out, const std::string& what) {
  if (out.empty()) bad_option("--out", what + " needs an output directory", "a writable directory path");
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  const std::filesystem::path probe = std::filesystem::path(out) / ".pushbelt_write_test";
  if (ec || !std::filesystem::is_directory(out) || !std::ofstream(probe)) {
    bad_option("--out", "cannot write to the directory '" + out + "'", "a writable directory path");
  }
  std::filesystem::remove(probe, ec);
}

int cli_main(int argc, char** argv) {
  // A file-size limit (ulimit -f) or a full disk must end in a write error naming the file, not in
  // SIGXFSZ killing the process half way through a file.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"pushbelt: element-level and reduced models of the metal pushbelt CVT"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "pushbelt 0.1.0");

  // Every subcommand, in the order of `pushbelt --help`.
  std::vector<Command> commands;
  commands.push_back(add_geometry_command(app));
  commands.push_back(add_scenario_command(app));
  commands.push_back(add_run_command(app));
  commands.push_back(add_reduced_command(app));
  commands.push_back(add_shift_experiment_command(app));
  commands.push_back(add_experiment_command(app));
  commands.push_back(add_validate_command(app));
  commands.push_back(add_render_command(app));
  commands.push_back(add_mesh_command(app));
  commands.push_back(add_sweep_command(app));

  // CLI11 reports a misspelt command only as "a subcommand is required"; name it instead.
  if (argc > 1 && argv[1][0] != '-') {
    std::string known;
    bool found = false;
    for (const Command& c : commands) {
      found = found || c.app->get_name() == argv[1];
      known += (known.empty() ? "" : ", ") + c.app->get_name();
    }
    if (!found) {
      std::cerr << "pushbelt: unknown command '" << argv[1] << "' (commands: " << known << ")\n";
      return exit_bad_input;
    }
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    std::cerr << "pushbelt: " << e.what() << "\n" << "Run with --help for the usage.\n";
    return exit_bad_input;
  }

  try {
    for (const Command& c : commands) {
      if (c.app->parsed()) return c.run();
    }
  } catch (const InputError& e) {
    std::cerr << "pushbelt: error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const WriteError& e) {
    std::cerr << "pushbelt: error: " << e.what() << " (the outputs are incomplete: there is no summary.json)\n";
    return exit_write_failed;
  } catch (const std::exception& e) {
    std::cerr << "pushbelt: failed: " << e.what() << "\n";
    return 1;
  }
  return 1;
}

}  // namespace pushbelt
