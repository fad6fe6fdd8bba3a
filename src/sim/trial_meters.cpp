// The metrics a trial measures beside the world (metric_spec.h, TrialMeter): comfort, social
// compliance, collision depth and speed, and the recorded human driver's comfort. The arithmetic
// is in measures.h; definitions and sources in docs/METRICS.md (`porca docs` writes its table
// from these specs).
#include "sim/trial_meters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "models/vehicle_footprint.h"
#include "sim/measures.h"
#include "sim/trial.h"
#include "sim/world.h"

namespace porca::sim {

namespace {

using Value = std::optional<double>;

/// Comfort of our drive: one ComfortMeasure fed every physics step; `read` picks the figure.
class ComfortMeter final : public TrialMeter {
 public:
  using Read = Value (*)(const ComfortMeasure&);
  ComfortMeter(const Scenario& s, Read read)
      : measure_(s.vehicle.start_speed), read_(read), substeps_(s.simulation.substeps),
        period_(s.simulation.planner_period) {}
  void step(const World& world, const Command&, double dt) override {
    const VehicleState& v = world.vehicle();
    if (step_++ % substeps_ == 0) measure_.period(v.speed, period_);  // the period's speed, set at its start
    measure_.steering(v.steering, dt);
    measure_.step(v.speed, dt);
  }
  Value value(const TrialResult&) const override { return read_(measure_); }

 private:
  ComfortMeasure measure_;
  Read read_;
  int substeps_;
  double period_;
  long long step_ = 0;
};

/// Person-seconds inside people's intimate or personal space (Hall 1966).
class ProxemicsMeter final : public TrialMeter {
 public:
  explicit ProxemicsMeter(double distance) : distance_(distance) {}
  void step(const World& world, const Command&, double dt) override {
    const models::VehicleAgent v = world.vehicle_agent();
    const models::Footprint footprint(v);
    const double reach = 0.5 * std::hypot(v.length, v.width) + distance_;
    for (const auto& p : world.pedestrians()) {
      if (!p.present) continue;
      const models::Vec2& x = p.agent.position;
      if ((x - v.position).norm() > reach + p.agent.radius) continue;  // cannot be inside
      if (footprint.distance(x) - p.agent.radius < distance_) inside_ += dt;
    }
  }
  Value value(const TrialResult&) const override { return inside_; }

 private:
  double distance_;
  double inside_ = 0.0;
};

/// The smallest time to contact with anyone, each planner period, by straight-line extrapolation
/// of the vehicle's and each person's velocity (measures.h, time_to_contact), within 10 s.
class TimeToContactMeter final : public TrialMeter {
 public:
  static constexpr double kHorizon = 10.0;
  explicit TimeToContactMeter(const Scenario& s) : substeps_(s.simulation.substeps) {}
  void step(const World& world, const Command&, double) override {
    if (step_++ % substeps_ != 0) return;
    const models::VehicleAgent v = world.vehicle_agent();
    const models::Vec2 axis(std::cos(v.heading), std::sin(v.heading));
    const double reach = 0.5 * std::hypot(v.length, v.width);
    for (const auto& p : world.pedestrians()) {
      if (!p.present) continue;
      const models::Vec2 d = p.agent.position - v.position;
      const models::Vec2 u = p.agent.velocity - v.velocity;
      // Quick rejection: the gap cannot close within the horizon at the relative speed.
      if (d.norm() - reach - p.agent.radius > u.norm() * kHorizon) continue;
      const models::Vec2 q(d.dot(axis), axis.x() * d.y() - axis.y() * d.x());
      const models::Vec2 w(u.dot(axis), axis.x() * u.y() - axis.y() * u.x());
      const auto t = time_to_contact(0.5 * v.length, 0.5 * v.width, q, w, p.agent.radius, kHorizon);
      if (t && (!best_ || *t < *best_)) best_ = t;
    }
  }
  Value value(const TrialResult&) const override { return best_; }

 private:
  int substeps_;
  long long step_ = 0;
  Value best_;
};

/// People the vehicle made walk off their way: a person counts once when, with the vehicle within
/// 2 m and nearer than anyone else, their velocity is more than 0.3 m/s from the one they prefer
/// (toward their goal). Replayed people see nobody and never count.
class PathChangeMeter final : public TrialMeter {
 public:
  static constexpr double kNear = 2.0;       ///< m, footprint to body.
  static constexpr double kDeviation = 0.3;  ///< m/s.
  void step(const World& world, const Command&, double) override {
    const models::Footprint footprint(world.vehicle_agent());
    const auto& peds = world.pedestrians();
    for (const auto& p : peds) {
      if (!p.present || p.track || forced_.count(p.id)) continue;
      const double gap = footprint.distance(p.agent.position) - p.agent.radius;
      if (gap >= kNear || (p.agent.velocity - p.agent.pref_velocity).norm() <= kDeviation) continue;
      bool vehicle_nearest = true;
      for (const auto& o : peds) {
        if (&o == &p || !o.present) continue;
        if ((o.agent.position - p.agent.position).norm() - o.agent.radius - p.agent.radius < gap) {
          vehicle_nearest = false;
          break;
        }
      }
      if (vehicle_nearest) forced_.insert(p.id);
    }
  }
  Value value(const TrialResult&) const override { return static_cast<double>(forced_.size()); }

 private:
  std::set<int> forced_;
};

/// Collisions at least `depth` m deep: an overlap episode that counted as a collision, at its
/// deepest over the episode (World::last_overlaps), counted when it ends.
class CollisionDepthMeter final : public TrialMeter {
 public:
  explicit CollisionDepthMeter(double depth) : depth_(depth) {}
  void step(const World& world, const Command&, double) override {
    std::map<int, Episode> still;
    for (const auto& o : world.last_overlaps()) {
      Episode e = open_.count(o.id) ? open_[o.id] : Episode{};
      e.deepest = std::max(e.deepest, o.depth);
      const auto& hits = world.last_collisions();
      e.collision = e.collision || std::find(hits.begin(), hits.end(), o.id) != hits.end();
      still[o.id] = e;
    }
    for (const auto& [id, e] : open_) {
      if (!still.count(id)) close(e);
    }
    open_ = std::move(still);
  }
  Value value(const TrialResult&) const override {
    int n = closed_;
    for (const auto& [id, e] : open_) n += e.collision && e.deepest >= depth_ ? 1 : 0;
    return n;
  }

 private:
  struct Episode {
    double deepest = 0.0;
    bool collision = false;
  };
  void close(const Episode& e) { closed_ += e.collision && e.deepest >= depth_ ? 1 : 0; }
  double depth_;
  std::map<int, Episode> open_;
  int closed_ = 0;
};

/// The vehicle's highest speed at a contact (m/s), none without one.
class ContactSpeedMeter final : public TrialMeter {
 public:
  void step(const World& world, const Command&, double) override {
    if (world.last_contacts().empty()) return;
    if (!best_ || world.vehicle().speed > *best_) best_ = world.vehicle().speed;
  }
  Value value(const TrialResult&) const override { return best_; }

 private:
  Value best_;
};

/// The recorded human drive's comfort (imported clips; none in synthetic scenarios): its speed
/// sampled at the planner period up to its arrival, as ours is.
class HumanComfortMeter final : public TrialMeter {
 public:
  HumanComfortMeter(const Scenario& s, ComfortMeter::Read read) {
    if (!s.recording || s.recording->vehicle_track.size() < 2) return;
    const auto& track = s.recording->vehicle_track;
    const double period = s.simulation.planner_period, end = s.recording->human_travel_time_s;
    const auto speed_at = [&](double t) {
      auto it = std::lower_bound(track.begin(), track.end(), t, [](const VehicleSample& v, double x) { return v.t < x; });
      if (it == track.begin()) return it->speed;
      if (it == track.end()) return track.back().speed;
      const auto& b = *it;
      const auto& a = *(it - 1);
      return a.speed + (b.speed - a.speed) * (t - a.t) / (b.t - a.t);
    };
    ComfortMeasure m(speed_at(track.front().t));
    for (double t = track.front().t + period; t <= track.front().t + end + 1e-9; t += period) m.period(speed_at(t), period);
    value_ = read(m);
  }
  void step(const World&, const Command&, double) override {}
  Value value(const TrialResult&) const override { return value_; }

 private:
  Value value_;
};

MetricSpec meter(std::string name, std::string unit, Aggregate how, std::string meaning, std::string source,
                 std::function<std::unique_ptr<TrialMeter>(const Scenario&)> make, std::string plot_title = "") {
  MetricSpec s;
  s.name = std::move(name);
  s.unit = std::move(unit);
  s.over = Over::kAllTrials;
  s.how = how;
  s.meaning = std::move(meaning);
  s.source = std::move(source);
  s.meter = std::move(make);
  s.plot_title = std::move(plot_title);
  return s;
}

MetricSpec comfort(std::string name, std::string unit, ComfortMeter::Read read, std::string meaning,
                   std::string plot_title = "") {
  return meter(std::move(name), std::move(unit), Aggregate::kMean, std::move(meaning),
               "ours; as in nuPlan's closed-loop comfort metrics (acceleration, jerk)",
               [read](const Scenario& s) { return std::make_unique<ComfortMeter>(s, read); }, std::move(plot_title));
}

MetricSpec human(std::string name, std::string unit, ComfortMeter::Read read, std::string meaning) {
  return meter(std::move(name), std::move(unit), Aggregate::kMean, std::move(meaning),
               "ours (the recorded drive of an imported clip; none in synthetic scenarios)",
               [read](const Scenario& s) { return std::make_unique<HumanComfortMeter>(s, read); });
}

}  // namespace

std::vector<MetricSpec> trial_meter_specs() {
  using CM = ComfortMeasure;
  const std::string hall = "Hall, The Hidden Dimension (1966): intimate distance up to 0.45 m, personal up to 1.2 m";
  return {
      comfort("accel_rms", "m/s^2", [](const CM& m) { return m.accel_rms(); },
              "RMS longitudinal acceleration, per planner period", "Acceleration RMS, m/s^2"),
      comfort("accel_max", "m/s^2", [](const CM& m) { return m.accel_max(); }, "largest |longitudinal acceleration|"),
      comfort("jerk_rms", "m/s^3", [](const CM& m) { return m.jerk_rms(); }, "RMS longitudinal jerk, per planner period",
              "Jerk RMS, m/s^3"),
      comfort("jerk_max", "m/s^3", [](const CM& m) { return m.jerk_max(); }, "largest |longitudinal jerk|"),
      comfort("steering_rate_rms", "rad/s", [](const CM& m) { return m.steering_rate_rms(); },
              "RMS steering rate, per physics step"),
      comfort("steering_rate_max", "rad/s", [](const CM& m) { return m.steering_rate_max(); }, "largest steering rate"),
      comfort("stops", "", [](const CM& m) { return Value(m.stops()); },
              "times the vehicle came to a stand (<= 0.05 m/s) after moving"),
      comfort("standing_time_s", "s", [](const CM& m) { return Value(m.standing_s()); },
              "time at <= 0.05 m/s, the start included"),
      meter("intimate_space_s", "s", Aggregate::kMean,
            "person-seconds with the footprint within 0.45 m of someone's body", hall,
            [](const Scenario&) { return std::make_unique<ProxemicsMeter>(kIntimateDistance); }),
      meter("personal_space_s", "s", Aggregate::kMean,
            "person-seconds with the footprint within 1.2 m of someone's body", hall,
            [](const Scenario&) { return std::make_unique<ProxemicsMeter>(kPersonalDistance); },
            "Time in personal space (1.2 m), person-s"),
      meter("min_ttc_s", "s", Aggregate::kMean,
            "smallest time to contact with anyone (straight-line extrapolation, 10 s horizon; none if never)",
            "ours; time to collision as in SocNavBench and nuPlan",
            [](const Scenario& s) { return std::make_unique<TimeToContactMeter>(s); }, "Smallest time to contact, s"),
      meter("forced_path_changes", "", Aggregate::kMean,
            "people whose velocity left their preferred one by > 0.3 m/s with the vehicle within 2 m and nearest",
            "ours; cf. the 'pedestrians disturbed' counts of HuNavSim's evaluator",
            [](const Scenario&) { return std::make_unique<PathChangeMeter>(); }),
      meter("collided_5mm", "", Aggregate::kRate, "a collision at least 5 mm deep (per trial: how many)", "ours",
            [](const Scenario&) { return std::make_unique<CollisionDepthMeter>(0.005); }),
      meter("collided_10mm", "", Aggregate::kRate, "a collision at least 10 mm deep (per trial: how many)", "ours",
            [](const Scenario&) { return std::make_unique<CollisionDepthMeter>(0.010); }),
      meter("contact_speed_max", "m/s", Aggregate::kMax, "the vehicle's highest speed at a contact (none without one)",
            "ours", [](const Scenario&) { return std::make_unique<ContactSpeedMeter>(); }),
      human("human_accel_rms", "m/s^2", [](const CM& m) { return m.accel_rms(); },
            "the recorded human drive's RMS acceleration, per planner period"),
      human("human_jerk_rms", "m/s^3", [](const CM& m) { return m.jerk_rms(); },
            "the recorded human drive's RMS jerk, per planner period"),
  };
}

}  // namespace porca::sim
