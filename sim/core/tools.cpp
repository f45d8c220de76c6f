#include "sim/core/tools.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace pushbelt {
namespace {

// Debian's python3-matplotlib belongs to /usr/bin/python3 (the python3 first on PATH may not have it).
constexpr const char* default_python = "/usr/bin/python3";

}  // namespace

std::string project_script(const std::string& name, const char* env_override) {
  if (const char* env = env_override ? std::getenv(env_override) : nullptr) return env;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "scripts/" + name;
  for (std::filesystem::path dir = exe.parent_path(); !dir.empty() && dir != dir.root_path(); dir = dir.parent_path()) {
    // The checkout (build/pushbelt), or an installed prefix (bin/pushbelt, share/pushbelt/scripts).
    for (const std::filesystem::path candidate : {dir / "scripts" / name, dir / "share" / "pushbelt" / "scripts" / name}) {
      if (std::filesystem::exists(candidate)) return candidate.string();
    }
  }
  return (exe.parent_path().parent_path() / "scripts" / name).string();
}

std::string plot_python() {
  const char* env_python = std::getenv("PUSHBELT_PYTHON");
  return env_python ? env_python : default_python;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  return out;
}

}  // namespace pushbelt
