#pragma once
// Reading back a row of figures stored as JSON (a history row in a checkpoint or an island report). JSON
// has no NaN: nlohmann writes it as null (e.g. the heading of a snake that did not move), and null reads
// back here as NaN. A missing key or a wrong type throws nlohmann::json::exception, which the callers turn
// into a UserError naming their file.
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace snakebot {

class JsonRow {
 public:
  explicit JsonRow(const nlohmann::ordered_json& j) : j_(j) {}

  void read(const char* key, double& value) const { value = number(j_.at(key)); }
  void read(const char* key, int& value) const { value = j_.at(key).get<int>(); }
  void read(const char* key, bool& value) const { value = j_.at(key).get<bool>(); }
  void read(const char* key, std::vector<double>& values) const {
    values.clear();
    for (const auto& x : j_.at(key)) values.push_back(number(x));
  }
  void read(const char* key, std::map<std::string, double>& values) const {
    values.clear();
    for (const auto& [name, x] : j_.at(key).items()) values[name] = number(x);
  }

 private:
  static double number(const nlohmann::ordered_json& x) {
    return x.is_null() ? std::numeric_limits<double>::quiet_NaN() : x.get<double>();
  }
  const nlohmann::ordered_json& j_;
};

}  // namespace snakebot
