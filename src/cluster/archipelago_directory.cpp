#include "cluster/archipelago_directory.h"

#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/files.h"

namespace snakebot::cluster {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr const char* kRecord = "archipelago.json";
constexpr const char* kFormat = "snakebot-archipelago";
constexpr int kVersion = 1;

std::string record_json(const ArchipelagoRecord& r) {
  Json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["islands"] = r.islands;
  j["settings"] = to_json(r.settings);
  j["generations_done"] = r.history.size();
  j["checkpoint_slot"] = r.slot();
  j["stopped"] = r.stopped ? Json(std::string(gp::name(*r.stopped))) : Json(nullptr);
  j["history"] = Json::array();
  for (const ArchipelagoRow& row : r.history) j["history"].push_back(to_json(row));
  j["migrations"] = Json::array();
  for (const MigrationRecord& m : r.migrations)
    j["migrations"].push_back(
        {{"generation", m.generation}, {"from", m.from}, {"to", m.to}, {"accepted", m.accepted}, {"reason", m.reason}});
  return j.dump(1) + "\n";
}

ArchipelagoRecord parse_record(const std::string& text, const std::string& source) {
  try {
    const Json j = Json::parse(text);
    if (j.value("format", "") != kFormat || j.value("version", 0) != kVersion)
      throw UserError(
          fmt::format("{}: not a snakebot island run record (format {} version {})", source, kFormat, kVersion));
    ArchipelagoRecord r;
    r.islands = j.at("islands").get<int>();
    r.settings = island_settings_from_json(j.at("settings"), source);
    for (const Json& row : j.at("history")) r.history.push_back(archipelago_row_from_json(row));
    for (const Json& m : j.at("migrations"))
      r.migrations.push_back({m.at("generation").get<int>(), m.at("from").get<int>(), m.at("to").get<int>(),
                              m.at("accepted").get<bool>(), m.at("reason").get<std::string>()});
    if (!j.at("stopped").is_null()) r.stopped = gp::stop_reason_named(j.at("stopped").get<std::string>());
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw UserError(fmt::format("{}: not a usable island run record: {}", source, e.what()));
  }
}

std::string migration_log(const std::vector<MigrationRecord>& migrations) {
  std::string out = "generation\tfrom\tto\tresult\treason\n";
  for (const MigrationRecord& m : migrations)
    out +=
        fmt::format("{}\t{}\t{}\t{}\t{}\n", m.generation, m.from, m.to, m.accepted ? "accepted" : "rejected", m.reason);
  return out;
}

}  // namespace

std::string ArchipelagoDirectory::island_dir(int island) const {
  return fmt::format("{}/islands/island_{}", dir_, island);
}

std::string ArchipelagoDirectory::checkpoint_path(int island, int slot) const {
  return island_path(island, fmt::format("checkpoint_{}.json", slot));
}

ArchipelagoDirectory ArchipelagoDirectory::create(const std::string& dir, const Config& config,
                                                  const ArchipelagoRecord& record) {
  ArchipelagoDirectory run(dir, config);
  if (fs::exists(dir + "/" + kRecord) || fs::exists(dir + "/checkpoint.json"))
    throw UserError(
        fmt::format("{}: already holds a run; continue it with --resume {} or choose another --out", dir, dir));
  for (int r = 0; r < record.islands; ++r) {
    std::error_code ec;
    fs::create_directories(run.island_dir(r), ec);
    if (ec) throw UserError(fmt::format("{}: cannot create: {}", run.island_dir(r), ec.message()));
  }
  write_file_atomically(dir + "/config.toml", to_toml(config));
  write_file_atomically(dir + "/" + kRecord, record_json(record));
  return run;
}

ArchipelagoDirectory ArchipelagoDirectory::open(const std::string& dir, ArchipelagoRecord& record) {
  const std::string path = dir + "/" + kRecord;
  const std::optional<std::string> text = try_read_file(path);
  if (!text)
    throw UserError(fmt::format("{}: cannot open: not an island run (evolve --islands --out writes it)", path));
  record = parse_record(*text, path);
  if (record.history.empty())
    throw UserError(fmt::format("{}: no generation finished yet, nothing to resume; start the run again", dir));
  if (record.stopped)
    throw UserError(fmt::format("{}: the island run already finished at generation {} ({}); nothing to resume", dir,
                                record.history.back().all.generation, gp::name(*record.stopped)));
  return ArchipelagoDirectory(dir, load_recorded_config(dir + "/config.toml"));
}

void ArchipelagoDirectory::record_islands(const ArchipelagoRecord& record, const std::vector<IslandReport>& reports,
                                          const std::vector<std::string>& checkpoints) const {
  for (std::size_t r = 0; r < reports.size(); ++r) {
    write_file_atomically(island_path(static_cast<int>(r), "history.csv"), reports[r].history_csv);
    write_file_atomically(island_path(static_cast<int>(r), "best.xml"), reports[r].best_xml);
    write_file_atomically(checkpoint_path(static_cast<int>(r), record.slot()), checkpoints[r]);
  }
}

void ArchipelagoDirectory::commit(const ArchipelagoRecord& record, const std::vector<IslandReport>& reports) const {
  std::size_t best = 0;
  for (std::size_t r = 0; r < reports.size(); ++r)
    if (better_best(reports[r], reports[best])) best = r;
  write_file_atomically(dir_ + "/history.csv", combined_history_csv(record.history));
  write_file_atomically(dir_ + "/best.xml", reports[best].best_xml);
  write_file_atomically(dir_ + "/migration.log", migration_log(record.migrations));
  write_file_atomically(dir_ + "/" + kRecord, record_json(record));
}

}  // namespace snakebot::cluster
