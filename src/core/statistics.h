#pragma once
// 95 % intervals for the figures the verdicts grade (docs/EXPERIMENTS.md "Verdicts"): the exact binomial
// (Clopper-Pearson) interval of a count, and the percentile bootstrap over runs of any statistic of one or two
// groups. The bootstrap's resamples come from a fixed seed, so the same files give the same interval.
#include <functional>
#include <span>
#include <vector>

namespace snakebot {

struct Interval {
  double low = 0, high = 0;
};

// The exact two-sided 95 % interval of a proportion seen as `successes` out of `trials` (trials > 0).
Interval binomial_interval(int successes, int trials);

inline constexpr int kBootstrapResamples = 10000;
inline constexpr unsigned kBootstrapSeed = 20261222;

using Statistic = std::function<double(std::span<const double>)>;
using TwoGroupStatistic = std::function<double(std::span<const double>, std::span<const double>)>;

// The 2.5th and 97.5th percentiles of `statistic` over resamples (with replacement) of `values`.
Interval bootstrap_interval(const std::vector<double>& values, const Statistic& statistic);
// The same for a statistic of two independent groups, each resampled within itself.
Interval bootstrap_interval(const std::vector<double>& a, const std::vector<double>& b,
                            const TwoGroupStatistic& statistic);
// The share of the two-group resamples in which statistic(a, b) > 0 (e.g. "mean a - mean b > 0").
double bootstrap_share_positive(const std::vector<double>& a, const std::vector<double>& b,
                                const TwoGroupStatistic& statistic);

double mean_of(std::span<const double> values);  // 0 for none
double max_of(std::span<const double> values);   // 0 for none

}  // namespace snakebot
