#pragma once
// Compiled MuJoCo models, shared: a model is read-only while it is stepped (mj_step takes a const mjModel),
// so every trial of one configuration, on any thread, steps its own mjData against the same model. Models
// are compiled from MJCF text in memory (MuJoCo's virtual file system: no temporary files) once per process
// and text, and kept for the process (a run builds a handful: one per world seed, damage and step size).
#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace snakebot::sim::mujoco {

// The model of `mjcf` (sim/mujoco/mjcf.h). Throws std::logic_error if MuJoCo cannot compile it: the text is
// ours, so that is a bug, not bad input.
std::shared_ptr<const mjModel> compiled_model(const std::string& mjcf);

// MuJoCo's error and warning handlers, installed once: an error (e.g. an overflowing stack) becomes a
// PhysicsFailure instead of exit(); warnings (non-finite states, full buffers) are read from mjData by the
// scene, not printed. Called by compiled_model.
void ensure_mujoco_ready();

// An mjData of `model`, deleted with mj_deleteData.
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

}  // namespace snakebot::sim::mujoco
