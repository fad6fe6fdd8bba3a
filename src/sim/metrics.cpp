// The built-in metrics (metric_spec.h), in the order summary rows and CSV columns show them:
// the paper's Table II first (§VI-B: "a trial is considered as successful if the vehicle reaches
// its goal within 6 minutes. We computed the average collision rate, travel time and accel/decel
// number using only the successful trials"), then ours.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/metric_spec.h"
#include "sim/trial.h"
#include "sim/trial_meters.h"

namespace porca::sim {

namespace {

using Value = std::optional<double>;

MetricSpec metric(std::string name, std::string unit, Over over, Aggregate how,
                std::function<Value(const TrialResult&)> of, std::string meaning, std::string source,
                std::string plot_title = "") {
  MetricSpec s;
  s.name = std::move(name);
  s.unit = std::move(unit);
  s.over = over;
  s.how = how;
  s.of = std::move(of);
  s.meaning = std::move(meaning);
  s.source = std::move(source);
  s.plot_title = std::move(plot_title);
  return s;
}

MetricSpec table2(MetricSpec s) {
  s.table2 = true;
  return s;
}

MetricSpec timing(MetricSpec s) {
  s.timing = true;
  return s;
}

std::vector<MetricSpec> built_in() {
  constexpr Over all = Over::kAllTrials;
  constexpr Over successes = Over::kSuccessfulTrials;
  const std::string paper = "the paper, §VI-B";
  const auto finite_clearance = [](const TrialResult& r) -> Value {
    return std::isfinite(r.min_clearance_m) ? Value(r.min_clearance_m) : std::nullopt;
  };
  return {
      table2(metric("success_rate", "", all, Aggregate::kRate, [](const TrialResult& r) { return Value(r.reached_goal); },
           "the vehicle reached its goal within simulation.time_limit", paper, "Success rate")),
      table2(metric("collision_rate", "", successes, Aggregate::kRate, [](const TrialResult& r) { return Value(r.collided); },
           "at least one collision (the vehicle driving into a pedestrian)", paper,
           "Collision rate (successful trials)")),
      table2(metric("travel_time_s", "s", successes, Aggregate::kMean, [](const TrialResult& r) { return Value(r.travel_time_s); },
           "time to the goal", paper, "Travel time, s (successful trials)")),
      table2(metric("accel_decel", "", successes, Aggregate::kMean,
           [](const TrialResult& r) { return Value(r.accelerations + r.decelerations); },
           "ACCELERATE + DECELERATE actions chosen", paper, "ACCELERATE + DECELERATE actions (successful trials)")),
      metric("mean_speed", "m/s", successes, Aggregate::kMean, [](const TrialResult& r) { return Value(r.mean_speed); },
           "distance driven / time run (what Const-Speed is matched to)", paper),
      metric("collision_rate_all_trials", "", all, Aggregate::kRate, [](const TrialResult& r) { return Value(r.collided); },
           "at least one collision, failures included", "ours"),
      metric("contact_rate", "", successes, Aggregate::kRate, [](const TrialResult& r) { return Value(r.contacts > 0); },
           "at least one contact in any direction while moving", "ours"),
      metric("collisions_total", "", all, Aggregate::kCount, [](const TrialResult& r) { return Value(r.collisions); },
           "collisions", "ours"),
      metric("min_clearance_m.mean", "m", all, Aggregate::kAverage, finite_clearance,
           "smallest footprint-to-pedestrian distance (negative: overlap)", "ours"),
      metric("min_clearance_m.min", "m", all, Aggregate::kMin, finite_clearance,
           "smallest footprint-to-pedestrian distance (negative: overlap)", "ours"),
      timing(metric("planning_ms.p50_median", "ms", all, Aggregate::kMedian,
                  [](const TrialResult& r) { return Value(r.planning_ms_p50); }, "the trial's median decision time",
                  "ours")),
      timing(metric("planning_ms.p95_median", "ms", all, Aggregate::kMedian,
                  [](const TrialResult& r) { return Value(r.planning_ms_p95); }, "the trial's p95 decision time",
                  "ours")),
      timing(metric("planning_ms.max", "ms", all, Aggregate::kMax,
                  [](const TrialResult& r) { return Value(r.planning_ms_max); }, "the trial's longest decision", "ours")),
      metric("despot_trials_per_decision", "", all, Aggregate::kAverage,
           [](const TrialResult& r) { return Value(r.planner_stat("trials")); },
           "search trials per decision (the planner's 'trials' statistic; 0 without one)", "ours"),
      metric("timeouts", "", all, Aggregate::kCount, [](const TrialResult& r) { return Value(r.timeouts); },
           "decisions whose budget ran out", "ours"),
      timing(metric("realtime_factor.median", "", all, Aggregate::kMedian,
                  [](const TrialResult& r) { return Value(r.realtime_factor); }, "simulated time / wall time", "ours")),
      timing(metric("realtime_factor.min", "", all, Aggregate::kMin,
                  [](const TrialResult& r) { return Value(r.realtime_factor); }, "simulated time / wall time", "ours")),
  };
}

std::vector<MetricSpec> every_built_in() {
  std::vector<MetricSpec> specs = built_in();
  const auto time_vs_human = metric(
      "time_vs_human", "", Over::kSuccessfulTrials, Aggregate::kMean,
      [](const TrialResult& r) -> Value {
        if (!r.human_travel_time_s || !r.reached_goal) return std::nullopt;
        return r.travel_time_s / *r.human_travel_time_s;
      },
      "travel time over the recorded human driver's on the same clip (imported clips)", "ours");
  // After the paper's and the record's: the human driver's time, then what meters measure.
  const auto at = std::find_if(specs.begin(), specs.end(), [](const MetricSpec& m) { return m.timing; });
  specs.insert(at, time_vs_human);
  for (auto& m : trial_meter_specs()) specs.insert(std::find_if(specs.begin(), specs.end(), [](const MetricSpec& x) {
                                                     return x.timing;
                                                   }), std::move(m));
  return specs;
}

std::vector<const MetricSpec*>& metric_list() {
  static const std::vector<MetricSpec> specs = every_built_in();
  static std::vector<const MetricSpec*> out = [] {
    std::vector<const MetricSpec*> v;
    for (const auto& s : specs) v.push_back(&s);
    return v;
  }();
  return out;
}

}  // namespace

const std::vector<const MetricSpec*>& metric_specs() { return metric_list(); }

void add_metric(const MetricSpec& spec) {
  for (const MetricSpec* s : metric_list()) {
    if (s->name == spec.name) throw std::invalid_argument("add_metric: a metric '" + spec.name + "' exists already");
  }
  metric_list().push_back(&spec);
}

std::optional<double> trial_value(const MetricSpec& spec, const TrialResult& result) {
  if (spec.of) return spec.of(result);
  for (const auto& [name, value] : result.measures) {
    if (name == spec.name) return value;
  }
  return std::nullopt;
}

std::string aggregate_text(Aggregate how) {
  switch (how) {
    case Aggregate::kRate: return "rate, Wilson 95 %";
    case Aggregate::kMean: return "mean, Student t 95 %";
    case Aggregate::kAverage: return "mean";
    case Aggregate::kCount: return "sum";
    case Aggregate::kMin: return "minimum";
    case Aggregate::kMax: return "maximum";
    case Aggregate::kMedian: return "median (nearest rank)";
  }
  return "";
}

std::string metrics_markdown() {
  std::string out = "| key | unit | trials | per trial | aggregate | source |\n|---|---|---|---|---|---|\n";
  for (const MetricSpec* m : metric_specs()) {
    out += "| `" + m->name + "` | " + m->unit + " | " + (m->over == Over::kAllTrials ? "all" : "successful") + " | " +
           m->meaning + (m->timing ? " (timing: depends on the machine)" : "") + " | " + aggregate_text(m->how) + " | " +
           m->source + " |\n";
  }
  return out;
}

}  // namespace porca::sim
