#include "sim/run/run_directory.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/core/input_error.hpp"
#include "sim/core/output_file.hpp"
#include "sim/run/run_files.hpp"

namespace pushbelt {
namespace {

namespace fs = std::filesystem;

// The text of a regular file that is not a symlink; nullopt-like empty flag otherwise.
bool read_plain_file(const fs::path& p, std::string& text) {
  struct stat st {};
  if (::lstat(p.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
  std::ifstream in(p, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return true;
}

}  // namespace

void prepare_run_directory(const std::string& dir, const std::string& scenario_yaml, bool force, const std::string& option) {
  const std::string allowed = "an empty or new folder, a run folder of the same scenario, or --force to replace a run";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw InputError("command line", 0, option, "cannot create the folder '" + dir + "'" + (ec ? ": " + ec.message() : std::string()),
                     "a writable folder path");
  }
  // What is there besides the files others put beside a run (validate's run.log, the frames).
  std::vector<std::string> foreign;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name != run_files::log && name != run_files::frames) foreign.push_back(name);
  }
  if (ec) throw InputError("command line", 0, option, "cannot list the folder '" + dir + "': " + ec.message(), "a readable folder");
  std::string previous;
  const bool same_scenario = read_plain_file(fs::path(dir) / run_files::scenario, previous) && previous == scenario_yaml;
  if (!foreign.empty() && !same_scenario) {
    if (!force) {
      std::string names;
      for (std::size_t i = 0; i < foreign.size() && i < 5; ++i) names += (i ? ", " : "") + foreign[i];
      if (foreign.size() > 5) names += ", ...";
      throw InputError("command line", 0, option,
                       "the folder '" + dir + "' is not empty (" + names + ") and is not a run of this scenario", allowed);
    }
    // Forced: the files a run writes go below; anything else stays and is left alone.
  }
  // A directory where a run file belongs cannot be replaced: refused before the run starts.
  for (const std::string& name : run_files::written_files()) {
    const fs::path p = fs::path(dir) / name;
    if (fs::is_directory(fs::symlink_status(p, ec))) {
      throw InputError("command line", 0, option, "'" + p.string() + "' is a directory, where the run writes a file",
                       "a folder without directories named like the run files");
    }
  }
  // The stale files, summary.json first: unlink removes a symlink itself, never its target.
  const fs::path summary = fs::path(dir) / run_files::summary;
  if (::unlink(summary.c_str()) != 0 && errno != ENOENT) {
    throw InputError("command line", 0, option, "cannot remove the old '" + summary.string() + "': " + std::strerror(errno),
                     "a writable folder");
  }
  std::vector<std::string> stale = run_files::written_files();
  stale.push_back(run_files::checkpoint);  // a checkpoint of the old run must not be resumed into the new one
  for (const std::string& name : stale) {
    const fs::path p = fs::path(dir) / name;
    if (::unlink(p.c_str()) != 0 && errno != ENOENT) {
      throw InputError("command line", 0, option, "cannot remove the old '" + p.string() + "': " + std::strerror(errno), "a writable folder");
    }
  }
  try {
    atomic_write_file((fs::path(dir) / run_files::scenario).string(), scenario_yaml);
  } catch (const WriteError& e) {
    throw InputError("command line", 0, option, e.what(), "a writable folder path");
  }
}

}  // namespace pushbelt
