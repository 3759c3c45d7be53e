// Checked preconditions for programmer errors inside core (user input is validated at the edges).
#pragma once

#include <source_location>
#include <stdexcept>
#include <string>

namespace omnicaster {

// Throws std::logic_error naming the function when a precondition does not hold.
inline void expect(bool ok, const char* what,
                   std::source_location where = std::source_location::current()) {
  if (!ok) throw std::logic_error(std::string(where.function_name()) + ": " + what);
}

}  // namespace omnicaster
