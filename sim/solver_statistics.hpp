// What the vehicle's solver did over the steps so far (sim/README.md, Solver): the rows it solved
// by kind and its iterations; the benchmarks report them per step.
#pragma once

namespace omnicaster {

struct SolverStatistics {
  long steps = 0;
  long joint_rows = 0;     // the multibodies' own rows: motors, suspension, rotors, limits
  long normal_rows = 0;    // the contacts' normal rows
  long friction_rows = 0;  // their friction rows
  long iterations = 0;
};

}  // namespace omnicaster
