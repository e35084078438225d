#pragma once
// The configuration's choices (the string-valued keys with a fixed set of values, configs/default.toml),
// each an enum class with its one table of names (core/choice.h). A table's order is the order an error
// lists the allowed values in; its first value is what a blank section (Config{}) holds.
#include <array>

#include "core/choice.h"

namespace snakebot {

// physics.engine: ODE, the reference (sim/ode/), or MuJoCo (sim/mujoco/, docs/MODEL.md "MuJoCo").
enum class Engine { Ode, Mujoco };
constexpr auto choices(Engine) {
  return std::to_array<ChoiceName<Engine>>({{Engine::Ode, "ode"}, {Engine::Mujoco, "mujoco"}});
}

// physics.solver: ODE's dWorldStep (exact, deterministic) or dWorldQuickStep.
enum class OdeSolver { Exact, Quick };
constexpr auto choices(OdeSolver) {
  return std::to_array<ChoiceName<OdeSolver>>({{OdeSolver::Exact, "exact"}, {OdeSolver::Quick, "quick"}});
}

// mujoco.servo: how MuJoCo follows the servo's velocity command (docs/MODEL.md "MuJoCo").
enum class MujocoServo { Constraint, Explicit, Actuator };
constexpr auto choices(MujocoServo) {
  return std::to_array<ChoiceName<MujocoServo>>({{MujocoServo::Constraint, "constraint"},
                                                 {MujocoServo::Explicit, "explicit"},
                                                 {MujocoServo::Actuator, "actuator"}});
}

enum class MujocoIntegrator { Euler, Implicit, Rk4 };  // mujoco.integrator
constexpr auto choices(MujocoIntegrator) {
  return std::to_array<ChoiceName<MujocoIntegrator>>(
      {{MujocoIntegrator::Euler, "euler"}, {MujocoIntegrator::Implicit, "implicit"}, {MujocoIntegrator::Rk4, "rk4"}});
}

enum class MujocoSolver { Newton, Cg, Pgs };  // mujoco.solver
constexpr auto choices(MujocoSolver) {
  return std::to_array<ChoiceName<MujocoSolver>>(
      {{MujocoSolver::Newton, "newton"}, {MujocoSolver::Cg, "cg"}, {MujocoSolver::Pgs, "pgs"}});
}

enum class MujocoCone { Pyramidal, Elliptic };  // mujoco.cone: the friction cone
constexpr auto choices(MujocoCone) {
  return std::to_array<ChoiceName<MujocoCone>>(
      {{MujocoCone::Pyramidal, "pyramidal"}, {MujocoCone::Elliptic, "elliptic"}});
}

// validity.launch_world: where the launch rule is judged in the obstacle worlds (ValidityParams).
enum class LaunchWorld { Flat, Trial };
constexpr auto choices(LaunchWorld) {
  return std::to_array<ChoiceName<LaunchWorld>>({{LaunchWorld::Flat, "flat"}, {LaunchWorld::Trial, "trial"}});
}

// validity.launch_damage: how the launch rule judges a body with limp damaged joints (ValidityParams).
enum class LaunchDamage { Trial, Controller };
constexpr auto choices(LaunchDamage) {
  return std::to_array<ChoiceName<LaunchDamage>>(
      {{LaunchDamage::Trial, "trial"}, {LaunchDamage::Controller, "controller"}});
}

// world.name: the arena around the body (docs/WORLDS.md).
enum class WorldKind { Flat, Boxes, Burial, Rugged, Pen, Tunnel };
constexpr auto choices(WorldKind) {
  return std::to_array<ChoiceName<WorldKind>>({{WorldKind::Flat, "flat"},
                                               {WorldKind::Boxes, "boxes"},
                                               {WorldKind::Burial, "burial"},
                                               {WorldKind::Rugged, "rugged"},
                                               {WorldKind::Pen, "pen"},
                                               {WorldKind::Tunnel, "tunnel"}});
}

// world.rugged_obstacles: fixed to the ground, or boxes the body can push.
enum class RuggedObstacles { Static, Dynamic };
constexpr auto choices(RuggedObstacles) {
  return std::to_array<ChoiceName<RuggedObstacles>>(
      {{RuggedObstacles::Static, "static"}, {RuggedObstacles::Dynamic, "dynamic"}});
}

// damage.mode: a damaged joint swings within its stops, or is locked straight (DamageParams).
enum class DamageMode { Limp, Frozen };
constexpr auto choices(DamageMode) {
  return std::to_array<ChoiceName<DamageMode>>({{DamageMode::Limp, "limp"}, {DamageMode::Frozen, "frozen"}});
}

// genome.segment_id: the terminal segment_ID is the joint's index (0..13) or the segment it turns (1..14).
enum class SegmentNumbering { Joint, Segment };
constexpr auto choices(SegmentNumbering) {
  return std::to_array<ChoiceName<SegmentNumbering>>(
      {{SegmentNumbering::Joint, "joint"}, {SegmentNumbering::Segment, "segment"}});
}

// genome.time: the terminal time counts control steps (seed Fig. 2) or seconds.
enum class TimeUnit { Steps, Seconds };
constexpr auto choices(TimeUnit) {
  return std::to_array<ChoiceName<TimeUnit>>({{TimeUnit::Steps, "steps"}, {TimeUnit::Seconds, "seconds"}});
}

// fitness.task: the fitness definition (docs/TASKS.md, tasks/task.h).
enum class TaskKind { Any, Forward, Tunnel, Head };
constexpr auto choices(TaskKind) {
  return std::to_array<ChoiceName<TaskKind>>(
      {{TaskKind::Any, "any"}, {TaskKind::Forward, "forward"}, {TaskKind::Tunnel, "tunnel"}, {TaskKind::Head, "head"}});
}

// fitness.confirm_engine: the confirming trial in physics.engine, or in the other engine.
enum class ConfirmEngine { Same, Other };
constexpr auto choices(ConfirmEngine) {
  return std::to_array<ChoiceName<ConfirmEngine>>({{ConfirmEngine::Same, "same"}, {ConfirmEngine::Other, "other"}});
}

// gp.local_search_method: the (1+λ) Gaussian search, NLopt's local Subplex or BOBYQA, or its global CRS2.
enum class LocalSearchMethod { Gaussian, Subplex, Bobyqa, Crs2 };
constexpr auto choices(LocalSearchMethod) {
  return std::to_array<ChoiceName<LocalSearchMethod>>({{LocalSearchMethod::Gaussian, "gaussian"},
                                                       {LocalSearchMethod::Subplex, "subplex"},
                                                       {LocalSearchMethod::Bobyqa, "bobyqa"},
                                                       {LocalSearchMethod::Crs2, "crs2"}});
}

// gp.local_search_constants: NLopt's parameters are each constant, or each distinct value (equal ones tied).
enum class LocalSearchConstants { Each, Distinct };
constexpr auto choices(LocalSearchConstants) {
  return std::to_array<ChoiceName<LocalSearchConstants>>(
      {{LocalSearchConstants::Each, "each"}, {LocalSearchConstants::Distinct, "distinct"}});
}

}  // namespace snakebot
