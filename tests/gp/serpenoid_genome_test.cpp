// Tests for gp/serpenoid_genome.cpp: the compound serpenoid as a genome (the human design, and the
// opt-in starting points gp.init_serpenoids), its box, and its random draws.
#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

#include "gp/genome_controller.h"
#include "gp/genome_xml.h"
#include "gp/serpenoid_genome.h"
#include "sim/reference_gaits.h"

namespace snakebot::gp {
namespace {

TEST(GpSerpenoidGenome, ItsGenomeGivesTheSerpenoidsAngles) {
  // Frequencies within the schema's constants, and above 2 (written as multiples of Pi).
  for (const sim::SerpenoidParams p :
       {sim::SerpenoidParams{0.45, 0.2, 0.15, 1.1, 2.0}, sim::SerpenoidParams{0.6, 0.7, 1.5, 3.0, 0.5}}) {
    const Genome g = parse_genome_xml(serpenoid_genome_xml(p), "test");  // schema-valid
    EXPECT_EQ(g, serpenoid_genome(p));
    GenomeController genome(g);
    sim::SerpenoidController reference(p);
    std::vector<double> h1(14), v1(14), h2(14), v2(14);
    for (int t : {0, 7, 179}) {
      genome.desired_angles(t, h1, v1);
      reference.desired_angles(t, h2, v2);
      for (int j = 0; j < 14; ++j) {
        EXPECT_NEAR(h1[j], h2[j], 1e-12);
        EXPECT_NEAR(v1[j], v2[j], 1e-12);
      }
    }
  }
  // Within the schema's constants the genome holds the parameters exactly.
  EXPECT_NE(serpenoid_genome_xml({0.45, 0.2, 0.15, 1.1, 2.0}).find("<const value=\"1.1\"/><segment_ID/>"),
            std::string::npos);
}

TEST(GpSerpenoidGenome, TheBoxStopsAtTheJointStopsAndItsCornersAreGenomesOfTheSchema) {
  const auto box = serpenoid_box(50);
  ASSERT_EQ(box.size(), 5u);
  EXPECT_STREQ(box[0].name, "amp_h");
  EXPECT_STREQ(box[4].name, "phase");
  EXPECT_DOUBLE_EQ(box[0].hi, 50 * std::numbers::pi / 180);  // Table 2's +-50 deg stops
  EXPECT_DOUBLE_EQ(box[1].hi, 50 * std::numbers::pi / 180);
  EXPECT_DOUBLE_EQ(serpenoid_box(170)[0].hi, 2.0);  // never beyond the schema's constants
  EXPECT_DOUBLE_EQ(box[3].hi, std::numbers::pi);
  parse_genome_xml(serpenoid_genome_xml({box[0].hi, box[1].hi, box[2].hi, box[3].hi, box[4].hi}), "test");
  parse_genome_xml(serpenoid_genome_xml({box[0].lo, box[1].lo, box[2].lo, box[3].lo, box[4].lo}), "test");
}

TEST(GpSerpenoidGenome, RandomGaitsFillTheBoxAndRepeatWithTheStream) {
  const auto box = serpenoid_box(50);
  Rng rng(7), again(7);
  std::vector<double> lo(5, 1e9), hi(5, -1e9);
  for (int i = 0; i < 2000; ++i) {
    const sim::SerpenoidParams p = random_serpenoid(rng, box);
    const double v[] = {p.amp_h, p.amp_v, p.omega_t, p.omega_s, p.phase};
    for (int k = 0; k < 5; ++k) {
      EXPECT_GE(v[k], box[k].lo);
      EXPECT_LT(v[k], box[k].hi);
      lo[k] = std::min(lo[k], v[k]);
      hi[k] = std::max(hi[k], v[k]);
    }
    const sim::SerpenoidParams q = random_serpenoid(again, box);
    EXPECT_EQ(serpenoid_genome(p), serpenoid_genome(q));
  }
  for (int k = 0; k < 5; ++k) {  // uniform over the whole range, not a corner of it
    const double width = box[k].hi - box[k].lo;
    EXPECT_LT(lo[k] - box[k].lo, 0.01 * width) << box[k].name;
    EXPECT_LT(box[k].hi - hi[k], 0.01 * width) << box[k].name;
  }
  EXPECT_THROW(random_serpenoid(rng, {}), std::invalid_argument);
}

}  // namespace
}  // namespace snakebot::gp
