// `pushbelt render`: a picture of the belt as a PNG, coloured by a field, from a camera preset.
// From a scenario it draws the assembled initial belt; drawing the simulated state of a run
// directory (the output of `pushbelt run`) is to come.
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "render/belt_scene.hpp"
#include "render/simulated_scene.hpp"
#include "render/camera.hpp"
#include "render/renderer.hpp"
#include "sim/cli/cli.hpp"
#include "sim/core/input_error.hpp"

namespace pushbelt {
namespace {

struct RenderCommandOptions {
  ScenarioArgs scenario;
  std::string out;
  std::string field = "radial-position";
  std::string camera = "isometric";
  int width = 1920;
  int height = 1080;
};

// The output must be a .png we can create: checked before the (slow) rendering.
void check_output_path(const std::string& out) {
  namespace fs = std::filesystem;
  std::string ext = fs::path(out).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".png") bad_option("--out", "'" + out + "' does not end in .png", "a writable file path ending in .png");
  std::error_code ec;
  if (fs::is_directory(out, ec)) bad_option("--out", "'" + out + "' is a directory", "a writable file path ending in .png");
  const bool existed = fs::exists(out, ec);
  FILE* f = std::fopen(out.c_str(), "ab");
  if (f == nullptr) {
    bad_option("--out", "cannot write '" + out + "': " + std::strerror(errno), "a writable file path ending in .png");
  }
  std::fclose(f);
  if (!existed) fs::remove(out, ec);
}

int run_render(const RenderCommandOptions& o) {
  const auto field = field_from_name(o.field);
  if (!field) bad_option("--field", "unknown field '" + o.field + "'", field_names_text());
  const auto camera = camera_preset_from_name(o.camera);
  if (!camera) bad_option("--camera", "unknown camera '" + o.camera + "'", camera_preset_names_text());
  const std::string size_range = "16 <= value <= " + std::to_string(max_image_size);
  if (o.width < 16 || o.width > max_image_size) bad_option("--width", std::to_string(o.width) + " is out of range", size_range);
  if (o.height < 16 || o.height > max_image_size) bad_option("--height", std::to_string(o.height) + " is out of range", size_range);
  std::error_code ec;
  const bool run_dir = !o.scenario.file.empty() && std::filesystem::is_directory(o.scenario.file, ec);
  if (run_dir && !o.scenario.sets.empty()) bad_option("--set", "a run directory is drawn as it was saved", "no --set with a run directory");
  check_output_path(o.out);

  const auto start = std::chrono::steady_clock::now();
  const Scene scene = run_dir ? build_run_directory_scene(o.scenario.file, *field, *camera)
                              : build_initial_belt_scene(o.scenario.load(), *field, *camera);
  RenderOptions ro;
  ro.width = o.width;
  ro.height = o.height;
  const Image image = render_scene(scene, ro);
  try {
    write_png(image, o.out);
  } catch (const ImageWriteError& e) {
    bad_option("--out", e.what(), "a writable file path ending in .png");
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("Wrote %s (%dx%d, field %s, camera %s, %zu blocks, %zu ring layers) in %.2f s\n", o.out.c_str(), o.width, o.height,
              o.field.c_str(), o.camera.c_str(), scene.blocks.size(), scene.rings.size(), seconds);
  if (!run_dir && *field != Field::radial_position) {
    std::printf("Note: %s is zero on the assembled initial belt; it comes from the simulator's run output.\n", o.field.c_str());
  }
  return 0;
}

}  // namespace

Command add_render_command(CLI::App& parent) {
  auto o = std::make_shared<RenderCommandOptions>();
  CLI::App* app = parent.add_subcommand("render", "Picture of the belt (PNG, off-screen): blocks, ring layers and sheaves coloured by a field");
  o->scenario.add_to(app);
  app->get_option("scenario")->description("Scenario file (YAML), or a run directory (needs the simulator's `pushbelt run` output); "
                                           "without it the embedded P811 reference scenario");
  app->add_option("--out", o->out, "Output file (.png)")->required();
  app->add_option("--field", o->field, "Colour by: " + field_names_text() + " (default radial-position)");
  app->add_option("--camera", o->camera, "Camera preset: " + camera_preset_names_text() + " (default isometric)");
  app->add_option("--width", o->width, "Image width [px] (default 1920)");
  app->add_option("--height", o->height, "Image height [px] (default 1080)");
  return {app, [o] { return run_render(*o); }};
}

}  // namespace pushbelt
