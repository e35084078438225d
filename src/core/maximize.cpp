#include "core/maximize.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <exception>
#include <nlopt.hpp>
#include <stdexcept>

#include "core/error.h"

namespace snakebot {
namespace {

nlopt::algorithm nlopt_algorithm(GlobalAlgorithm a) {
  switch (a) {
    case GlobalAlgorithm::Crs2: return nlopt::GN_CRS2_LM;
    case GlobalAlgorithm::Isres: return nlopt::GN_ISRES;
    case GlobalAlgorithm::Esch: return nlopt::GN_ESCH;
  }
  throw std::logic_error("unknown GlobalAlgorithm");
}

// What NLopt's callback needs: the objective, the record, and what is left of the budget. An exception
// of the objective cannot cross NLopt's C code (its C++ wrapper would turn it into a bare "nlopt
// failure"), so it is kept here and rethrown once optimize() has returned.
struct Run {
  const std::function<double(const std::vector<double>&)>* objective;
  Maximization* record;
  std::size_t budget;
  std::exception_ptr error;
};

double callback(const std::vector<double>& x, std::vector<double>& /*grad: none, derivative-free*/, void* data) {
  Run& run = *static_cast<Run*>(data);
  // Past the budget (an initial population larger than it) or after the objective failed, NLopt is told
  // to stop and nothing more is evaluated: CRS2, for one, fills its whole initial population before it
  // looks at a forced stop.
  if (run.error || run.record->values.size() >= run.budget) throw nlopt::forced_stop();
  double value = 0;
  try {
    value = (*run.objective)(x);
  } catch (...) {
    run.error = std::current_exception();
    throw nlopt::forced_stop();
  }
  run.record->points.push_back(x);
  run.record->values.push_back(value);
  if (value > run.record->values[run.record->best]) run.record->best = run.record->values.size() - 1;
  return value;
}

// The budget loop shared by both searches: NLopt's `algorithm` from `x` until `budget` evaluations are
// recorded, started again from the best point whenever it stops early. `step` > 0 sets the first steps of
// a local algorithm; `name` is for the error of an algorithm that stops without evaluating.
Maximization spend_budget(const std::function<double(const std::vector<double>&)>& objective,
                          const std::vector<Range>& bounds, std::vector<double> x, double step, int budget,
                          nlopt::algorithm algorithm, const std::string& name) {
  if (budget < 1) throw std::invalid_argument("maximize: budget must be at least 1");
  const unsigned n = static_cast<unsigned>(bounds.size());
  std::vector<double> lo, hi;
  for (const Range& b : bounds) {
    lo.push_back(b.lo);
    hi.push_back(b.hi);
  }
  Maximization record;
  Run run{&objective, &record, static_cast<std::size_t>(budget), nullptr};
  while (record.values.size() < run.budget) {
    const std::size_t before = record.values.size();
    nlopt::opt opt(algorithm, n);
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_max_objective(callback, &run);
    if (step > 0) opt.set_initial_step(step);
    // The budget is the only stopping rule: no tolerances, no time limit (a time limit would make the
    // result depend on the machine).
    opt.set_maxeval(static_cast<int>(run.budget - before));
    double value = 0;
    try {
      opt.optimize(x, value);
    } catch (const nlopt::forced_stop&) {
      // the budget was reached inside an initial population, or the objective threw (below)
    } catch (const nlopt::roundoff_limited&) {
      // the algorithm can make no more progress: started again below with what remains
    }
    if (run.error) std::rethrow_exception(run.error);
    if (record.values.size() == before)
      throw std::logic_error(fmt::format("maximize: NLopt {} stopped without evaluating", name));
    x = record.points[record.best];
  }
  return record;
}

}  // namespace

const std::vector<std::string>& global_algorithm_names() {
  static const std::vector<std::string> names = {"crs2", "isres", "esch"};
  return names;
}

std::string global_algorithm_name(GlobalAlgorithm a) { return global_algorithm_names().at(static_cast<int>(a)); }

std::string nlopt_algorithm_name(GlobalAlgorithm a) {
  static const char* const names[] = {"GN_CRS2_LM", "GN_ISRES", "GN_ESCH"};
  return names[static_cast<int>(a)];
}

GlobalAlgorithm global_algorithm_named(const std::string& name) {
  const auto& names = global_algorithm_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<GlobalAlgorithm>(i);
  throw UserError(fmt::format("--algorithm {}: unknown algorithm (known: {})", name, fmt::join(names, ", ")));
}

Maximization maximize(const std::function<double(const std::vector<double>&)>& objective,
                      const std::vector<Range>& bounds, int budget, unsigned long seed, GlobalAlgorithm algorithm) {
  std::vector<double> centre;
  for (const Range& b : bounds) centre.push_back((b.lo + b.hi) / 2);
  return maximize(objective, bounds, std::move(centre), budget, seed, algorithm);
}

Maximization maximize(const std::function<double(const std::vector<double>&)>& objective,
                      const std::vector<Range>& bounds, std::vector<double> start, int budget, unsigned long seed,
                      GlobalAlgorithm algorithm) {
  if (start.size() != bounds.size()) throw std::invalid_argument("maximize: start and bounds differ in size");
  for (std::size_t i = 0; i < start.size(); ++i) start[i] = std::clamp(start[i], bounds[i].lo, bounds[i].hi);
  nlopt::srand(seed);  // this thread's generator (see the header)
  return spend_budget(objective, bounds, std::move(start), 0, budget, nlopt_algorithm(algorithm),
                      nlopt_algorithm_name(algorithm));
}

const std::vector<std::string>& local_algorithm_names() {
  static const std::vector<std::string> names = {"subplex", "bobyqa"};
  return names;
}

std::string local_algorithm_name(LocalAlgorithm a) { return local_algorithm_names().at(static_cast<int>(a)); }

Maximization maximize_from(const std::function<double(const std::vector<double>&)>& objective,
                           const std::vector<Range>& bounds, std::vector<double> start, double step, int budget,
                           LocalAlgorithm algorithm) {
  if (start.size() != bounds.size()) throw std::invalid_argument("maximize_from: start and bounds differ in size");
  if (!(step > 0)) throw std::invalid_argument("maximize_from: step must be positive");
  for (std::size_t i = 0; i < start.size(); ++i) start[i] = std::clamp(start[i], bounds[i].lo, bounds[i].hi);
  const nlopt::algorithm a = algorithm == LocalAlgorithm::Subplex ? nlopt::LN_SBPLX : nlopt::LN_BOBYQA;
  return spend_budget(objective, bounds, std::move(start), step, budget, a, local_algorithm_name(algorithm));
}

}  // namespace snakebot
