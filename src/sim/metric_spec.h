// What a metric declares about itself: its name, unit, meaning and source, how a trial yields it
// and how trials aggregate into a summary row. The summary (summary.json, summary.csv), the plots
// and docs/METRICS.md's table are made from this list (metrics.cpp) and nothing else, so a new
// metric is one spec and one list entry (CONTRIBUTING.md).
//
// A trial yields a metric in one of two ways: from the trial record's fields (`of`: the paper's
// success, collisions, travel time), or from a meter the trial loop runs beside the world, which
// sees every physics step and leaves one value, written to the trial record under the metric's
// name (trials.jsonl, `porca run`, the trace's result).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/planner_interface.h"
#include "sim/scenario.h"

namespace porca::sim {

class World;
struct TrialResult;

/// How the counted trials of a row make its value (docs/METRICS.md).
enum class Aggregate {
  kRate,     ///< Share of trials whose value is nonzero, Wilson 95 % interval: {value, ci95, count, of}.
  kMean,     ///< Mean, Student t 95 % interval: {value, ci95, n}.
  kAverage,  ///< The mean alone: a number.
  kCount,    ///< The sum, an integer.
  kMin,      ///< Smallest value.
  kMax,      ///< Largest value.
  kMedian,   ///< Median by nearest rank (core::nearest_rank).
};

/// Which trials of a row count (the paper counts successful trials only, §VI-B).
enum class Over { kAllTrials, kSuccessfulTrials };

/// One trial's measure of a metric, fed by the trial loop.
class TrialMeter {
 public:
  virtual ~TrialMeter() = default;
  /// After every physics step; `command` is the decision in force, `dt` the step (s).
  virtual void step(const World& world, const Command& command, double dt) = 0;
  /// The trial's value, once it has ended (nullopt: none, e.g. nothing to measure).
  virtual std::optional<double> value(const TrialResult& result) const = 0;
};

struct MetricSpec {
  /// Its key in summary rows, lower case with '_'; "a.b" is b inside a's object (CSV column a_b).
  std::string name;
  std::string unit;     ///< "s", "m", "m/s", ...; empty when dimensionless.
  std::string meaning;  ///< One line: what the per-trial value is.
  std::string source;   ///< Where the definition comes from ("the paper, §VI-B", "ours").
  Over over = Over::kAllTrials;
  Aggregate how = Aggregate::kMean;
  /// The trial's value from its record (nullopt: the trial does not count). Unset for a metric
  /// with a meter: its value is the meter's.
  std::function<std::optional<double>(const TrialResult&)> of;
  /// A per-trial meter (unset: `of` reads the record).
  std::function<std::unique_ptr<TrialMeter>(const Scenario&)> meter;
  /// Non-empty: `porca plot` draws the metric under this title (rates and means).
  std::string plot_title;
  /// One of the paper's Table II columns: every summary must have it.
  bool table2 = false;
  /// Depends on the machine and its load (never compared between runs).
  bool timing = false;
};

/// Every metric: the built-in ones in summary order, then those added.
const std::vector<const MetricSpec*>& metric_specs();
/// Adds a metric after the built-in ones (before any run; not thread-safe). Throws
/// std::invalid_argument for a name already taken. The spec must outlive every use.
void add_metric(const MetricSpec& spec);

/// The trial's value of `spec` (its meter's, from the record's measures, or `of`).
std::optional<double> trial_value(const MetricSpec& spec, const TrialResult& result);

/// "mean, t 95 %" and the like, for docs and help.
std::string aggregate_text(Aggregate how);

/// docs/METRICS.md's table of the metrics: key, unit, trials counted, per trial, aggregate, source.
std::string metrics_markdown();

}  // namespace porca::sim
