#pragma once
// Process- and thread-level set-up of ODE (PHYSICS-NOTES "Threads"): dInitODE2 once per process,
// per-thread ODE data in every thread that steps a world, and error handlers that turn ODE's internal
// errors into exceptions instead of abort().
#include "sim/physics_failure.h"

namespace snakebot::sim::ode {

// Thrown (from inside ODE) when ODE reports an internal error or a failed internal check, which happens
// when the physics has become non-finite. The trial catches it and flags the result.
class OdeFailure : public PhysicsFailure {
 public:
  using PhysicsFailure::PhysicsFailure;
};

// Call before creating or stepping a world in the current thread. Cheap after the first call per thread.
void ensure_ode_ready();

}  // namespace snakebot::sim::ode
