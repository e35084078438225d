#pragma once
// A run's history.csv for the report tests (test_report_convergence, test_report_run).
namespace snakebot::test {

// The columns `evolve` writes (and one the report does not know), three generations, and a blank line,
// which the reader skips.
inline constexpr const char* kHistory =
    "generation,best,mean,median,worst,evaluations,seconds,best_canonical\n"
    "0,12.5,3.1,2.0,0,200,1.5,(H 0) (V 0)\n"
    "1,20.25,6.0,4.0,0,200,3.0,(H 1) (V 0)\n"
    "\n"
    "2,31,9.5,7.0,0,200,4.5,(H 2) (V 0)\n";

}  // namespace snakebot::test
