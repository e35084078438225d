#include "cluster/island_report.h"

#include <limits>
#include <nlohmann/json.hpp>

#include "gp/selection.h"

namespace snakebot::cluster {
namespace {

using Json = nlohmann::ordered_json;

// JSON has no NaN: nlohmann writes it as null (e.g. the heading of a snake that did not move).
double number(const Json& j) { return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>(); }

}  // namespace

std::string to_text(const IslandReport& r) {
  Json arrivals = Json::array();
  for (const MigrationRecord& m : r.arrivals)
    arrivals.push_back(
        {{"generation", m.generation}, {"from", m.from}, {"to", m.to}, {"accepted", m.accepted}, {"reason", m.reason}});
  const Json j = {{"row", gp::to_json(r.row)},
                  {"fitness", r.fitness},
                  {"best_valid", r.best_valid},
                  {"best_fitness", r.best_fitness},
                  {"best_heading_deg", r.best_heading_deg},
                  {"best_generation", r.best_generation},
                  {"best_xml", r.best_xml},
                  {"stopped", r.stopped ? Json(std::string(gp::name(*r.stopped))) : Json(nullptr)},
                  {"arrivals", arrivals},
                  {"history_csv", r.history_csv}};
  return j.dump();
}

// Reports come from this same program on another rank, never from the user, so a format error is a bug
// and surfaces as the nlohmann exception.
IslandReport island_report_from_text(const std::string& text) {
  const Json j = Json::parse(text);
  IslandReport r;
  r.row = gp::generation_stats_from_json(j.at("row"));
  for (const Json& f : j.at("fitness")) r.fitness.push_back(number(f));
  r.best_valid = j.at("best_valid").get<bool>();
  r.best_fitness = number(j.at("best_fitness"));
  r.best_heading_deg = number(j.at("best_heading_deg"));
  r.best_generation = j.at("best_generation").get<int>();
  r.best_xml = j.at("best_xml").get<std::string>();
  if (!j.at("stopped").is_null()) r.stopped = gp::stop_reason_named(j.at("stopped").get<std::string>());
  for (const Json& m : j.at("arrivals"))
    r.arrivals.push_back({m.at("generation").get<int>(), m.at("from").get<int>(), m.at("to").get<int>(),
                          m.at("accepted").get<bool>(), m.at("reason").get<std::string>()});
  r.history_csv = j.at("history_csv").get<std::string>();
  return r;
}

bool better_best(const IslandReport& a, const IslandReport& b) {
  gp::Score ra, rb;
  ra.trial.valid = a.best_valid;
  ra.fitness = a.best_fitness;
  rb.trial.valid = b.best_valid;
  rb.fitness = b.best_fitness;
  return gp::better(ra, rb);
}

}  // namespace snakebot::cluster
