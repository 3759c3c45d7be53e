// Checked preconditions for programmer errors inside core (user input is validated at the edges).
#pragma once

#include <stdexcept>
#include <string>

namespace omnicaster {

// Throws std::logic_error naming the calling function when a precondition does not hold.
// (__builtin_FUNCTION rather than std::source_location: clang 14 with libstdc++ 12 lacks the
// latter.)
inline void expect(bool ok, const char* what, const char* function = __builtin_FUNCTION()) {
  if (!ok) throw std::logic_error(std::string(function) + ": " + what);
}

}  // namespace omnicaster
