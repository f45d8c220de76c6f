// The project's own scripts and the programs they run: found from the executable's place in the
// checkout, so a report or a plot works from any working directory.
#pragma once

#include <string>
#include <vector>

namespace pushbelt {

// A script of the project's scripts/ folder, found upwards from the executable (the build
// directory sits in the checkout; an installed prefix has it in share/pushbelt/scripts), or the
// path in the environment variable `env_override`.
std::string project_script(const std::string& name, const char* env_override);
// The Python that has matplotlib: PUSHBELT_PYTHON, else /usr/bin/python3 (Debian's packages).
std::string plot_python();
// s in single quotes for /bin/sh.
std::string shell_quote(const std::string& s);
// "a,b,c" -> {"a", "b", "c"}, the items as written.
std::vector<std::string> split_list(const std::string& text);

}  // namespace pushbelt
