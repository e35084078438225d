// Tests for gp/genome_xml.cpp.
// Genome files: exact round trips, and every kind of bad input ends as one UserError line naming the file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "core/error.h"
#include "gp/genome.h"
#include "gp/genome_xml.h"
#include "support/scratch_dir.h"

namespace snakebot::gp {
namespace {

namespace fs = std::filesystem;

const std::string kFixtures = std::string(SNAKEBOT_SOURCE_DIR) + "/tests/data/genomes/";

// A fresh directory per test, removed afterwards.
class GenomeXml : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_ = std::make_unique<test::ScratchDir>("genome_xml");
    dir_ = scratch_->path();
  }
  void TearDown() override { scratch_.reset(); }

  std::string file(const std::string& name, const std::string& content) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }

  std::unique_ptr<test::ScratchDir> scratch_;
  fs::path dir_;
};

// The message of the UserError that reading `path` throws ("" if it does not throw).
std::string read_error(const std::string& path) {
  try {
    read_genome_file(path);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

// Checks the error contract and returns the message for further checks.
std::string expect_one_line_error(const std::string& path, bool with_line) {
  const std::string msg = read_error(path);
  EXPECT_FALSE(msg.empty()) << path << " was accepted";
  EXPECT_EQ(msg.rfind(path + ":", 0), 0u) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  if (with_line) {
    EXPECT_TRUE(std::regex_search(msg, std::regex("^[^:]+:[0-9]+: "))) << msg;
  }
  return msg;
}

Node n(Op op) { return Node{op}; }
Node c(double value) { return Node{Op::Const, value}; }

Genome example() {
  Genome g;
  g.h.nodes = {n(Op::Add), n(Op::Sin), n(Op::Time), c(0.5)};
  g.v.nodes = {n(Op::Mul), n(Op::Adf), n(Op::Cos), n(Op::SegmentId)};
  return g;
}

const char* const kExampleXml = R"(<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <GenH><add><sin><time/></sin><const value="0.5"/></add></GenH>
  <GenV><mul><ADF/><cos><segment_ID/></cos></mul></GenV>
</genome>
)";

std::string nested(int levels) {  // <sin> nested `levels` deep around <time/> in GenH
  std::string s = "<?xml version=\"1.0\"?>\n<genome><GenH>";
  for (int k = 0; k < levels; ++k) s += "<sin>";
  s += "<time/>";
  for (int k = 0; k < levels; ++k) s += "</sin>";
  return s + "</GenH><GenV><ADF/></GenV></genome>\n";
}

TEST_F(GenomeXml, ReadsTheDocumentedExample) {
  EXPECT_EQ(parse_genome_xml(kExampleXml, "example.xml"), example());
  EXPECT_EQ(read_genome_file(kFixtures + "valid.xml"), example());
}

TEST_F(GenomeXml, RoundTripIsExact) {
  Genome g = example();
  const std::string path = (dir_ / "g.xml").string();
  write_genome_file(path, g);
  EXPECT_EQ(read_genome_file(path), g);
  EXPECT_EQ(parse_genome_xml(genome_to_xml(g), "mem"), g);
}

TEST_F(GenomeXml, ConstantsRoundTripBitForBit) {
  std::vector<double> values = {0.1, 1.0 / 3.0, 2.0, 0.0, 5e-324, 1e-300, std::nextafter(2.0, 0.0), 1.0};
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> in_range(0.0, 2.0);
  for (int k = 0; k < 2000; ++k) values.push_back(in_range(rng));
  // Also bit patterns that uniform sampling never hits: small exponents and odd mantissas.
  for (int k = 0; k < 2000; ++k) values.push_back(std::ldexp(in_range(rng), -static_cast<int>(rng() % 1000)));

  Genome g;  // two constants per genome, one in each gene
  for (std::size_t k = 0; k + 1 < values.size(); k += 2) {
    g.h.nodes = {c(values[k])};
    g.v.nodes = {n(Op::Sub), c(values[k + 1]), n(Op::Adf)};
    const Genome back = parse_genome_xml(genome_to_xml(g), "mem");
    ASSERT_EQ(std::bit_cast<std::uint64_t>(back.h.nodes[0].value), std::bit_cast<std::uint64_t>(values[k]))
        << values[k];
    ASSERT_EQ(std::bit_cast<std::uint64_t>(back.v.nodes[1].value), std::bit_cast<std::uint64_t>(values[k + 1]))
        << values[k + 1];
  }
}

TEST_F(GenomeXml, OutputIsIndentedAndReadable) {
  const std::string text = genome_to_xml(example(), {{"name", "example"}, {"note", "a < b & \"c\""}});
  EXPECT_NE(text.find("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<genome>\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n  <GenH>\n    <add>\n      <sin>\n        <time/>"), std::string::npos) << text;
  EXPECT_NE(text.find("<const value=\"0.5\"/>"), std::string::npos) << text;
  EXPECT_NE(text.find("<meta name=\"example\" note=\"a &lt; b &amp; &quot;c&quot;\"/>"), std::string::npos) << text;
  EXPECT_EQ(parse_genome_xml(text, "mem"), example());  // meta is ignored by the reader
}

TEST_F(GenomeXml, MetaMayHoldAnything) {
  const std::string text = R"(<genome>
  <meta run="7" fitness="63.5">free text <b>and markup</b><!-- and comments --></meta>
  <GenH><Pi/></GenH>
  <GenV><const value=" +1.5e0 "/></GenV>
</genome>)";
  const Genome g = parse_genome_xml(text, "meta.xml");
  EXPECT_EQ(g.h.nodes, std::vector<Node>{n(Op::Pi)});
  EXPECT_EQ(g.v.nodes, std::vector<Node>{c(1.5)});
}

TEST_F(GenomeXml, WriterRejectsWhatCouldNotBeReadBack) {
  Genome g = example();
  g.h.nodes = {n(Op::Adf)};
  EXPECT_THROW(genome_to_xml(g), std::invalid_argument);
  g = example();
  g.h.nodes.assign(kMaxExprDepth, n(Op::Sin));
  g.h.nodes.push_back(n(Op::Time));  // depth kMaxExprDepth + 1
  EXPECT_THROW(genome_to_xml(g), std::invalid_argument);
  EXPECT_THROW(genome_to_xml(example(), {{"bad name", "x"}}), std::invalid_argument);
}

TEST_F(GenomeXml, WriteIsAtomicAndLeavesNoTemporaryFile) {
  const std::string path = (dir_ / "best.xml").string();
  write_genome_file(path, example());
  Genome g = example();
  g.h.nodes[3].value = 1.75;
  write_genome_file(path, g);  // replaces the old file
  EXPECT_EQ(read_genome_file(path), g);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);

  const std::string missing_dir = (dir_ / "no" / "such" / "dir" / "best.xml").string();
  try {
    write_genome_file(missing_dir, example());
    ADD_FAILURE() << "write into a missing directory succeeded";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()), missing_dir + ": cannot write: No such file or directory");
  }
}

TEST_F(GenomeXml, MaximalDepthIsAccepted) {
  const Genome g = parse_genome_xml(nested(kMaxExprDepth - 1), "deep.xml");
  EXPECT_EQ(depth(g.h), kMaxExprDepth);
  EXPECT_EQ(parse_genome_xml(genome_to_xml(g), "again.xml"), g);
}

TEST_F(GenomeXml, DepthBeyondTheLimitIsRejected) {
  const std::string msg = expect_one_line_error(file("deep.xml", nested(kMaxExprDepth)), true);
  EXPECT_NE(msg.find("GenH is deeper than 200 levels"), std::string::npos) << msg;
}

TEST_F(GenomeXml, HundredThousandDeepNestingFailsFastWithoutCrashing) {
  const std::string path = file("abyss.xml", nested(100000));
  const auto start = std::chrono::steady_clock::now();
  const std::string msg = expect_one_line_error(path, true);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 1.0);
  EXPECT_NE(msg.find("nested too deeply"), std::string::npos) << msg;
}

struct BadCase {
  const char* fixture;
  const char* expected;  // a part of the message
};

TEST_F(GenomeXml, FixturesAreRejectedWithOneLineNamingFileAndLine) {
  const std::vector<BadCase> cases = {
      {"malformed.xml", ":4: Opening and ending tag mismatch: GenV line 4 and GenH"},
      {"truncated.xml", ":4: Couldn't find end of Start Tag co"},
      {"wrong_root.xml", ":2: not a genome: root element is 'html', expected 'genome'"},
      {"missing_genv.xml", ":2: Element 'genome': Missing child element(s). Expected is ( GenV )."},
      {"genh_two_children.xml", ":3: Element 'Pi': This element is not expected."},
      {"unknown_function.xml", ":3: Element 'tan': This element is not expected. Expected is one of ( sin,"},
      {"nonnumeric_const.xml", ":3: Element 'const', attribute 'value': 'abc' is not a valid value"},
      {"nan_const.xml", ":3: Element 'const', attribute 'value': [facet 'maxInclusive'] The value 'NaN'"},
      {"out_of_range_const.xml", ":3: Element 'const', attribute 'value': [facet 'maxInclusive'] The value '3'"},
      {"adf_in_genh.xml", ":3: Element 'ADF': This element is not expected."},
      {"missing_operand.xml", ":3: Element 'add': Missing child element(s)."},
  };
  for (const BadCase& bad : cases) {
    const std::string msg = expect_one_line_error(kFixtures + bad.fixture, true);
    EXPECT_NE(msg.find(bad.expected), std::string::npos) << bad.fixture << ": " << msg;
  }
  const std::string adf = read_error(kFixtures + "adf_in_genh.xml");
  EXPECT_NE(adf.find("(ADF may appear only in GenV)"), std::string::npos) << adf;
}

TEST_F(GenomeXml, NonFiniteConstantsAreRejectedEvenIfTheSchemaLetThemThrough) {
  // xs:double accepts these spellings; the range facet or the reader's own check must stop all of them.
  for (const char* value : {"NaN", "INF", "-INF", "1e400", "-0.5", "2.0000000000000004", "0x1p0", "1e-400"}) {
    std::string text = kExampleXml;
    text.replace(text.find("0.5"), 3, value);
    const std::string msg = expect_one_line_error(file("c.xml", text), true);
    EXPECT_NE(msg.find(":3: "), std::string::npos) << value << ": " << msg;
  }
}

TEST_F(GenomeXml, EmptyAndMissingFiles) {
  const std::string empty = kFixtures + "empty.xml";
  EXPECT_EQ(read_error(empty), empty + ": empty file, expected a <genome> document");
  const std::string blank = file("blank.xml", "  \n\n");
  expect_one_line_error(blank, true);
  const std::string missing = (dir_ / "nope.xml").string();
  EXPECT_EQ(read_error(missing), missing + ": cannot open: No such file or directory");
  EXPECT_EQ(read_error(dir_.string()), dir_.string() + ": cannot read: Is a directory");
}

TEST_F(GenomeXml, ReadsInParallelWithSeparateErrors) {
  const std::string good = kFixtures + "valid.xml";
  const std::string bad = kFixtures + "unknown_function.xml";
  std::vector<std::thread> threads;
  std::vector<int> failures(8, 0);
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&, t] {
      for (int k = 0; k < 50; ++k) {
        if (t % 2 == 0) {
          if (read_genome_file(good) != example()) ++failures[t];
        } else if (read_error(bad).rfind(bad + ":3: Element 'tan'", 0) != 0) {
          ++failures[t];
        }
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(failures, std::vector<int>(8, 0));
}

TEST_F(GenomeXml, ShippedGenomesAreValid) {
  const Genome g = read_genome_file(std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/motionless.xml");
  EXPECT_EQ(g.h.nodes, std::vector<Node>{c(0.0)});
  EXPECT_EQ(g.v.nodes, std::vector<Node>{c(0.0)});
}

}  // namespace
}  // namespace snakebot::gp
