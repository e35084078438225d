#pragma once
// The paper's figures for each experiment, as it states them (Tanev, Ray & Buller, Section 3; the "seed
// paper" of README), printed beside ours in every summary. Where the paper gives no number, its words.
// "seed" elsewhere in the code means an RNG seed or a seed genome (gp/seed_genomes.h), never the paper.
namespace snakebot::experiment::paper {

inline constexpr const char* kSidewindingRuns = "10/10 (Sec. 3.1)";
inline constexpr const char* kSidewindingFitness = "not given as a number (Fig. 3a)";
inline constexpr const char* kForward = "\"much inferior\" to sidewinding (Sec. 3.1, Fig. 5)";
inline constexpr const char* kTunnelVsSidewinding = "\"superior\" to forward, \"comparable\" to sidewinding (Sec. 3.1)";
inline constexpr const char* kTunnelAfter = "velocity \"drops dramatically\" once the body clears the tunnel (Fig. 6c)";
inline constexpr const char* kHeadDiameters = "~3 diameters (Sec. 3.1, Fig. 7)";
inline constexpr const char* kHeadPercent = "~20 % of the length (Sec. 3.1)";
inline constexpr const char* kRobustness = "60-80 % of the flat-ground velocity, on average (Sec. 3.2)";
inline constexpr const char* kSerpenoid = "no human design in the seed";
// Section 3.3, Fig. 12a: recovery of the healthy velocity after adaptation, per number of damaged joints.
inline constexpr int kDamageLevels[] = {1, 2, 4, 8};
inline constexpr double kRecoveryPct[] = {100, 94, 77, 64};
inline constexpr const char* kRecovery[] = {"100 % (by generation 25)", "94 %", "77 %", "64 %"};

}  // namespace snakebot::experiment::paper
