#include "gp/seed_genomes.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "core/error.h"
#include "gp/genome_xml.h"

namespace snakebot::gp {

std::vector<Genome> load_seed_genomes(const std::string& dir, const GpParams& gp) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw UserError(fmt::format("{}: not a directory (--seed-genomes)", dir));
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().extension() == ".xml" && !entry.is_directory()) files.push_back(entry.path());
  if (ec) throw UserError(fmt::format("{}: cannot list: {}", dir, ec.message()));
  if (files.empty()) throw UserError(fmt::format("{}: no *.xml genome files (--seed-genomes)", dir));
  if (files.size() > static_cast<std::size_t>(gp.population))
    throw UserError(fmt::format("{}: {} seed genomes, more than gp.population ({})", dir, files.size(), gp.population));
  std::sort(files.begin(), files.end());

  std::vector<Genome> seeds;
  for (const fs::path& file : files) {
    Genome g = read_genome_file(file.string());
    check_seed_limits(g, gp, file.string());
    seeds.push_back(std::move(g));
  }
  return seeds;
}

void check_seed_limits(const Genome& g, const GpParams& gp, const std::string& where) {
  for (const Gene gene : {Gene::H, Gene::V}) {
    const Expr& e = g.gene(gene);
    const char* label = gene == Gene::H ? "GenH" : "GenV";
    if (depth(e) > gp.max_depth)
      throw UserError(fmt::format("{}: {} is {} deep, above gp.max_depth ({})", where, label, depth(e), gp.max_depth));
    if (e.nodes.size() > static_cast<std::size_t>(gp.max_nodes))
      throw UserError(
          fmt::format("{}: {} has {} nodes, above gp.max_nodes ({})", where, label, e.nodes.size(), gp.max_nodes));
  }
}

}  // namespace snakebot::gp
