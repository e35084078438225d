#include "core/statistics.h"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <numeric>
#include <random>

namespace snakebot {
namespace {

// Each resample's statistic, from the one fixed stream.
std::vector<double> resampled(const std::vector<double>& a, const std::vector<double>& b,
                              const TwoGroupStatistic& statistic) {
  std::mt19937_64 rng(kBootstrapSeed);
  // Index draws by hand: std::uniform_int_distribution's output is not the same across standard libraries.
  const auto draw = [&rng](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
  std::vector<double> out, ra(a.size()), rb(b.size());
  out.reserve(kBootstrapResamples);
  for (int i = 0; i < kBootstrapResamples; ++i) {
    for (double& x : ra) x = a[draw(a.size())];
    for (double& x : rb) x = b[draw(b.size())];
    out.push_back(statistic(ra, rb));
  }
  std::sort(out.begin(), out.end());
  return out;
}

Interval percentiles(const std::vector<double>& sorted) {
  if (sorted.empty()) return {};
  const auto at = [&](double q) {
    const auto i = static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1) + 0.5);
    return sorted[std::min(i, sorted.size() - 1)];
  };
  return {at(0.025), at(0.975)};
}

}  // namespace

Interval binomial_interval(int successes, int trials) {
  using boost::math::binomial_distribution;
  constexpr double alpha = 0.05 / 2;
  const auto n = static_cast<double>(trials), k = static_cast<double>(successes);
  return {binomial_distribution<>::find_lower_bound_on_p(n, k, alpha),
          binomial_distribution<>::find_upper_bound_on_p(n, k, alpha)};
}

Interval bootstrap_interval(const std::vector<double>& values, const Statistic& statistic) {
  if (values.empty()) return {};
  return percentiles(
      resampled(values, {}, [&](std::span<const double> a, std::span<const double>) { return statistic(a); }));
}

Interval bootstrap_interval(const std::vector<double>& a, const std::vector<double>& b,
                            const TwoGroupStatistic& statistic) {
  if (a.empty() || b.empty()) return {};
  return percentiles(resampled(a, b, statistic));
}

double bootstrap_share_positive(const std::vector<double>& a, const std::vector<double>& b,
                                const TwoGroupStatistic& statistic) {
  if (a.empty() || b.empty()) return 0;
  const std::vector<double> s = resampled(a, b, statistic);
  return static_cast<double>(std::count_if(s.begin(), s.end(), [](double x) { return x > 0; })) /
         static_cast<double>(s.size());
}

double mean_of(std::span<const double> values) {
  if (values.empty()) return 0;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

double max_of(std::span<const double> values) {
  return values.empty() ? 0 : *std::max_element(values.begin(), values.end());
}

}  // namespace snakebot
