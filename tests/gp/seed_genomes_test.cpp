// Tests for gp/seed_genomes.cpp: the genomes of a directory fill the first slots of generation 0, and what
// cannot seed a run is refused with its file named.
#include "gp/seed_genomes.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "gp/engine.h"
#include "gp/genome_xml.h"

namespace snakebot::gp {
namespace {

namespace fs = std::filesystem;

GpParams small_gp() {
  GpParams gp = load_config().gp;
  gp.population = 20;
  return gp;
}

struct GpSeedDir : ::testing::Test {
  fs::path dir = fs::temp_directory_path() / ("snakebot_seeds_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir / name) << text; }
  static Genome genome(Op leaf) {
    Genome g;
    g.h.nodes = {Node{Op::Sin}, Node{leaf}};
    g.v.nodes = {Node{Op::Adf}};
    return g;
  }
};

TEST_F(GpSeedDir, LoadsEveryXmlInNameOrderIntoTheFirstSlots) {
  write("b.xml", genome_to_xml(genome(Op::Pi)));
  write("a.xml", genome_to_xml(genome(Op::Time)));
  write("notes.txt", "not a genome");
  const GpParams gp = small_gp();
  const std::vector<Genome> seeds = load_seed_genomes(dir.string(), gp);
  ASSERT_EQ(seeds.size(), 2u);
  EXPECT_EQ(seeds[0], genome(Op::Time));
  EXPECT_EQ(seeds[1], genome(Op::Pi));
  const RunState state = new_run(gp, seeds);
  ASSERT_EQ(state.population.size(), 20u);
  EXPECT_EQ(state.population[0], genome(Op::Time));
  EXPECT_EQ(state.population[1], genome(Op::Pi));
}

TEST_F(GpSeedDir, RejectsWhatCannotSeedARun) {
  GpParams gp = small_gp();
  EXPECT_THROW(load_seed_genomes((dir / "missing").string(), gp), UserError);
  EXPECT_THROW(load_seed_genomes(dir.string(), gp), UserError);  // no *.xml
  write("a.xml", genome_to_xml(genome(Op::Time)));
  gp.max_depth = 1;
  EXPECT_THROW(load_seed_genomes(dir.string(), gp), UserError);  // GenH is 2 deep
  gp = small_gp();
  gp.population = 2;
  write("b.xml", genome_to_xml(genome(Op::Pi)));
  write("c.xml", genome_to_xml(genome(Op::SegmentId)));
  EXPECT_THROW(load_seed_genomes(dir.string(), gp), UserError);  // 3 seeds, population 2
  gp = small_gp();
  write("d.xml", "<genome><GenH><ADF/></GenH><GenV><ADF/></GenV></genome>");
  try {
    load_seed_genomes(dir.string(), gp);
    FAIL() << "an invalid seed genome was accepted";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("d.xml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace snakebot::gp
