// The text of a number in messages and terminal output: the shortest of the stream's default
// six significant digits ("0.02", "1e-05", "inf"). The front end has its own (ui/format.hpp),
// files their exact one (app/files/toml_helpers.hpp).
#pragma once

#include <sstream>
#include <string>

namespace omnicaster {

inline std::string number_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace omnicaster
