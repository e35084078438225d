#include "core/damage_spec.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "core/error.h"

namespace snakebot {
namespace {

// A decimal number of at most 6 digits (larger ones are out of range anyway and must not overflow).
int parse_count(const std::string& text, const std::string& spec) {
  const bool digits = !text.empty() && text.size() <= 6 &&
                      std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
  if (!digits)
    throw UserError(fmt::format("\"{}\" is not \"\", \"k:N\" or a comma-separated list of joint indices", spec));
  return std::stoi(text);
}

std::vector<int> spread(int k, int joints) {
  // Rounded half up in integers: floor(((i+1)(J+1) + (k+1)/2) / (k+1)), exact for the ties.
  std::vector<int> out;
  for (int i = 0; i < k; ++i) out.push_back((2 * (i + 1) * (joints + 1) + (k + 1)) / (2 * (k + 1)) - 1);
  return out;
}

}  // namespace

std::vector<int> damaged_joints(const std::string& spec, int joints) {
  if (spec.empty()) return {};
  if (spec.rfind("k:", 0) == 0) {
    const int k = parse_count(spec.substr(2), spec);
    if (k > joints) throw UserError(fmt::format("\"{}\": the body has only {} joints", spec, joints));
    return spread(k, joints);
  }
  std::vector<int> out;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = spec.find(',', begin);
    const int j = parse_count(spec.substr(begin, comma - begin), spec);
    if (j >= joints) throw UserError(fmt::format("joint {} is out of range: the body has joints 0..{}", j, joints - 1));
    if (std::find(out.begin(), out.end(), j) != out.end())
      throw UserError(fmt::format("joint {} is listed twice in \"{}\"", j, spec));
    out.push_back(j);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace snakebot
