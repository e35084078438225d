#pragma once
// The moving genome of the report tests, and its recorded trial.
#include "core/config.h"
#include "gp/genome_xml.h"
#include "report/record_trial.h"

namespace snakebot::test {

// A travelling-wave gait (horizontal sine, vertical cosine): valid, moves ~5 units at a heading of ~70°.
inline const char* const kMovingGenomeXml = R"(<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <GenH><mul><const value="0.3"/><sin><add><mul><const value="0.6"/><time/></mul>
    <mul><const value="0.6"/><segment_ID/></mul></add></sin></mul></GenH>
  <GenV><mul><const value="0.2"/><cos><add><mul><const value="0.6"/><time/></mul>
    <mul><const value="0.6"/><segment_ID/></mul></add></cos></mul></GenV>
</genome>
)";

inline report::Recording record_moving(const Config& config = load_config()) {
  return report::record_trial(config, gp::parse_genome_xml(kMovingGenomeXml, "moving.xml"), "moving.xml");
}

}  // namespace snakebot::test
