#include "sim/trial_json.h"

#include <limits>
#include <set>
#include <stdexcept>

namespace snakebot::sim {
namespace {

// JSON has no NaN: nlohmann writes it as null, so null reads back as NaN.
double number(const nlohmann::ordered_json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}

Vec3 vec3(const nlohmann::ordered_json& j) { return {number(j.at(0)), number(j.at(1)), number(j.at(2))}; }

}  // namespace

nlohmann::ordered_json to_json(const TrialResult& r) {
  return {
      {"distance", r.distance},
      {"velocity", r.velocity},
      {"heading_deg", r.heading_deg},
      {"valid", r.valid},
      {"flags", r.flags},
      {"com_start", r.com_start},
      {"com_end", r.com_end},
      {"max_com_rise", r.max_com_rise},
      {"max_airborne_s", r.max_airborne_s},
      {"head_height_final", r.head_height_final},
      {"nonfinite_outputs", r.nonfinite_outputs},
  };
}

// The inverse of to_json. A key it does not know is an error: a field added to to_json but not here would
// otherwise be lost on resume, and the checkpoint round-trip test catches it this way.
TrialResult trial_result_from_json(const nlohmann::ordered_json& j) {
  static const std::set<std::string> kKnown = {
      "distance",       "velocity",          "heading_deg",      "valid",
      "flags",          "com_start",         "com_end",          "max_com_rise",
      "max_airborne_s", "head_height_final", "nonfinite_outputs"};
  for (const auto& item : j.items())
    if (!kKnown.contains(item.key())) throw std::invalid_argument("unknown trial result field \"" + item.key() + "\"");
  TrialResult r;
  r.distance = number(j.at("distance"));
  r.velocity = number(j.at("velocity"));
  r.heading_deg = number(j.at("heading_deg"));
  r.valid = j.at("valid").get<bool>();
  r.flags = j.at("flags").get<std::vector<std::string>>();
  r.com_start = vec3(j.at("com_start"));
  r.com_end = vec3(j.at("com_end"));
  r.max_com_rise = number(j.at("max_com_rise"));
  r.max_airborne_s = number(j.at("max_airborne_s"));
  r.head_height_final = number(j.at("head_height_final"));
  r.nonfinite_outputs = j.at("nonfinite_outputs").get<long long>();
  return r;
}

}  // namespace snakebot::sim
