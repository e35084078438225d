#pragma once
// Nanoseconds spent inside the physics engines (collision detection and stepping, ODE or MuJoCo), summed
// over all worlds and threads since the start of the process. The benchmarks use it to show the share of
// time spent outside the engine (docs/PERFORMANCE.md).
#include <atomic>
#include <chrono>

namespace snakebot::sim {

inline std::atomic<long long> g_physics_ns{0};

inline long long physics_time_ns() { return g_physics_ns.load(std::memory_order_relaxed); }

// Adds the time from its construction to its destruction (also when an exception leaves the step).
class PhysicsTimer {
 public:
  PhysicsTimer() : start_(std::chrono::steady_clock::now()) {}
  ~PhysicsTimer() {
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start_);
    g_physics_ns.fetch_add(ns.count(), std::memory_order_relaxed);
  }
  PhysicsTimer(const PhysicsTimer&) = delete;
  PhysicsTimer& operator=(const PhysicsTimer&) = delete;

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace snakebot::sim
