#pragma once
// The one configuration of a run. Its only defaults are configs/default.toml (compiled in): get them with
// load_config(). The seed's Table 1 values fill GpParams, its Table 2 values Body/Actuator/ContactParams.
#include <string>
#include <vector>

namespace snakebot {

struct BodyParams {       // seed Table 2: the Snakebot's morphology
  int segments{};
  double radius{};
  double segment_mass{};
  double length() const { return segments * 2.0 * radius; }  // end to end, spheres touching
};

struct ActuatorParams {   // seed Table 2: dAMotorEuler actuators and joint stops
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
};

struct PhysicsParams {
  double gravity{};
  double erp{};
  double cfm{};
  int substeps{};
  std::string solver;
};

struct TrialParams {      // seed Table 1 / Fig. 2
  int steps{};
  double control_hz{};
  double control_dt() const { return 1.0 / control_hz; }
};

struct ValidityParams {
  double max_airborne_s{};
  double max_com_rise_diameters{};
  double max_segment_speed{};
};

struct FitnessParams {
  std::string task;
};

struct GpParams {         // seed Table 1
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
};

struct Config {
  BodyParams body;
  ActuatorParams actuator;
  ContactParams contact;
  PhysicsParams physics;
  TrialParams trial;
  ValidityParams validity;
  FitnessParams fitness;
  GpParams gp;
};

// Builds a Config from the embedded defaults, then `files` in order, then `overrides`
// ("section.key=value"). Throws UserError naming the file/flag, the key and the problem for unknown keys,
// wrong types and out-of-range values.
Config load_config(const std::vector<std::string>& files = {}, const std::vector<std::string>& overrides = {});

// Every value of `config` as TOML, for DIR/config.toml; load_config({that file}) gives `config` back.
std::string to_toml(const Config& config);

}  // namespace snakebot
