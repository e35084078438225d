#include "experiment/gait_source.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "core/error.h"

namespace fs = std::filesystem;

namespace snakebot::experiment {

std::vector<Gait> gaits_from(const std::string& dir) {
  if (dir.empty()) throw UserError("--from: this experiment needs --from DIR (a sidewinding experiment's directory)");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw UserError(fmt::format("--from {}: not a directory", dir));
  std::vector<Gait> gaits;
  auto from_run = [](const fs::path& run) {
    return Gait{run.filename().string(), (run / "best.xml").string(), (run / "config.toml").string()};
  };
  if (fs::is_directory(fs::path(dir) / "runs")) {
    std::vector<fs::path> runs;
    for (const auto& e : fs::directory_iterator(fs::path(dir) / "runs"))
      if (e.is_directory() && fs::exists(e.path() / "best.xml") && fs::exists(e.path() / "config.toml"))
        runs.push_back(e.path());
    std::sort(runs.begin(), runs.end());
    for (const auto& r : runs) gaits.push_back(from_run(r));
  } else if (fs::exists(fs::path(dir) / "best.xml") && fs::exists(fs::path(dir) / "config.toml")) {
    gaits.push_back(from_run(fs::path(dir)));
  } else {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().extension() == ".xml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) gaits.push_back({f.stem().string(), f.string(), std::nullopt});
  }
  if (gaits.empty())
    throw UserError(fmt::format("--from {}: no gaits (expected runs/run_*/best.xml, best.xml or *.xml genomes)", dir));
  return gaits;
}

Config gait_config(const Gait& gait, const std::vector<std::string>& config_files,
                   const std::vector<std::string>& overrides) {
  std::vector<std::string> files;
  if (gait.config) files.push_back(*gait.config);
  files.insert(files.end(), config_files.begin(), config_files.end());
  return load_config(files, overrides);
}

}  // namespace snakebot::experiment
