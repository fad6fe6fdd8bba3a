// A contributor's metric, written as CONTRIBUTING.md says: this one file and one entry in a list
// (list.cpp). The vehicle's top speed in a trial, measured by a meter at every physics step.
#include <algorithm>
#include <memory>

#include "sim/metric_spec.h"
#include "sim/world.h"
#include "toys.h"

namespace porca::toys {

namespace {

class TopSpeed final : public sim::TrialMeter {
 public:
  void step(const sim::World& world, const sim::Command&, double) override {
    top_ = std::max(top_, world.vehicle().speed);
  }
  std::optional<double> value(const sim::TrialResult&) const override { return top_; }

 private:
  double top_ = 0.0;
};

}  // namespace

const sim::MetricSpec& toy_metric_spec() {
  static const sim::MetricSpec spec = [] {
    sim::MetricSpec s;
    s.name = "toy_top_speed";
    s.unit = "m/s";
    s.meaning = "the vehicle's highest speed in the trial";
    s.source = "a test build's toy";
    s.over = sim::Over::kAllTrials;
    s.how = sim::Aggregate::kMean;
    s.meter = [](const sim::Scenario&) { return std::make_unique<TopSpeed>(); };
    s.plot_title = "Top speed, m/s";
    return s;
  }();
  return spec;
}

}  // namespace porca::toys
