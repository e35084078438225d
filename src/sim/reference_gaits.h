#pragma once
// Hand-designed controllers: the compound-serpenoid gait (Tesch et al. 2009), the best human design the
// GP has to beat, and constant postures (used by the benchmark to time a trial without a genome).
// Both take the same inputs as a genome: the control step t and the joint index j.
#include <cmath>
#include <span>

#include "sim/controller.h"

namespace snakebot::sim {

// H(j,t) = amp_h sin(omega_t t + omega_s j), V(j,t) = amp_v sin(omega_t t + omega_s j + phase);
// omega_t in radians per control step, omega_s in radians per joint.
struct SerpenoidParams {
  double amp_h = 0.0, amp_v = 0.0, omega_t = 0.0, omega_s = 0.0, phase = 0.0;
};

class SerpenoidController : public Controller {
 public:
  explicit SerpenoidController(const SerpenoidParams& p) : p_(p) {}
  void desired_angles(int t, std::span<double> h, std::span<double> v) override {
    for (std::size_t j = 0; j < h.size(); ++j) {
      double arg = p_.omega_t * t + p_.omega_s * static_cast<double>(j);
      h[j] = p_.amp_h * std::sin(arg);
      v[j] = p_.amp_v * std::sin(arg + p_.phase);
    }
  }

 private:
  SerpenoidParams p_;
};

class ConstantController : public Controller {
 public:
  ConstantController(double h, double v) : h_(h), v_(v) {}
  void desired_angles(int, std::span<double> h, std::span<double> v) override {
    for (auto& x : h) x = h_;
    for (auto& x : v) x = v_;
  }

 private:
  double h_, v_;
};

}  // namespace snakebot::sim
