// `snakebot validate FILE...`: checks genome files against the schema and the reader's extra rules,
// printing one summary line per valid file; the first invalid file ends the command (exit status 2).
#include <fmt/format.h>

#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "gp/genome.h"
#include "gp/genome_xml.h"

namespace snakebot::cli {

void add_validate_command(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand("validate", "Check genome XML files against the genome schema");
  cmd->add_option("files", *files, "Genome XML files")->required();
  cmd->callback([files] {
    for (const std::string& file : *files) {
      const gp::Genome g = gp::read_genome_file(file);
      fmt::print("{}: valid (GenH {} nodes depth {}, GenV {} nodes depth {})\n", file, g.h.nodes.size(), gp::depth(g.h),
                 g.v.nodes.size(), gp::depth(g.v));
    }
  });
}

}  // namespace snakebot::cli
