#pragma once
// The one random stream of an evolution run: xoshiro256** (Blackman & Vigna 2018), seeded through
// splitmix64. std:: distributions are implementation-defined, so the uniform draws are written here: the
// same seed gives the same run on every standard library. Only the engine's main thread draws from it,
// in a fixed order, so results never depend on thread scheduling (docs/GP.md "Reproducibility").
#include <array>
#include <cstdint>
#include <string>

namespace snakebot::gp {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);

  std::uint64_t next();  // 64 uniform bits
  double uniform01();    // uniform in [0, 1), 53-bit resolution
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  std::uint64_t below(std::uint64_t n);              // uniform integer in [0, n), unbiased; n > 0
  bool chance(double p) { return uniform01() < p; }  // true with probability p
  // A standard normal draw (Box–Muller from two uniform draws, nothing kept between calls).
  double normal();

  // The complete state as text ("xoshiro256** " + four hex words), for checkpoints; from_state reads it
  // back and throws std::invalid_argument for anything else.
  std::string state() const;
  static Rng from_state(const std::string& text);

  bool operator==(const Rng&) const = default;

 private:
  std::array<std::uint64_t, 4> s_{};
};

}  // namespace snakebot::gp
