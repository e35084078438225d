#include "gp/rng.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace snakebot::gp {
namespace {

constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// splitmix64 spreads a small seed (1, 2, ...) over the whole state, as the xoshiro authors recommend;
// it never yields the all-zero state, the one xoshiro cannot leave.
std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

constexpr const char* kStatePrefix = "xoshiro256** ";

}  // namespace

Rng::Rng(std::uint64_t seed) {
  for (auto& word : s_) word = splitmix64(seed);
}

std::uint64_t Rng::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double Rng::normal() {
  const double u1 = 1.0 - uniform01();  // in (0, 1], so the log is finite
  const double u2 = uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

std::uint64_t Rng::below(std::uint64_t n) {
  if (n == 0) throw std::invalid_argument("Rng::below(0)");
  // Rejecting the lowest (2^64 mod n) values leaves a multiple of n equally likely outcomes.
  const std::uint64_t threshold = (0 - n) % n;
  for (;;) {
    const std::uint64_t r = next();
    if (r >= threshold) return r % n;
  }
}

std::string Rng::state() const {
  return fmt::format("{}{:016x} {:016x} {:016x} {:016x}", kStatePrefix, s_[0], s_[1], s_[2], s_[3]);
}

Rng Rng::from_state(const std::string& text) {
  Rng rng;
  const std::string prefix = kStatePrefix;
  unsigned long long w[4];
  int used = 0;
  if (text.rfind(prefix, 0) != 0 ||
      std::sscanf(text.c_str() + prefix.size(), "%16llx %16llx %16llx %16llx%n", &w[0], &w[1], &w[2], &w[3], &used) !=
          4 ||
      prefix.size() + static_cast<std::size_t>(used) != text.size() || (w[0] | w[1] | w[2] | w[3]) == 0)
    throw std::invalid_argument(fmt::format("not an RNG state: '{}'", text));
  for (int k = 0; k < 4; ++k) rng.s_[k] = w[k];
  return rng;
}

}  // namespace snakebot::gp
