// Minimise a function of one variable on an interval by golden-section search.
#pragma once

#include <cmath>

namespace omnicaster {

// The x in [lo, hi] minimising f, to (hi − lo) · 0.618^iterations; f need only be unimodal near
// the optimum (a kink at the minimum is fine).
template <typename F>
double golden_section(F&& f, double lo, double hi, int iterations = 40) {
  const double inv_phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = lo, b = hi;
  double c = b - inv_phi * (b - a), d = a + inv_phi * (b - a);
  double fc = f(c), fd = f(d);
  for (int k = 0; k < iterations; ++k) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - inv_phi * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + inv_phi * (b - a), fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

}  // namespace omnicaster
