#include "gp/checkpoint.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "core/error.h"
#include "core/files.h"
#include "core/limits.h"
#include "gp/genome_xml.h"
#include "gp/score_json.h"

namespace snakebot::gp {
namespace {

using Json = nlohmann::ordered_json;
constexpr const char* kFormat = "snakebot-evolve-checkpoint";

}  // namespace

std::string checkpoint_json(const std::string& config_toml, const RunState& s) {
  Json j;
  j["format"] = kFormat;
  j["version"] = kCheckpointVersion;
  j["config_toml"] = config_toml;
  j["generation"] = s.generation;
  j["stopped"] = s.stopped ? Json(std::string(name(*s.stopped))) : Json(nullptr);
  j["rng"] = s.rng.state();
  j["stale"] = s.stale;
  if (s.best)
    j["best"] = {{"generation", s.best_generation},
                 {"genome", genome_to_xml(s.best->genome)},
                 {"result", to_json(s.best->result)}};
  else
    j["best"] = nullptr;
  j["population"] = Json::array();
  for (const Genome& g : s.population) j["population"].push_back(genome_to_xml(g));
  j["history"] = Json::array();
  for (const GenerationStats& row : s.history) j["history"].push_back(to_json(row));
  j["cache"] = Json::array();
  for (const auto& [key, result] : s.cache) j["cache"].push_back({{"key", key}, {"result", to_json(result)}});
  return j.dump(1) + "\n";
}

Checkpoint parse_checkpoint(const std::string& text, const std::string& source) {
  const auto unusable = [&](const std::string& problem) {
    return UserError(fmt::format("{}: not a usable checkpoint: {}", source, problem));
  };
  try {
    const Json j = Json::parse(text);
    if (!j.is_object() || j.value("format", "") != kFormat)
      throw unusable(fmt::format("\"format\" is not \"{}\"", kFormat));
    if (j.at("version").get<int>() != kCheckpointVersion)
      throw unusable(
          fmt::format("version {} (this snakebot reads version {})", j.at("version").dump(), kCheckpointVersion));
    Checkpoint c;
    c.config_toml = j.at("config_toml").get<std::string>();
    RunState& s = c.state;
    s.generation = j.at("generation").get<int>();
    if (s.generation < 0 || s.generation > kMaxGenerations)
      throw unusable(fmt::format("generation {} is outside [0, {}]", s.generation, kMaxGenerations));
    if (!j.at("stopped").is_null()) {
      s.stopped = stop_reason_named(j.at("stopped").get<std::string>());
      if (!s.stopped) throw unusable("unknown \"stopped\" reason " + j.at("stopped").dump());
    }
    s.rng = Rng::from_state(j.at("rng").get<std::string>());
    s.stale = j.at("stale").get<int>();
    if (s.stale < 0 || s.stale > s.generation + 1)
      throw unusable(fmt::format("\"stale\" {} is outside [0, generation + 1]", s.stale));
    if (!j.at("best").is_null()) {
      const Json& b = j.at("best");
      Individual best;
      best.genome = parse_genome_xml(b.at("genome").get<std::string>(), source + " (best)");
      best.key = canonical(best.genome);
      best.result = score_from_json(b.at("result"));
      s.best = std::move(best);
      s.best_generation = b.at("generation").get<int>();
      if (s.best_generation < 0 || s.best_generation > s.generation)
        throw unusable(fmt::format("best generation {} is outside [0, {}]", s.best_generation, s.generation));
    }
    const Json& pop = j.at("population");
    if (!pop.is_array() || pop.size() > static_cast<std::size_t>(kMaxPopulation))
      throw unusable(fmt::format("\"population\" must be an array of at most {} genomes", kMaxPopulation));
    for (std::size_t i = 0; i < pop.size(); ++i)
      s.population.push_back(
          parse_genome_xml(pop.at(i).get<std::string>(), fmt::format("{} (population[{}])", source, i)));
    for (const Json& row : j.at("history")) s.history.push_back(generation_stats_from_json(row));
    for (const Json& entry : j.at("cache"))
      s.cache.emplace(entry.at("key").get<std::string>(), score_from_json(entry.at("result")));
    if (s.population.empty()) throw unusable("empty population");
    return c;
  } catch (const nlohmann::json::exception& e) {
    throw unusable(e.what());
  } catch (const std::invalid_argument& e) {  // Rng::from_state, score_from_json
    throw unusable(e.what());
  }
}

void write_checkpoint(const std::string& path, const std::string& config_toml, const RunState& state) {
  write_file_atomically(path, checkpoint_json(config_toml, state));
}

Checkpoint read_checkpoint(const std::string& path) {
  const std::optional<std::string> text = try_read_file(path);
  if (!text) throw UserError(fmt::format("{}: cannot open: no checkpoint to resume from", path));
  return parse_checkpoint(*text, path);
}

}  // namespace snakebot::gp
