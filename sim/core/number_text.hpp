// Numbers as text: short for what a message says, exact for what is read back (an override's
// value, a plan's case), so every message and every generated value is written the same way.
#pragma once

#include <cstdio>
#include <string>

namespace pushbelt {

// Six significant digits, as printf's %g: enough for a message, never a value that is read back.
inline std::string short_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Seventeen significant digits: the text reads back as exactly `v` (any finite double).
inline std::string exact_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace pushbelt
