// Tests for core/config.cpp.
// Config: embedded seed defaults, file and --set overrides, and one clear error for every bad value.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "core/config.h"
#include "core/error.h"
#include "support/scratch_dir.h"

namespace snakebot {
namespace {

namespace fs = std::filesystem;

// `name` in this test binary's scratch directory.
fs::path write_temp(const std::string& name, const std::string& text) {
  static const test::ScratchDir scratch("config");
  fs::path p = scratch.path() / name;
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const std::vector<std::string>& files, const std::vector<std::string>& sets) {
  try {
    load_config(files, sets);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, DefaultsAreTheSeedTables) {
  Config c = load_config();
  EXPECT_EQ(c.body.segments, 15);              // Table 2
  EXPECT_DOUBLE_EQ(c.body.radius, 0.2);        // Table 2
  EXPECT_DOUBLE_EQ(c.actuator.max_force, 12);  // Table 2
  EXPECT_DOUBLE_EQ(c.actuator.stop_deg, 50);   // Table 2
  EXPECT_DOUBLE_EQ(c.contact.mu, 5);           // Table 2
  EXPECT_DOUBLE_EQ(c.trial.control_hz, 20);    // Table 2
  EXPECT_EQ(c.trial.steps, 180);               // Table 1
  EXPECT_EQ(c.gp.population, 200);             // Table 1
  EXPECT_EQ(c.gp.elite, 4);
  EXPECT_EQ(c.gp.tournament_size, 2);
  EXPECT_DOUBLE_EQ(c.gp.mutation_ratio, 0.01);
  EXPECT_EQ(c.gp.generations, 30);
  EXPECT_EQ(c.gp.stagnation, 16);
  EXPECT_DOUBLE_EQ(c.gp.target_fitness, 100);
  EXPECT_EQ(c.physics.solver, OdeSolver::Exact);
  EXPECT_DOUBLE_EQ(c.body.length(), 6.0);
}

TEST(Config, SetOverridesAndFileOverrides) {
  auto f = write_temp("snakebot_cfg_ok.toml", "[gp]\npopulation = 20\n[physics]\nsubsteps = 4\n");
  Config c = load_config({f.string()}, {"gp.population=30", "body.segment_mass=2", "physics.solver=quick"});
  EXPECT_EQ(c.gp.population, 30);  // --set comes after the file
  EXPECT_EQ(c.physics.substeps, 4);
  EXPECT_DOUBLE_EQ(c.body.segment_mass, 2.0);  // an integer is accepted for a real value
  EXPECT_EQ(c.physics.solver, OdeSolver::Quick);
}

TEST(Config, UnknownKeysAreErrors) {
  EXPECT_EQ(error_of({}, {"gp.populaton=3"}), "--set gp.populaton=3: gp.populaton: unknown key");
  auto f = write_temp("snakebot_cfg_unknown.toml", "[body]\nsegments = 15\nlegs = 4\n");
  EXPECT_EQ(error_of({f.string()}, {}), f.string() + ": body.legs: unknown key");
  auto g = write_temp("snakebot_cfg_nosection.toml", "segments = 15\n");
  EXPECT_NE(error_of({g.string()}, {}).find("segments: unknown key"), std::string::npos);
}

TEST(Config, OutOfRangeAndWrongTypesAreErrors) {
  EXPECT_NE(error_of({}, {"body.segments=1"}).find("out of range"), std::string::npos);
  EXPECT_NE(error_of({}, {"actuator.stop_deg=90"}).find("out of range"), std::string::npos);
  EXPECT_NE(error_of({}, {"gp.population=abc"}).find("expected an integer"), std::string::npos);
  EXPECT_NE(error_of({}, {"gp.population=2.5"}).find("expected an integer"), std::string::npos);
  EXPECT_NE(error_of({}, {"contact.mu=nan"}).find("out of range"), std::string::npos);
  EXPECT_NE(error_of({}, {"physics.solver=fast"}).find("not one of"), std::string::npos);
  EXPECT_NE(error_of({}, {"gp.population"}).find("expected section.key=value"), std::string::npos);
  EXPECT_NE(error_of({}, {"gp.elite=500"}).find("must be below gp.population"), std::string::npos);
}

TEST(Config, AConstraintBetweenKeysNamesTheKeysAndWhatSetThemNotTheLastSet) {
  EXPECT_EQ(error_of({}, {"gp.population=4", "gp.generations=0"}),
            "--set gp.population=4: gp.elite (4) must be below gp.population (4)");
  EXPECT_EQ(error_of({}, {"gp.elite=3", "gp.population=3", "trial.steps=20"}),
            "--set gp.elite=3, --set gp.population=3: gp.elite (3) must be below gp.population (3)");
  auto f = write_temp("snakebot_cfg_depths.toml", "[gp]\ninit_max_depth = 9\n");
  EXPECT_EQ(error_of({f.string()}, {"gp.max_depth=8", "gp.seed=2"}),
            f.string() + ", --set gp.max_depth=8: gp.init_max_depth (9) exceeds gp.max_depth (8)");
}

TEST(Config, BadTomlNamesFileAndLine) {
  auto f = write_temp("snakebot_cfg_bad.toml", "[gp]\npopulation = 20\nelite = = 3\n");
  std::string e = error_of({f.string()}, {});
  EXPECT_EQ(e.rfind(f.string() + ":3:", 0), 0u) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
  EXPECT_NE(error_of({"/nonexistent/x.toml"}, {}).find("/nonexistent/x.toml"), std::string::npos);
}

TEST(Config, DumpReadsBackToTheSameConfig) {
  Config c = load_config({}, {"gp.seed=77", "contact.damping=1234.5", "physics.cfm=1e-7"});
  auto f = write_temp("snakebot_cfg_dump.toml", to_toml(c));
  Config d = load_config({f.string()}, {});
  EXPECT_EQ(to_toml(c), to_toml(d));
  EXPECT_EQ(d.gp.seed, 77);
  EXPECT_DOUBLE_EQ(d.physics.cfm, 1e-7);
}

// A run directory written before a key existed still reads as the same configuration: the missing key
// takes its default (this is what lets a campaign continue across versions that only add options).
TEST(Config, TextWithoutANewerKeyReadsThatKeysDefault) {
  const Config c = load_config({}, {"gp.seed=5"});
  std::string text = to_toml(c);
  const std::string line = "confirm_top = 1.0\n";
  ASSERT_NE(text.find(line), std::string::npos) << text;
  text.erase(text.find(line), line.size());
  EXPECT_EQ(to_toml(config_from_toml(text, "saved.toml")), to_toml(c));
  try {
    config_from_toml("[gp]\npopulation = -3\n", "saved.toml");
    FAIL() << "a bad value is refused";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("saved.toml"), std::string::npos) << e.what();
  }
}

// A run's config.toml records what its engine read. An ODE run recorded before a MuJoCo default changed
// (mujoco.servo was "explicit" until the constraint servo) carries that old default; it was never read, so
// the run still reads as today's configuration and can continue, while the same key set by a user under
// ODE is still refused.
TEST(Config, ARecordedRunReadsOnlyWhatItsEngineRead) {
  const Config c = load_config({}, {"gp.seed=5"});
  const std::string old_run = to_toml(c) + "\n[mujoco]\nservo = \"explicit\"\nservo_gain = 7.0\n";
  EXPECT_EQ(to_toml(config_from_toml(old_run, "config.toml")), to_toml(c));
  const fs::path file = write_temp("old_run.toml", old_run);
  EXPECT_EQ(to_toml(load_recorded_config(file.string())), to_toml(c));
  // --config DIR/config.toml: the file starts with to_toml's header, so it is read as recorded too.
  EXPECT_EQ(to_toml(load_config({file.string()})), to_toml(c));
  // Without the header it is a user's file, and a MuJoCo key under ODE is refused.
  const fs::path mine = write_temp("mine.toml", old_run.substr(old_run.find('\n') + 1));
  EXPECT_NE(error_of({mine.string()}, {}).find("mujoco.servo"), std::string::npos);
  // A bad value in a key the engine did not read is still an error.
  EXPECT_THROW(config_from_toml(to_toml(c) + "\n[mujoco]\nservo = \"spring\"\n", "config.toml"), UserError);
}

// Transfer scores a recorded gait under the other engine: the other engine's keys take today's defaults
// (what the run recorded for them was never used), and the run's own engine's keys no longer apply.
TEST(Config, ARecordedRunScoredUnderTheOtherEngineTakesThatEnginesDefaults) {
  const Config defaults = load_config();
  const std::string ode_run =
      to_toml(load_config({}, {"contact.damping=1234.5"})) + "\n[mujoco]\nservo = \"explicit\"\n";
  const Config in_mujoco = load_config_texts({{"config.toml", ode_run, true}}, {"physics.engine=\"mujoco\""});
  EXPECT_EQ(in_mujoco.mujoco.servo, defaults.mujoco.servo);
  EXPECT_DOUBLE_EQ(in_mujoco.contact.damping, defaults.contact.damping);

  const std::string mujoco_run =
      to_toml(load_config({}, {"physics.engine=\"mujoco\"", "mujoco.servo=\"explicit\"", "mujoco.servo_gain=30"}));
  const Config in_ode = load_config_texts({{"config.toml", mujoco_run, true}}, {"physics.engine=\"ode\""});
  EXPECT_EQ(in_ode.mujoco.servo, defaults.mujoco.servo);
  EXPECT_DOUBLE_EQ(in_ode.mujoco.servo_gain, defaults.mujoco.servo_gain);
  // Not recorded, the same text is a user's file, and its MuJoCo keys under ODE are refused.
  EXPECT_THROW(load_config_texts({{"mine.toml", mujoco_run}}, {"physics.engine=\"ode\""}), UserError);
}

TEST(Config, TheDumpHoldsOnlyTheKeysItsEngineReads) {
  const std::string ode = to_toml(load_config());
  EXPECT_EQ(ode.find("[mujoco]"), std::string::npos) << ode;
  EXPECT_NE(ode.find("erp = "), std::string::npos);
  const std::string mujoco = to_toml(load_config({}, {"physics.engine=\"mujoco\""}));
  EXPECT_NE(mujoco.find("[mujoco]"), std::string::npos);
  EXPECT_EQ(mujoco.find("erp = "), std::string::npos) << mujoco;
}

// A confirming trial in the other engine reads both engines' keys: they are written, and may be set.
TEST(Config, AConfirmingTrialInTheOtherEngineReadsBothEnginesKeys) {
  const Config c = load_config({}, {"fitness.confirm_engine=other", "mujoco.servo_gain=30", "contact.damping=1234.5"});
  const std::string text = to_toml(c);
  EXPECT_NE(text.find("[mujoco]"), std::string::npos);
  EXPECT_NE(text.find("erp = "), std::string::npos);
  EXPECT_EQ(to_toml(config_from_toml(text, "config.toml")), text);
  EXPECT_NE(error_of({}, {"fitness.confirm_engine=other", "fitness.confirm_finer=0"}).find("fitness.confirm_engine"),
            std::string::npos);
  EXPECT_NE(error_of({}, {"fitness.confirm_engine=both"}).find("fitness.confirm_engine"), std::string::npos);
}

}  // namespace
}  // namespace snakebot

#include <toml++/toml.h>

#include "default_config_toml.h"

namespace snakebot {
namespace {

std::set<std::string> keys_of(const toml::table& t) {
  std::set<std::string> keys;
  for (const auto& [section, node] : t)
    for (const auto& [key, value] : *node.as_table())
      keys.insert(std::string(section.str()) + "." + std::string(key.str()));
  return keys;
}

// Every key of the shipped defaults is a config field and every field has a shipped default.
TEST(Config, EmbeddedDefaultsDefineExactlyTheFields) {
  auto shipped = keys_of(toml::parse(embedded::default_config_toml));
  // Each dump holds its engine's keys; the two together hold every field.
  auto dumped = keys_of(toml::parse(to_toml(load_config())));
  for (const auto& key : keys_of(toml::parse(to_toml(load_config({}, {"physics.engine=\"mujoco\""})))))
    dumped.insert(key);
  EXPECT_EQ(shipped, dumped);
}

TEST(Config, TheLocalSearchMethodIsTheGaussianSearchUnlessANamedNloptOne) {
  EXPECT_EQ(load_config().gp.local_search_method, LocalSearchMethod::Gaussian);
  EXPECT_EQ(load_config({}, {"gp.local_search_method=\"bobyqa\""}).gp.local_search_method, LocalSearchMethod::Bobyqa);
  EXPECT_EQ(load_config({}, {"gp.local_search_method=\"crs2\""}).gp.local_search_method, LocalSearchMethod::Crs2);
  EXPECT_THROW(load_config({}, {"gp.local_search_method=\"cmaes\""}), UserError);
  EXPECT_EQ(load_config().gp.local_search_constants, LocalSearchConstants::Each);
  EXPECT_EQ(load_config({}, {"gp.local_search_constants=\"distinct\""}).gp.local_search_constants,
            LocalSearchConstants::Distinct);
  EXPECT_THROW(load_config({}, {"gp.local_search_constants=\"tied\""}), UserError);
}

TEST(Config, TheLocalSearchsFirstStepShrinksOnlyWhenAsked) {
  EXPECT_EQ(load_config().gp.local_search_shrink, 1.0);  // every search starts with constant_sigma
  EXPECT_EQ(load_config({}, {"gp.local_search_shrink=0.5"}).gp.local_search_shrink, 0.5);
  EXPECT_THROW(load_config({}, {"gp.local_search_shrink=0"}), UserError);
  EXPECT_THROW(load_config({}, {"gp.local_search_shrink=2"}), UserError);
}

TEST(Config, InitSerpenoidsAreOffAndAtMostThePopulation) {
  EXPECT_EQ(load_config().gp.init_serpenoids, 0);
  EXPECT_EQ(load_config({}, {"gp.init_serpenoids=100"}).gp.init_serpenoids, 100);
  EXPECT_EQ(load_config({}, {"gp.init_serpenoids=200"}).gp.init_serpenoids, 200);
  EXPECT_THROW(load_config({}, {"gp.init_serpenoids=201"}), UserError);
  EXPECT_THROW(load_config({}, {"gp.init_serpenoids=-1"}), UserError);
}

TEST(Config, TheTrialBudgetIsOffUnlessGiven) {
  EXPECT_EQ(load_config().gp.max_trials, 0);
  EXPECT_EQ(load_config({}, {"gp.max_trials=6200"}).gp.max_trials, 6200);
  EXPECT_THROW(load_config({}, {"gp.max_trials=-1"}), UserError);
  EXPECT_THROW(load_config({}, {"gp.max_trials=62.5"}), UserError);
}

}  // namespace
}  // namespace snakebot
