#include "cluster/migration.h"

#include <fmt/format.h>

#include <cstdlib>
#include <cstring>

#include "core/error.h"
#include "gp/genome_xml.h"
#include "gp/selection.h"

namespace snakebot::cluster {

std::vector<std::string> emigrants(std::span<const gp::Individual> pop, int count) {
  std::vector<std::string> texts;
  for (std::size_t i : gp::elites(pop, count)) texts.push_back(gp::genome_to_xml(pop[i].genome));
  return texts;
}

std::string pack(const std::vector<std::string>& texts) {
  std::string message;
  for (const std::string& t : texts) {
    message += t;
    message += '\0';
  }
  return message;
}

Unpacked unpack(const std::string& message, std::size_t at_most) {
  Unpacked u;
  const auto take = [&](std::size_t begin, std::size_t end) {
    if (u.texts.size() < at_most)
      u.texts.push_back(message.substr(begin, end - begin));
    else
      ++u.surplus;
  };
  std::size_t start = 0;
  for (std::size_t end; (end = message.find('\0', start)) != std::string::npos; start = end + 1) take(start, end);
  if (start < message.size()) take(start, message.size());  // an unterminated tail is still checked
  return u;
}

std::optional<gp::Genome> receive_migrant(const std::string& xml, const GpParams& gp, std::string& reason) {
  try {
    gp::Genome g = gp::parse_genome_xml(xml, "migrant");
    for (const gp::Gene gene : {gp::Gene::H, gp::Gene::V}) {
      const gp::Expr& e = g.gene(gene);
      const char* label = gene == gp::Gene::H ? "GenH" : "GenV";
      if (gp::depth(e) > gp.max_depth) {
        reason = fmt::format("{} is {} deep, above gp.max_depth ({})", label, gp::depth(e), gp.max_depth);
        return std::nullopt;
      }
      if (e.nodes.size() > static_cast<std::size_t>(gp.max_nodes)) {
        reason = fmt::format("{} has {} nodes, above gp.max_nodes ({})", label, e.nodes.size(), gp.max_nodes);
        return std::nullopt;
      }
    }
    return g;
  } catch (const UserError& e) {
    reason = e.what();
    return std::nullopt;
  }
}

std::size_t replace_worst(std::vector<gp::Genome>& population, std::span<const gp::Individual> pop,
                          const std::vector<gp::Genome>& arrivals) {
  const std::vector<std::size_t> order = gp::ranking(pop);
  const std::size_t placed = std::min(arrivals.size(), order.empty() ? 0 : order.size() - 1);
  for (std::size_t k = 0; k < placed; ++k) population[order[order.size() - 1 - k]] = arrivals[k];
  return placed;
}

bool corrupt_migrant_requested() {
  const char* v = std::getenv("SNAKEBOT_TEST_CORRUPT_MIGRANT");
  return v != nullptr && std::strcmp(v, "1") == 0;
}

std::string corrupted(const std::string& xml) { return xml.substr(0, xml.size() / 2); }

}  // namespace snakebot::cluster
