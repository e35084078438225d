#include "core/config.h"

#include <fmt/format.h>

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "core/damage_spec.h"
#include "core/error.h"
#include "core/files.h"
#include "default_config_toml.h"

namespace snakebot {
namespace {

// One entry per config key: where it lives in Config, its kind and its allowed range (or values).
// The embedded default.toml must define exactly these keys; a test checks it.
struct Field {
  std::string path;  // "section.key"
  std::function<void(Config&, const toml::node&, const std::string& where)> set;
  std::function<std::string(const Config&)> get;
};

template <class Section, class T>
T& member(Config& c, Section Config::*section, T Section::*m) {
  return c.*section.*m;
}

// A TOML basic string with the escapes it needs, so that to_toml reads back.
std::string toml_string(const std::string& s) {
  std::ostringstream os;
  os << toml::value<std::string>(s);
  return os.str();
}

std::string describe(const toml::node& n) {
  std::ostringstream os;
  n.visit([&](const auto& v) { os << v; });
  return os.str();
}

// An integer key stored as int or long long; the range is checked on the 64-bit value TOML reads, so an
// int field never wraps.
template <class Section, class Int>
Field int_field(std::string path, Section Config::*section, Int Section::*m, long long lo, long long hi) {
  Field f;
  f.path = path;
  f.set = [=](Config& c, const toml::node& n, const std::string& where) {
    auto v = n.value_exact<int64_t>();
    if (!v) throw UserError(fmt::format("{}: {}: expected an integer, got {}", where, path, describe(n)));
    if (*v < lo || *v > hi)
      throw UserError(fmt::format("{}: {}: {} is out of range [{}, {}]", where, path, *v, lo, hi));
    member(c, section, m) = static_cast<Int>(*v);
  };
  f.get = [=](const Config& c) { return fmt::format("{}", c.*section.*m); };
  return f;
}

template <class Section>
Field real_field(std::string path, Section Config::*section, double Section::*m, double lo, double hi) {
  Field f;
  f.path = path;
  f.set = [=](Config& c, const toml::node& n, const std::string& where) {
    std::optional<double> v;
    if (n.is_floating_point()) v = n.as_floating_point()->get();
    if (n.is_integer()) v = static_cast<double>(n.as_integer()->get());
    if (!v) throw UserError(fmt::format("{}: {}: expected a number, got {}", where, path, describe(n)));
    if (!std::isfinite(*v) || *v < lo || *v > hi)
      throw UserError(fmt::format("{}: {}: {} is out of range [{}, {}]", where, path, *v, lo, hi));
    member(c, section, m) = *v;
  };
  // "{}" is the shortest text that reads back to the same double; keep a '.' so TOML reads a float.
  f.get = [=](const Config& c) {
    std::string s = fmt::format("{}", c.*section.*m);
    if (s.find_first_of(".eE") == std::string::npos) s += ".0";
    return s;
  };
  return f;
}

// A choice (core/config_choices.h): its name parsed here, the one place a config's text becomes its value.
template <class Section, Choice E>
Field choice_field(std::string path, Section Config::*section, E Section::*m) {
  Field f;
  f.path = path;
  f.set = [=](Config& c, const toml::node& n, const std::string& where) {
    auto v = n.value_exact<std::string>();
    if (!v) throw UserError(fmt::format("{}: {}: expected a string, got {}", where, path, describe(n)));
    const std::optional<E> value = parse_choice<E>(*v);
    if (!value)
      throw UserError(
          fmt::format("{}: {}: \"{}\" is not one of {}", where, path, *v, fmt::join(choice_names<E>(), ", ")));
    member(c, section, m) = *value;
  };
  f.get = [=](const Config& c) { return fmt::format("\"{}\"", c.*section.*m); };
  return f;
}

// A free string; its meaning is checked with the rest of the config (check_consistency). An integer is
// taken as its decimal text, so that `--set damage.spec=3` means joint 3.
template <class Section>
Field string_field(std::string path, Section Config::*section, std::string Section::*m) {
  Field f;
  f.path = path;
  f.set = [=](Config& c, const toml::node& n, const std::string& where) {
    auto v = n.value_exact<std::string>();
    if (!v && n.is_integer()) v = std::to_string(n.as_integer()->get());
    if (!v) throw UserError(fmt::format("{}: {}: expected a string, got {}", where, path, describe(n)));
    member(c, section, m) = *v;
  };
  f.get = [=](const Config& c) { return toml_string(c.*section.*m); };
  return f;
}

const std::vector<Field>& fields() {
  using C = Config;
  static const std::vector<Field> all = {
      int_field("body.segments", &C::body, &BodyParams::segments, 2, kMaxSegments),
      real_field("body.radius", &C::body, &BodyParams::radius, 1e-3, 10),
      real_field("body.segment_mass", &C::body, &BodyParams::segment_mass, 1e-3, 1e3),
      real_field("actuator.max_force", &C::actuator, &ActuatorParams::max_force, 0, 1e4),
      real_field("actuator.stop_deg", &C::actuator, &ActuatorParams::stop_deg, 1, 85),
      real_field("actuator.gain", &C::actuator, &ActuatorParams::gain, 0, 1e4),
      real_field("actuator.max_speed", &C::actuator, &ActuatorParams::max_speed, 0, 1e3),
      real_field("contact.mu", &C::contact, &ContactParams::mu, 0, 1e3),
      real_field("contact.stiffness", &C::contact, &ContactParams::stiffness, 1, 1e9),
      real_field("contact.damping", &C::contact, &ContactParams::damping, 0, 1e9),
      int_field("contact.max_contacts", &C::contact, &ContactParams::max_contacts, 1, 16),
      real_field("contact.rolling_resistance", &C::contact, &ContactParams::rolling_resistance, 0, 1),
      choice_field("physics.engine", &C::physics, &PhysicsParams::engine),
      real_field("physics.gravity", &C::physics, &PhysicsParams::gravity, 0, 100),
      real_field("physics.erp", &C::physics, &PhysicsParams::erp, 0, 1),
      real_field("physics.cfm", &C::physics, &PhysicsParams::cfm, 0, 1),
      int_field("physics.substeps", &C::physics, &PhysicsParams::substeps, 1, 1000),
      choice_field("physics.solver", &C::physics, &PhysicsParams::solver),
      int_field("mujoco.inner_steps", &C::mujoco, &MujocoParams::inner_steps, 1, 1000),
      real_field("mujoco.servo_gain", &C::mujoco, &MujocoParams::servo_gain, 0, 1e6),
      choice_field("mujoco.servo", &C::mujoco, &MujocoParams::servo),
      choice_field("mujoco.integrator", &C::mujoco, &MujocoParams::integrator),
      choice_field("mujoco.solver", &C::mujoco, &MujocoParams::solver),
      int_field("mujoco.iterations", &C::mujoco, &MujocoParams::iterations, 1, 10000),
      real_field("mujoco.tolerance", &C::mujoco, &MujocoParams::tolerance, 0, 1),
      choice_field("mujoco.cone", &C::mujoco, &MujocoParams::cone),
      real_field("mujoco.impratio", &C::mujoco, &MujocoParams::impratio, 1e-3, 1e6),
      real_field("mujoco.contact_timeconst", &C::mujoco, &MujocoParams::contact_timeconst, 1e-5, 10),
      real_field("mujoco.contact_dampratio", &C::mujoco, &MujocoParams::contact_dampratio, 1e-3, 100),
      real_field("mujoco.solimp_dmin", &C::mujoco, &MujocoParams::solimp_dmin, 1e-4, 0.9999),
      real_field("mujoco.solimp_dmax", &C::mujoco, &MujocoParams::solimp_dmax, 1e-4, 0.9999),
      real_field("mujoco.solimp_width", &C::mujoco, &MujocoParams::solimp_width, 0, 10),
      real_field("mujoco.limit_timeconst", &C::mujoco, &MujocoParams::limit_timeconst, 1e-5, 10),
      real_field("mujoco.servo_timeconst", &C::mujoco, &MujocoParams::servo_timeconst, 1e-5, 10),
      int_field("trial.steps", &C::trial, &TrialParams::steps, 1, 100000),
      real_field("trial.control_hz", &C::trial, &TrialParams::control_hz, 0.1, 1e4),
      real_field("validity.max_airborne_s", &C::validity, &ValidityParams::max_airborne_s, 0, 1e6),
      real_field("validity.max_com_rise_diameters", &C::validity, &ValidityParams::max_com_rise_diameters, 0, 1e6),
      real_field("validity.max_segment_speed", &C::validity, &ValidityParams::max_segment_speed, 0, 1e6),
      choice_field("validity.launch_world", &C::validity, &ValidityParams::launch_world),
      choice_field("validity.launch_damage", &C::validity, &ValidityParams::launch_damage),
      choice_field("world.name", &C::world, &WorldParams::name),
      int_field("world.seed", &C::world, &WorldParams::seed, 0, std::numeric_limits<int64_t>::max()),
      int_field("world.box_count", &C::world, &WorldParams::box_count, 0, 10000),
      real_field("world.box_size_diameters", &C::world, &WorldParams::box_size_diameters, 0.05, 20),
      real_field("world.box_mass", &C::world, &WorldParams::box_mass, 1e-3, 1e3),
      real_field("world.settle_s", &C::world, &WorldParams::settle_s, 0, 60),
      real_field("world.pile_gap_diameters", &C::world, &WorldParams::pile_gap_diameters, 0.5, 100),
      int_field("world.pile_width_boxes", &C::world, &WorldParams::pile_width_boxes, 1, 100),
      int_field("world.burial_width_boxes", &C::world, &WorldParams::burial_width_boxes, 1, 100),
      int_field("world.rugged_count", &C::world, &WorldParams::rugged_count, 0, 100000),
      choice_field("world.rugged_obstacles", &C::world, &WorldParams::rugged_obstacles),
      real_field("world.rugged_min_diameters", &C::world, &WorldParams::rugged_min_diameters, 0.01, 20),
      real_field("world.rugged_max_diameters", &C::world, &WorldParams::rugged_max_diameters, 0.01, 20),
      real_field("world.rugged_half_extent_bodies", &C::world, &WorldParams::rugged_half_extent_bodies, 0.6, 100),
      real_field("world.wall_thickness_diameters", &C::world, &WorldParams::wall_thickness_diameters, 0.05, 100),
      real_field("world.pen_height_diameters", &C::world, &WorldParams::pen_height_diameters, 0.01, 100),
      real_field("world.pen_margin_diameters", &C::world, &WorldParams::pen_margin_diameters, 0.1, 1000),
      real_field("world.tunnel_width_diameters", &C::world, &WorldParams::tunnel_width_diameters, 1.1, 1000),
      real_field("world.tunnel_length_bodies", &C::world, &WorldParams::tunnel_length_bodies, 0.1, 1000),
      real_field("world.tunnel_height_diameters", &C::world, &WorldParams::tunnel_height_diameters, 0.01, 100),
      string_field("damage.spec", &C::damage, &DamageParams::spec),
      choice_field("damage.mode", &C::damage, &DamageParams::mode),
      choice_field("genome.segment_id", &C::genome, &GenomeParams::segment_id),
      choice_field("genome.time", &C::genome, &GenomeParams::time),
      choice_field("fitness.task", &C::fitness, &FitnessParams::task),
      int_field("fitness.confirm_finer", &C::fitness, &FitnessParams::confirm_finer, 0, 16),
      real_field("fitness.confirm_top", &C::fitness, &FitnessParams::confirm_top, 0, 1),
      choice_field("fitness.confirm_engine", &C::fitness, &FitnessParams::confirm_engine),
      real_field("fitness.min_joint_spread", &C::fitness, &FitnessParams::min_joint_spread, 0, 1),
      real_field("fitness.measure_from", &C::fitness, &FitnessParams::measure_from, 0, 0.9),
      real_field("fitness.head_window", &C::fitness, &FitnessParams::head_window, 0.01, 1),
      real_field("fitness.head_target_diameters", &C::fitness, &FitnessParams::head_target_diameters, 0.01, 1000),
      real_field("fitness.head_drift_weight", &C::fitness, &FitnessParams::head_drift_weight, 0, 1e6),
      int_field("gp.population", &C::gp, &GpParams::population, 2, kMaxPopulation),
      int_field("gp.generations", &C::gp, &GpParams::generations, 0, kMaxGenerations),
      int_field("gp.stagnation", &C::gp, &GpParams::stagnation, 1, 1000000),
      real_field("gp.target_fitness", &C::gp, &GpParams::target_fitness, 0, 1e9),
      int_field("gp.elite", &C::gp, &GpParams::elite, 0, 1000000),
      int_field("gp.tournament_size", &C::gp, &GpParams::tournament_size, 1, 1000),
      real_field("gp.tournament_ratio", &C::gp, &GpParams::tournament_ratio, 0, 1),
      real_field("gp.mutation_ratio", &C::gp, &GpParams::mutation_ratio, 0, 1),
      int_field("gp.init_min_depth", &C::gp, &GpParams::init_min_depth, 1, 30),
      int_field("gp.init_max_depth", &C::gp, &GpParams::init_max_depth, 1, 30),
      int_field("gp.max_depth", &C::gp, &GpParams::max_depth, 1, 60),
      int_field("gp.max_nodes", &C::gp, &GpParams::max_nodes, 1, kMaxExpressionNodes),
      int_field("gp.seed", &C::gp, &GpParams::seed, 0, std::numeric_limits<int64_t>::max()),
      real_field("gp.constant_mutation_ratio", &C::gp, &GpParams::constant_mutation_ratio, 0, 1),
      real_field("gp.constant_sigma", &C::gp, &GpParams::constant_sigma, 1e-6, 2),
      int_field("gp.local_search_every", &C::gp, &GpParams::local_search_every, 0, 1000),
      int_field("gp.local_search_trials", &C::gp, &GpParams::local_search_trials, 1, 10000),
      choice_field("gp.local_search_method", &C::gp, &GpParams::local_search_method),
      choice_field("gp.local_search_constants", &C::gp, &GpParams::local_search_constants),
      real_field("gp.local_search_shrink", &C::gp, &GpParams::local_search_shrink, 0.001, 1),
      int_field("gp.init_serpenoids", &C::gp, &GpParams::init_serpenoids, 0, 1000000),
      int_field("gp.max_trials", &C::gp, &GpParams::max_trials, 0, 1000000000000LL),
  };
  return all;
}

const Field* find_field(const std::string& path) {
  for (const auto& f : fields())
    if (f.path == path) return &f;
  return nullptr;
}

// Where each key got its value last (a file, "--set k=v", a flag), for errors found after loading.
using Sources = std::map<std::string, std::string>;

// Applies every leaf of `table` (two levels: [section] key = value) to `config`.
// With `keep`, a key for which keep(path) is false is checked but not applied.
void apply_table(Config& config, const toml::table& table, const std::string& where, Sources& sources,
                 const std::function<bool(const std::string&)>& keep = {}) {
  for (const auto& [section, node] : table) {
    const auto* sub = node.as_table();
    if (!sub) throw UserError(fmt::format("{}: {}: unknown key (expected a [section])", where, section.str()));
    for (const auto& [key, value] : *sub) {
      std::string path = fmt::format("{}.{}", section.str(), key.str());
      const Field* f = find_field(path);
      if (!f) throw UserError(fmt::format("{}: {}: unknown key", where, path));
      if (keep && !keep(path)) {
        Config scratch;  // still checked, so a bad value in a recorded text is an error all the same
        f->set(scratch, value, where);
        continue;
      }
      f->set(config, value, where);
      sources[path] = where;
    }
  }
}

// The choice a recorded text names at `node`, or `fallback` where it names none (or none there is: its own
// key's check reports that).
template <Choice E>
E named_or(toml::node_view<const toml::node> node, E fallback) {
  const std::optional<std::string> name = node.value_exact<std::string>();
  return name ? parse_choice<E>(*name).value_or(fallback) : fallback;
}

toml::table parse_toml(const std::string& text, const std::string& where) {
  try {
    return toml::parse(text, where);
  } catch (const toml::parse_error& e) {
    throw UserError(
        fmt::format("{}:{}:{}: {}", where, e.source().begin.line, e.source().begin.column, e.description()));
  }
}

// Keys that only one engine reads (docs/MODEL.md "MuJoCo"): a value other than the default under the other
// engine would be silently ignored, so it is an error instead.
const std::vector<std::string>& ode_only_keys() {
  static const std::vector<std::string> keys = {"physics.erp",
                                                "physics.cfm",
                                                "physics.solver",
                                                "contact.stiffness",
                                                "contact.damping",
                                                "contact.max_contacts",
                                                "contact.rolling_resistance"};
  return keys;
}

// Whether a configuration of physics.engine `engine` and fitness.confirm_engine `confirm_engine` reads the
// key `path`: the ODE-only keys and mujoco.* belong to one engine each, every other key to both; a
// confirming trial in the other engine reads both engines' keys.
bool engine_reads(Engine engine, ConfirmEngine confirm_engine, const std::string& path) {
  if (confirm_engine == ConfirmEngine::Other) return true;
  if (path.rfind("mujoco.", 0) == 0) return engine == Engine::Mujoco;
  if (std::find(ode_only_keys().begin(), ode_only_keys().end(), path) != ode_only_keys().end())
    return engine == Engine::Ode;
  return true;
}

bool engine_reads(const Config& c, const std::string& path) {
  return engine_reads(c.physics.engine, c.fitness.confirm_engine, path);
}

const Config& default_config() {
  static const Config defaults = [] {
    Config d;
    Sources ignored;
    apply_table(d, parse_toml(embedded::default_config_toml, "default.toml"), "default.toml", ignored);
    return d;
  }();
  return defaults;
}

void check_engine_keys(const Config& c, const Sources& sources) {
  for (const Field& f : fields()) {
    if (engine_reads(c, f.path) || f.get(c) == f.get(default_config())) continue;
    if (c.physics.engine == Engine::Mujoco)
      throw UserError(
          fmt::format("{}: {}: {} is an ODE setting; physics.engine \"mujoco\" cannot honour it "
                      "(its contacts are set by mujoco.*)",
                      sources.at(f.path), f.path, f.get(c)));
    throw UserError(
        fmt::format("{}: {}: {} is a MuJoCo setting; physics.engine \"ode\" cannot honour it "
                    "(set physics.engine = \"mujoco\")",
                    sources.at(f.path), f.path, f.get(c)));
  }
}

// Where the values of `keys` came from, for an error about how they relate: each source that set one of
// them ("--set gp.population=4", a file, a flag), once, in the order of `keys`; default.toml only when
// nothing else did. Not the last source given, which need not be about these keys at all.
std::string origins(const Sources& sources, std::initializer_list<const char*> keys) {
  std::vector<std::string> from;
  for (const char* key : keys) {
    const auto it = sources.find(key);
    if (it != sources.end() && it->second != "default.toml" &&
        std::find(from.begin(), from.end(), it->second) == from.end())
      from.push_back(it->second);
  }
  return from.empty() ? std::string("default.toml") : fmt::format("{}", fmt::join(from, ", "));
}

void check_consistency(const Config& c, const Sources& sources) {
  check_engine_keys(c, sources);
  // MuJoCo silently stiffens no constraint beyond a time constant of two steps (its "refsafe"): a shorter
  // one would not be the contact asked for.
  if (c.fitness.confirm_engine == ConfirmEngine::Other && c.fitness.confirm_finer == 0)
    throw UserError(
        fmt::format("{}: fitness.confirm_engine \"other\" needs a confirming trial "
                    "(fitness.confirm_finer >= 1; 1 = the same sub-steps)",
                    sources.at("fitness.confirm_engine")));
  if (c.physics.engine == Engine::Mujoco || c.fitness.confirm_engine == ConfirmEngine::Other) {
    // The MuJoCo step of the trials MuJoCo runs: the first ones, or the confirming ones at
    // confirm_finer x the sub-steps.
    const double step = mujoco_step_seconds(c.mujoco, physics_step_seconds(c)) /
                        (c.physics.engine == Engine::Mujoco ? 1 : c.fitness.confirm_finer);
    const std::pair<const char*, double> constants[] = {{"mujoco.contact_timeconst", c.mujoco.contact_timeconst},
                                                        {"mujoco.limit_timeconst", c.mujoco.limit_timeconst},
                                                        {"mujoco.servo_timeconst", c.mujoco.servo_timeconst}};
    for (const auto& [key, tc] : constants) {
      if (tc < 2 * step)
        throw UserError(
            fmt::format("{}: {}: {} s is below two MuJoCo steps ({} s); MuJoCo cannot honour it "
                        "(raise mujoco.inner_steps or physics.substeps)",
                        sources.at(key), key, tc, 2 * step));
    }
  }
  if (c.mujoco.solimp_dmin > c.mujoco.solimp_dmax)
    throw UserError(fmt::format("{}: mujoco.solimp_dmin ({}) exceeds mujoco.solimp_dmax ({})",
                                origins(sources, {"mujoco.solimp_dmin", "mujoco.solimp_dmax"}), c.mujoco.solimp_dmin,
                                c.mujoco.solimp_dmax));
  if (c.gp.init_min_depth > c.gp.init_max_depth)
    throw UserError(fmt::format("{}: gp.init_min_depth ({}) exceeds gp.init_max_depth ({})",
                                origins(sources, {"gp.init_min_depth", "gp.init_max_depth"}), c.gp.init_min_depth,
                                c.gp.init_max_depth));
  if (c.gp.init_max_depth > c.gp.max_depth)
    throw UserError(fmt::format("{}: gp.init_max_depth ({}) exceeds gp.max_depth ({})",
                                origins(sources, {"gp.init_max_depth", "gp.max_depth"}), c.gp.init_max_depth,
                                c.gp.max_depth));
  if (c.gp.elite >= c.gp.population)
    throw UserError(fmt::format("{}: gp.elite ({}) must be below gp.population ({})",
                                origins(sources, {"gp.elite", "gp.population"}), c.gp.elite, c.gp.population));
  if (c.gp.init_serpenoids > c.gp.population)
    throw UserError(fmt::format("{}: gp.init_serpenoids ({}) exceeds gp.population ({})",
                                origins(sources, {"gp.init_serpenoids", "gp.population"}), c.gp.init_serpenoids,
                                c.gp.population));
  const long long worst_nodes = 2LL * c.gp.population * c.gp.max_nodes;
  if (worst_nodes > kMaxPopulationNodes)
    throw UserError(
        fmt::format("{}: gp.population ({}) x gp.max_nodes ({}) x 2 expressions = {} nodes is above the "
                    "limit of {} (docs/HARDENING.md)",
                    origins(sources, {"gp.population", "gp.max_nodes"}), c.gp.population, c.gp.max_nodes, worst_nodes,
                    kMaxPopulationNodes));
  if (c.world.rugged_min_diameters > c.world.rugged_max_diameters)
    throw UserError(fmt::format("{}: world.rugged_min_diameters ({}) exceeds world.rugged_max_diameters ({})",
                                origins(sources, {"world.rugged_min_diameters", "world.rugged_max_diameters"}),
                                c.world.rugged_min_diameters, c.world.rugged_max_diameters));
  try {
    damaged_joints(c.damage.spec, c.body.segments - 1);
  } catch (const UserError& e) {
    throw UserError(fmt::format("{}: damage.spec: {}", sources.at("damage.spec"), e.what()));
  }
  // The tunnel task measures the velocity inside and after the tunnel: without one it means nothing.
  if (c.fitness.task == TaskKind::Tunnel && c.world.name != WorldKind::Tunnel)
    throw UserError(
        fmt::format("{}: fitness.task \"tunnel\" needs world.name \"tunnel\" (e.g. --world tunnel), not \"{}\"",
                    sources.at("fitness.task"), c.world.name));
}

}  // namespace

namespace {

// The first line of every text to_toml writes: a file that starts with it is a recorded one.
constexpr std::string_view kRecordedHeader = "# Every configuration value this run used";

}  // namespace

Config load_config(const std::vector<std::string>& files, const std::vector<std::string>& overrides,
                   const std::vector<FlagValue>& flags) {
  std::vector<ConfigText> texts;
  for (const auto& file : files) {
    std::string text = read_file(file);
    const bool recorded = text.starts_with(kRecordedHeader);  // e.g. --config DIR/config.toml
    texts.push_back({file, std::move(text), recorded});
  }
  return load_config_texts(texts, overrides, flags);
}

Config load_config_texts(const std::vector<ConfigText>& texts, const std::vector<std::string>& overrides,
                         const std::vector<FlagValue>& flags) {
  Config config;
  Sources sources;
  apply_table(config, parse_toml(embedded::default_config_toml, "default.toml"), "default.toml", sources);
  std::set<std::string> recorded;  // the `where` of every recorded text
  for (const auto& [where, text, is_recorded] : texts) {
    const toml::table table = parse_toml(text, where);
    if (is_recorded) {
      // What the recording engine did not read carries no information (and may be a default of its
      // time): it is not applied.
      const Engine engine = named_or(table["physics"]["engine"], config.physics.engine);
      const ConfirmEngine confirm = named_or(table["fitness"]["confirm_engine"], config.fitness.confirm_engine);
      apply_table(config, table, where, sources,
                  [&](const std::string& path) { return engine_reads(engine, confirm, path); });
      recorded.insert(where);
    } else {
      apply_table(config, table, where, sources);
    }
  }
  for (const auto& ov : overrides) {
    std::string where = fmt::format("--set {}", ov);
    auto eq = ov.find('=');
    if (eq == std::string::npos || eq == 0) throw UserError(fmt::format("{}: expected section.key=value", where));
    std::string path = ov.substr(0, eq), value = ov.substr(eq + 1);
    const Field* f = find_field(path);
    if (!f) throw UserError(fmt::format("{}: {}: unknown key", where, path));
    // The value is read as TOML ("3", "0.5", "\"exact\""); a bare word is taken as a string.
    toml::table t;
    try {
      t = toml::parse("v = " + value);
    } catch (const toml::parse_error&) {
      t = toml::table{{"v", value}};
    }
    f->set(config, *t.get("v"), where);
    sources[path] = where;
  }
  for (const auto& flag : flags) {
    std::string where = fmt::format("{} {}", flag.flag, flag.value);
    const Field* f = find_field(flag.path);
    if (!f) throw std::logic_error("load_config: flag " + flag.flag + " names no config key " + flag.path);
    f->set(config, toml::value<std::string>(flag.value), where);
    sources[flag.path] = where;
  }
  // A recorded text of one engine scored under the other (experiment transfer): its keys the final engine
  // does not read go back to their defaults instead of being refused.
  for (const Field& f : fields()) {
    if (engine_reads(config, f.path) || !recorded.count(sources[f.path])) continue;
    toml::table t = toml::parse("v = " + f.get(default_config()));
    f.set(config, *t.get("v"), "default.toml");
    sources[f.path] = "default.toml";
  }
  check_consistency(config, sources);
  return config;
}

Config config_from_toml(const std::string& text, const std::string& where) {
  return load_config_texts({{where, text, true}});
}

Config load_recorded_config(const std::string& path) { return config_from_toml(read_file(path), path); }

std::string to_toml(const Config& config) {
  std::string out = fmt::format("{} (snakebot 0.1.0).\n", kRecordedHeader);
  std::string section;
  for (const auto& f : fields()) {
    if (!engine_reads(config, f.path)) continue;  // the other engine's keys: not used
    auto dot = f.path.find('.');
    std::string s = f.path.substr(0, dot);
    if (s != section) {
      out += fmt::format("\n[{}]\n", s);
      section = s;
    }
    out += fmt::format("{} = {}\n", f.path.substr(dot + 1), f.get(config));
  }
  return out;
}

Engine other_engine(Engine engine) { return engine == Engine::Ode ? Engine::Mujoco : Engine::Ode; }

double physics_step_seconds(const Config& c) { return c.trial.control_dt() / c.physics.substeps; }

double mujoco_step_seconds(const MujocoParams& mujoco, double physics_step) {
  return physics_step / mujoco.inner_steps;
}

}  // namespace snakebot
