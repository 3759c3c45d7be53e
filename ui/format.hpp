// The front end's text of a number: every number a panel, a figure or a view label prints.
#pragma once

#include <string>

namespace omnicaster {

// printf `format` (one double conversion), with "−" (U+2212, as wide as a digit) for a minus
// sign, no "−0", and "∞", "−∞" or "NaN" for non-finite values.
std::string format_value(const char* format, double value);
// format_value with "%.<decimals>f" (decimals clamped to 0..12).
std::string format_number(double value, int decimals);

}  // namespace omnicaster
