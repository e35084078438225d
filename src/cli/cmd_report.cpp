// snakebot report RUN_DIR: (re)writes a GP run's convergence.svg, replay/ and report.html from its
// history.csv, best.xml and config.toml (docs/REPORT.md).
#include <fmt/format.h>

#include <memory>

#include "cli/commands.h"
#include "report/run_report.h"

namespace snakebot::cli {

void add_report_command(CLI::App& app) {
  auto run_dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("report", "Write the report of a run directory (convergence, best gait)");
  cmd->add_option("run_dir", *run_dir, "Directory written by `snakebot evolve --out`")->required();
  cmd->callback([run_dir] {
    report::write_run_report(*run_dir);
    fmt::print("{}: wrote report.html, convergence.svg and replay/\n", *run_dir);
  });
}

}  // namespace snakebot::cli
