#pragma once
// The one configuration of a run. Its only defaults are configs/default.toml (compiled in): get them with
// load_config(). The seed's Table 1 values fill GpParams, its Table 2 values Body/Actuator/ContactParams.
#include <string>
#include <vector>

#include "core/config_choices.h"
#include "core/limits.h"

namespace snakebot {

struct BodyParams {  // seed Table 2: the Snakebot's morphology
  int segments{};
  double radius{};
  double segment_mass{};
  double length() const { return segments * 2.0 * radius; }  // end to end, spheres touching
};

struct ActuatorParams {  // seed Table 2: dAMotorEuler actuators and joint stops
  double max_force{};
  double stop_deg{};
  double gain{};
  double max_speed{};
};

struct ContactParams {
  double mu{};
  double stiffness{};  // N/m
  double damping{};    // N*s/m
  int max_contacts{};
  // Ours, 0 = off as the seed: the coefficient of rolling resistance (torque = coefficient x normal force x
  // segment radius), as ODE's dContactRolling; without it a sphere rolls on the ground as a free wheel.
  double rolling_resistance{};
};

struct PhysicsParams {
  Engine engine{};  // "ode" (the reference, sim/ode/) | "mujoco" (sim/mujoco/, docs/MODEL.md "MuJoCo")
  double gravity{};
  double erp{};        // ODE: world (joint) error reduction
  double cfm{};        // ODE: world (joint) constraint force mixing
  int substeps{};      // physics steps per control step, in either engine: where the servo command is refreshed
  OdeSolver solver{};  // ODE: "exact" | "quick"
};

// The MuJoCo engine's own settings (physics.engine = "mujoco"; docs/MODEL.md "MuJoCo"). Chosen by the
// physical criteria of that section, never by how gaits score.
struct MujocoParams {
  int inner_steps{};    // MuJoCo steps per physics sub-step (its step = sub-step / inner_steps)
  double servo_gain{};  // N*m*s/rad: the velocity servo's torque per rad/s of error, before the max_force clamp
  MujocoServo servo{};  // "constraint": ODE's AMotor, a velocity constraint bounded by max_force |
                        // "explicit": torque computed before each step | "actuator": MuJoCo velocity actuators
  MujocoIntegrator integrator{};  // "euler" | "implicit" | "rk4"
  MujocoSolver solver{};          // "newton" | "cg" | "pgs"
  int iterations{};
  double tolerance{};
  MujocoCone cone{};           // "pyramidal" | "elliptic"
  double impratio{};           // friction-to-normal impedance ratio
  double contact_timeconst{};  // s: solref of contacts (at least two MuJoCo steps: MuJoCo's safety bound)
  double contact_dampratio{};
  double solimp_dmin{};  // solimp of contacts and joint limits
  double solimp_dmax{};
  double solimp_width{};     // units
  double limit_timeconst{};  // s: solref of the joint stops (at least two MuJoCo steps)
  double servo_timeconst{};  // s: solref of the constraint servo (servo = "constraint"; at least two MuJoCo steps)
};

struct TrialParams {  // seed Table 1 / Fig. 2
  int steps{};
  double control_hz{};
  double control_dt() const { return 1.0 / control_hz; }
};

struct ValidityParams {
  double max_airborne_s{};
  double max_com_rise_diameters{};
  double max_segment_speed{};
  // Where the launch rule is judged in the worlds with obstacles a body can be lifted by or fall off
  // (boxes, burial, rugged, pen): "flat" = on flat ground, in a trial of its own; "trial" = in the
  // trial itself. The flat and tunnel worlds always judge it in the trial (docs/MODEL.md "Validity").
  LaunchWorld launch_world{};
  // How the launch rule judges a body with limp damaged joints (damage.mode "limp"): "trial" = as any
  // body, in the trial; "controller" = its flight is a launch only if the same controller also flies with
  // those joints frozen straight or with them working, so that hops the limp joints cause are not a launch
  // (docs/MODEL.md "Validity").
  LaunchDamage launch_damage{};
};

// The arena around the body: ground plus obstacles (docs/WORLDS.md). Sizes are in segment diameters,
// extents in body lengths, so that the worlds scale with the body.
struct WorldParams {
  WorldKind name{};             // flat, boxes, burial, rugged, pen, tunnel
  long long seed{};             // the same seed builds the same world
  int box_count{};              // boxes, burial: dynamic boxes (seed: 80)
  double box_size_diameters{};  // edge of a box
  double box_mass{};            // kg per box
  double settle_s{};            // dynamic boxes settle this long, the body held still, before the trial
  double pile_gap_diameters{};  // boxes: clear gap between the body's axis and each pile
  int pile_width_boxes{};       // boxes: columns of a pile's bottom layer
  int burial_width_boxes{};     // burial: columns of the bottom layer over the body
  int rugged_count{};           // rugged: obstacles (seed: 200)
  // rugged: "static" (fixed to the ground) or "dynamic" (boxes the body can push)
  RuggedObstacles rugged_obstacles{};
  double rugged_min_diameters{};  // rugged: obstacle edge, uniform in [min, max] (seed: 0.1 .. 1)
  double rugged_max_diameters{};
  double rugged_half_extent_bodies{};  // rugged: the square they are scattered over, around the start
  double wall_thickness_diameters{};   // pen, tunnel
  double pen_height_diameters{};       // seed: walls as high as one diameter
  double pen_margin_diameters{};       // clear space between the body at rest and the walls
  double tunnel_width_diameters{};     // clear width between the walls (seed: 3 diameters)
  double tunnel_length_bodies{};
  double tunnel_height_diameters{};
};

// Damaged joints lose both actuators (seed Section 3.3): "" none, "k:N" N joints spread evenly along the
// body, or "3,7,11" explicit joint indices (core/damage_spec.h).
struct DamageParams {
  std::string spec;
  // "limp": no torque, the joint swings within its stops (our reading of the seed's "complete loss of
  // functionality"); "frozen": the joint locked straight, as a seized gearbox would hold it.
  DamageMode mode{};
};

// How the genome's terminals are bound (docs/GENOME.md; gp::TerminalBinding).
struct GenomeParams {
  // "joint": joint index 0..13 (ours) | "segment": 1..14, the segment the joint turns (Fig. 1)
  SegmentNumbering segment_id{};
  TimeUnit time{};  // "steps": the step counter, as Fig. 2 | "seconds": t / trial.control_hz
};

struct FitnessParams {
  TaskKind task{};                 // any, forward, tunnel, head (docs/TASKS.md)
  double measure_from{};           // any/forward/tunnel: displacement counted from this fraction of the trial
  int confirm_finer{};             // the confirming trial's sub-steps = this x physics.substeps; 0 = none
  double confirm_top{};            // evolution: the share of a generation, from the best, confirmed exactly
  ConfirmEngine confirm_engine{};  // "same" physics.engine, or "other": the confirming trial in the other engine
  double min_joint_spread{};       // rad: a genome commanding its joints closer than this scores 0 ("unison")
  double head_window{};            // head: the final fraction of the trial the elevation is averaged over
  double head_target_diameters{};  // head: the elevation that scores 100 (seed: ~3 diameters)
  double head_drift_weight{};      // head: fitness lost per unit of centre-of-mass drift, relative to elevation
};

struct GpParams {  // seed Table 1
  int population{};
  int generations{};
  int stagnation{};
  double target_fitness{};
  int elite{};
  int tournament_size{};
  double tournament_ratio{};
  double mutation_ratio{};
  int init_min_depth{};
  int init_max_depth{};
  int max_depth{};
  int max_nodes{};
  long long seed{};
  // Beyond Table 1 (issue 16, docs/GP.md "Beyond Table 1"): 0 turns each off, which is the seed's GP.
  double constant_mutation_ratio{};  // per offspring: one constant moved by a Gaussian step
  double constant_sigma{};           // that step's standard deviation (constants live in [0, 2])
  int local_search_every{};          // every N generations, a (1+λ) search on the best genome's constants
  int local_search_trials{};         // λ: the trials of one such search
  // "gaussian" (the (1+λ) search), "subplex" / "bobyqa" (NLopt, local), "crs2" (NLopt, global)
  LocalSearchMethod local_search_method{};
  double local_search_shrink{};  // NLopt methods: first step x this per search since the best last improved
  // NLopt methods: "each" constant a parameter, or "distinct" values
  LocalSearchConstants local_search_constants{};
  int init_serpenoids{};   // generation 0 slots (after seed files) drawn as random compound serpenoids
  long long max_trials{};  // stop once this many trials are spent (0: no such rule)
};

struct Config {
  BodyParams body;
  ActuatorParams actuator;
  ContactParams contact;
  PhysicsParams physics;
  MujocoParams mujoco;
  TrialParams trial;
  ValidityParams validity;
  WorldParams world;
  DamageParams damage;
  GenomeParams genome;
  FitnessParams fitness;
  GpParams gp;
};

// Engine::Mujoco for Engine::Ode and the reverse (fitness.confirm_engine = "other", experiment transfer).
Engine other_engine(Engine engine);

// The physics step (s): one control step (1 / trial.control_hz) divided into physics.substeps. Both engines
// step at it (sim::SceneConfig::dt), the launch rule counts its airborne time in it, and the config checks
// MuJoCo's time constants against it; this is the one place it is computed.
double physics_step_seconds(const Config& config);

// The MuJoCo step (s): one physics step divided by mujoco.inner_steps (MuJoCo compiles it into its model).
double mujoco_step_seconds(const MujocoParams& mujoco, double physics_step);

// A string value given by a flag of its own (e.g. `--world boxes` for world.name): taken literally, and
// named by the flag in error messages.
struct FlagValue {
  std::string flag;   // "--world"
  std::string path;   // "world.name"
  std::string value;  // "boxes"
};

// Builds a Config from the embedded defaults, then `files` in order (a file to_toml wrote, e.g. `--config
// DIR/config.toml`, is read as recorded: ConfigText::recorded), then `overrides`
// ("section.key=value"), then `flags`. Throws UserError naming the file/flag, the key and the problem for
// unknown keys, wrong types, out-of-range values and inconsistent combinations.
Config load_config(const std::vector<std::string>& files = {}, const std::vector<std::string>& overrides = {},
                   const std::vector<FlagValue>& flags = {});

// A configuration already in memory: its TOML text and the name errors give it (a file's path).
struct ConfigText {
  std::string where;
  std::string text;
  // A text Snakebot wrote (to_toml: a run's config.toml, a checkpoint's config): only the keys of the
  // engine it names are read, and those the final engine does not read fall back to their defaults, so a
  // run recorded before a default of the other engine changed still reads as what it was.
  bool recorded = false;
};

// load_config for texts in memory: the defaults, then `texts` in order, then `overrides` and `flags`.
Config load_config_texts(const std::vector<ConfigText>& texts, const std::vector<std::string>& overrides = {},
                         const std::vector<FlagValue>& flags = {});

// The defaults overlaid with one recorded TOML text (a run's saved config.toml; see ConfigText::recorded),
// named `where` in errors. A text written before a key existed reads that key's default, so older runs still
// compare equal to new ones.
Config config_from_toml(const std::string& text, const std::string& where);

// config_from_toml of the file `path` (a run's config.toml).
Config load_recorded_config(const std::string& path);

// Every value of `config` its engine reads, as TOML, for DIR/config.toml (the other engine's keys are left
// out: the run did not use them); load_config({that file}) gives `config` back.
std::string to_toml(const Config& config);

}  // namespace snakebot
