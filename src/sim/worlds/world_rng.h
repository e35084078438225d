#pragma once
// The worlds' random numbers. std::mt19937_64's sequence is fixed by the C++ standard, but the
// distributions are not (they may differ between standard libraries), so doubles are made by hand:
// the same world.seed builds the same world everywhere.
#include <cmath>
#include <cstdint>
#include <random>

namespace snakebot::sim::worlds {

class WorldRng {
 public:
  explicit WorldRng(long long seed) : engine_(static_cast<std::uint64_t>(seed)) {}
  // Uniform in [lo, hi): the top 53 bits of one draw.
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(engine_() >> 11) * 0x1p-53; }
  // Uniform integer in [0, n), n > 0.
  int below(int n) { return static_cast<int>(std::floor(uniform(0, n))); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace snakebot::sim::worlds
