#include "planners/planner_fields.h"

#include <cmath>
#include <limits>

#include "models/model_registry.h"
#include "sim/input_error.h"
#include "sim/scenario_fields.h"
#include "sim/text_format.h"

namespace porca::planners {

namespace {

using sim::above;
using sim::in;

/// The driving planners' search at the paper's K = 100 scenarios, with a fixed 100 trials per
/// decision (not the paper's 0.3 s of wall clock) so that results are bit-identical per seed at
/// any thread count; `trials=0` searches for time_per_move instead. Rollouts keep their 6 steps;
/// in them (the lower bound only: the tree keeps the full model) pedestrians walk by Pref-Vel
/// unless they touch the footprint (rollout_model_range 0). Measured on the whole 300-trial
/// table against 1 m, the default before: the same success and collision rates, the standing
/// crowd crossed sooner (its travel time now agrees with the paper's budget's, where 1 m's did
/// not), the table about a third cheaper (docs/PERFORMANCE.md). Tried and withdrawn before:
/// 3-step rollouts with 3 m, under which POMDP-Pref-Vel stood still before the stationary crowd.
PomdpConfig pomdp_defaults(std::string motion_model) {
  PomdpConfig c;
  c.despot.scenarios = 100;
  c.despot.max_trials = 100;
  c.despot.time_per_move = 0.3;
  c.despot.max_depth = 90;
  c.despot.rollout_depth = 6;
  c.despot.continue_rollouts = true;  // a PORCA step costs far more than a state copy
  // With threads > 1: a rollout costs tens of microseconds, a fork a few, so even the three
  // rollouts of a one-particle node's expansion (most nodes below the root) are shared.
  c.despot.parallel_min_particles = 2;
  c.pomdp.rollout_model_range = 0.0;
  c.motion_model = std::move(motion_model);
  return c;
}

sim::FieldTable<PomdpConfig> make_pomdp_fields(const std::string& default_model) {
  using F = sim::Fields<PomdpConfig>;
  return sim::FieldTable<PomdpConfig>(pomdp_defaults(default_model), {
      F::integer("scenarios", in(1.0, 100000.0), [](auto& c) -> auto& { return c.despot.scenarios; },
                 "K: sampled scenarios (particles) per search; the paper's is 100"),
      F::integer("trials", in(0.0, 1e7), [](auto& c) -> auto& { return c.despot.max_trials; },
                 "DESPOT trials per decision (fixed: reproducible); 0: search for time_per_move instead"),
      F::number("time_per_move", "s", in(0.0, 60.0), [](auto& c) -> auto& { return c.despot.time_per_move; },
                "wall-clock budget per decision when trials = 0 (the paper's 0.3 s)"),
      F::integer("max_depth", in(1.0, 500.0), [](auto& c) -> auto& { return c.despot.max_depth; }, "D: tree depth limit"),
      F::integer("rollout_depth", in(0.0, 500.0), [](auto& c) -> auto& { return c.despot.rollout_depth; },
                 "default-policy steps at a new node"),
      F::number("xi", "", above(0.0, 1.0), [](auto& c) -> auto& { return c.despot.xi; },
                "target gap fraction of the weighted excess uncertainty"),
      F::number("lambda", "", in(0.0, 100.0), [](auto& c) -> auto& { return c.despot.lambda; },
                "regularisation per belief node"),
      F::integer("threads", in(1.0, 64.0), [](auto& c) -> auto& { return c.despot.threads; },
                 "OpenMP threads inside one search (the same tree and action at any count); for a single run "
                 "on idle cores: the search forks for every expansion, so trials run side by side by bench "
                 "--threads should keep 1"),
      F::integer("max_pedestrians", in(0.0, 100.0), [](auto& c) -> auto& { return c.pomdp.max_pedestrians; },
                 "the nearest this many pedestrians are in the POMDP's state (the paper's n)"),
      F::number("range", "m", above(0.0, 100.0), [](auto& c) -> auto& { return c.pomdp.range; },
                "pedestrians farther from the vehicle are left out"),
      F::number("pedestrian_noise", "m", in(0.0, 5.0), [](auto& c) -> auto& { return c.pomdp.pedestrian_noise; },
                "std. dev. of a pedestrian's position noise per step at walking speed"),
      F::number("observation_cell", "m", above(0.0, 10.0), [](auto& c) -> auto& { return c.pomdp.observation_cell; },
                "cell of the observation hash: positions in one cell are one observation"),
      F::number("collision_margin", "m", in(0.0, 1.0), [](auto& c) -> auto& { return c.pomdp.collision_margin; },
                "closer to the footprint than this counts as a collision inside the POMDP"),
      F::choice("rollout_policy", {"brake-near", "stop-short"},
                [](const PomdpConfig& c) {
                  return std::string(c.pomdp.rollout_policy == DrivingPomdpParams::RolloutPolicy::kStopShort ? "stop-short"
                                                                                                            : "brake-near");
                },
                [](PomdpConfig& c, const std::string& w) {
                  c.pomdp.rollout_policy = w == "stop-short" ? DrivingPomdpParams::RolloutPolicy::kStopShort
                                                             : DrivingPomdpParams::RolloutPolicy::kBrakeNear;
                },
                "the rollouts' default policy: brake-near decelerates within 3 m of a pedestrian ahead, stop-short "
                "keeps a speed that stops rollout_stop_margin short of them"),
      F::choice("leaf_value", {"keep-speed", "resume"},
                [](const PomdpConfig& c) {
                  return std::string(c.pomdp.leaf == DrivingPomdpParams::LeafValue::kResume ? "resume" : "keep-speed");
                },
                [](PomdpConfig& c, const std::string& w) {
                  c.pomdp.leaf = w == "resume" ? DrivingPomdpParams::LeafValue::kResume
                                               : DrivingPomdpParams::LeafValue::kKeepSpeed;
                },
                "the value after a truncated rollout: keep-speed keeps its last speed to the goal, resume "
                "accelerates at once to v_max (the upper bound's value from there)"),
      F::number("rollout_stop_margin", "m", in(0.0, 10.0), [](auto& c) -> auto& { return c.pomdp.stop_margin; },
                "stop-short's margin"),
      F::number("rollout_model_range", "m", in(0.0, 1000.0),
                [](auto& c) -> auto& { return c.pomdp.rollout_model_range; },
                "in rollouts, pedestrians farther from the footprint walk by Pref-Vel (an approximation; 0: all but "
                "those touching it; inf: exact)")
          .infinity_allowed(),
      F::number("belief_sigma", "m/s", above(0.0, 10.0), [](auto& c) -> auto& { return c.belief.sigma; },
                "spread of observed velocities around an intention's prediction"),
      F::choice("belief_likelihood", {"pref-vel", "model"},
                [](const PomdpConfig& c) {
                  return std::string(c.belief.likelihood == Likelihood::kModel ? "model" : "pref-vel");
                },
                [](PomdpConfig& c, const std::string& w) {
                  c.belief.likelihood = w == "model" ? Likelihood::kModel : Likelihood::kPrefVel;
                },
                "what an intention predicts in the belief update: pref-vel walks straight to the goal, model uses "
                "the planner's motion model"),
      F::choice("motion_model", {"porca", "orca", "social-force", "pref-vel", "const-vel"}, &PomdpConfig::motion_model,
                "the pedestrians' model inside the POMDP"),
  });
}

/// The value of `key` as the field's kind, checked against [lo, hi]; throws the --param error.
double parse_value(const sim::FieldSpec& s, const std::string& key, const std::string& text, double lo, double hi) {
  const auto fail = [&](const std::string& expected) -> InputError {
    return InputError("--param " + key + "=" + text + ": expected " + expected);
  };
  const std::string range = sim::interval_text(lo, hi, s.range.lo_open, s.kind == sim::FieldKind::kInteger);
  if (s.kind == sim::FieldKind::kInteger) {
    const auto x = parse_integer(text);
    if (!x || static_cast<double>(*x) < lo || static_cast<double>(*x) > hi) throw fail("an integer in " + range);
    return static_cast<double>(*x);
  }
  if (s.infinity && text == "inf") return std::numeric_limits<double>::infinity();
  const auto x = parse_double(text);
  if (!x || *x < lo || *x > hi || (s.range.lo_open && *x <= lo)) {
    throw fail("a number in " + range + (s.infinity ? " or inf" : ""));
  }
  return *x;
}

std::string parse_choice(const sim::FieldSpec& s, const std::string& key, const std::string& text) {
  for (const auto& c : s.choices) {
    if (c == text) return text;
  }
  throw InputError("--param " + key + "=" + text + ": expected one of " + sim::choices_text(s.choices));
}

}  // namespace

sim::Resolve resolver(const sim::Scenario& scenario) {
  return [&scenario](const std::string& field) { return sim::scenario_value(scenario, field); };
}

template <class T>
T read_params(const sim::FieldTable<T>& table, const std::string& planner, const PlannerParams& params,
              const sim::Resolve& scenario) {
  T out = table.defaults();
  for (const auto& f : table.fields()) {
    const std::string key = planner + "." + f.spec.name;
    const auto it = params.values().find(key);
    if (f.spec.kind == sim::FieldKind::kChoice) {
      if (it != params.values().end()) f.set_text(out, parse_choice(f.spec, key, it->second));
      continue;
    }
    if (it == params.values().end()) {
      f.set(out, table.default_value(f, out, scenario));
      continue;
    }
    const double lo = table.bound(f.spec.range.lo, out, scenario);
    const double hi = table.bound(f.spec.range.hi, out, scenario);
    f.set(out, parse_value(f.spec, key, it->second, lo, hi));
  }
  return out;
}

template ConstSpeedParams read_params(const sim::FieldTable<ConstSpeedParams>&, const std::string&,
                                      const PlannerParams&, const sim::Resolve&);
template ReactiveParams read_params(const sim::FieldTable<ReactiveParams>&, const std::string&, const PlannerParams&,
                                    const sim::Resolve&);
template DynamicHybridAStarParams read_params(const sim::FieldTable<DynamicHybridAStarParams>&, const std::string&,
                                              const PlannerParams&, const sim::Resolve&);
template PomdpConfig read_params(const sim::FieldTable<PomdpConfig>&, const std::string&, const PlannerParams&,
                                 const sim::Resolve&);

const sim::FieldTable<ConstSpeedParams>& const_speed_fields() {
  using F = sim::Fields<ConstSpeedParams>;
  static const sim::FieldTable<ConstSpeedParams> table(ConstSpeedParams{}, {
      F::number("speed", "m/s", above(0.0, "vehicle.max_speed"), &ConstSpeedParams::speed,
                "the one speed it drives (the benchmark sets POMDP-PORCA's average speed, as the paper does)")
          .default_from("vehicle.default_speed"),
  });
  return table;
}

const sim::FieldTable<ReactiveParams>& reactive_fields() {
  using F = sim::Fields<ReactiveParams>;
  static const sim::FieldTable<ReactiveParams> table(ReactiveParams{}, {
      F::number("d_near", "m", above(0.0, 50.0), &ReactiveParams::d_near,
                "brake when the nearest pedestrian ahead in the corridor is closer (the paper gives none)"),
      F::number("d_far", "m", in("d_near", 50.0), &ReactiveParams::d_far, "speed up when they are farther"),
      F::number("corridor_margin", "m", in(0.0, 10.0), &ReactiveParams::corridor_margin,
                "the corridor is the footprint's sweep along the path, widened by this on each side"),
      F::number("lookahead", "m", above(0.0, 100.0), &ReactiveParams::lookahead,
                "pedestrians further ahead along the path are ignored"),
  });
  return table;
}

const sim::FieldTable<DynamicHybridAStarParams>& dynamic_hybrid_astar_fields() {
  using F = sim::Fields<DynamicHybridAStarParams>;
  static const sim::FieldTable<DynamicHybridAStarParams> table(DynamicHybridAStarParams{}, {
      F::number("horizon", "s", above(0.0, 20.0), &DynamicHybridAStarParams::horizon, "how far ahead each plan looks"),
      F::integer("steering_samples", in(1.0, 9.0), &DynamicHybridAStarParams::steering_samples,
                 "steering angles per expansion, odd (straight ahead is one)"),
      F::number("safety_margin", "m", in(0.0, 2.0), &DynamicHybridAStarParams::safety_margin,
                "clearance kept from predicted pedestrians"),
      F::integer("max_expansions", in(1.0, 1e7), &DynamicHybridAStarParams::max_expansions, "search budget per decision"),
      F::number("speed_change_penalty", "s", in(0.0, 10.0), &DynamicHybridAStarParams::speed_change_penalty,
                "cost per ACCELERATE or DECELERATE"),
      F::number("lateral_penalty", "s/(s m)", in(0.0, 10.0), &DynamicHybridAStarParams::lateral_penalty,
                "cost per second per metre off the path"),
  });
  return table;
}

const sim::FieldTable<PomdpConfig>& pomdp_fields(const std::string& planner) {
  static const sim::FieldTable<PomdpConfig> porca = make_pomdp_fields("porca");
  static const sim::FieldTable<PomdpConfig> pref_vel = make_pomdp_fields("pref-vel");
  return planner == "pomdp-porca" ? porca : pref_vel;
}

}  // namespace porca::planners
