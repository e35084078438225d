#include "report/replay_directory.h"

#include <filesystem>

#include "core/dir_lock.h"
#include "core/files.h"
#include "gp/genome_xml.h"
#include "report/record_trial.h"
#include "report/replay_page.h"

namespace snakebot::report {

namespace {
constexpr const char* kXmlDeclaration = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
}

void write_replay(const Recording& recording, const std::string& out_dir, const FigureOptions& options) {
  const std::vector<Figure> figures = gait_figures(recording, options);
  std::vector<OutputFile> files{{"recording.json", recording_text(recording)}};
  for (const Figure& f : figures) files.emplace_back(f.name + ".svg", kXmlDeclaration + f.svg);
  files.emplace_back("report.html", replay_page_html(recording, figures));
  write_files_atomically(out_dir, files);
}

Recording replay_genome_file(const Config& config, const std::string& genome_path, const std::string& out_dir) {
  const gp::Genome genome = gp::read_genome_file(genome_path);
  const bool existed = std::filesystem::exists(out_dir);
  try {
    const DirLock lock(out_dir);  // before the trial, so that a second writer stops at once
    Recording recording = record_trial(config, genome, genome_path);
    write_replay(recording, out_dir);
    return recording;
  } catch (...) {
    // A failed write leaves no temporaries (core/files.h); the directory the lock created goes too.
    std::error_code ec;
    if (!existed) std::filesystem::remove(out_dir, ec);  // only if empty
    throw;
  }
}

}  // namespace snakebot::report
