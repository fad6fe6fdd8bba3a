#include "planners/pomdp/pomdp_planner.h"

#include <algorithm>

#include "sim/model_spec.h"
#include "core/input_error.h"
#include "core/rng.h"

namespace porca::planners {

namespace {

using core::above;
using core::in;

/// The paper's planner (docs/PROTOCOL.md): K = 100 scenarios, the motion model for every
/// pedestrian in the tree and in the rollouts, the collision penalty at any speed. Its budget is
/// a fixed 100 trials per decision (not the paper's 0.3 s of wall clock) so that results are
/// bit-identical per seed at any thread count; `trials=0` searches for time_per_move instead.
/// Rollouts keep their 6 steps. The approximations measured against it (rollout_model_range,
/// collision_gate, leaf_value): docs/SENSITIVITY.md.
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
  c.motion_model = std::move(motion_model);
  return c;
}

core::FieldTable<PomdpConfig> make_pomdp_fields(const std::string& default_model, bool adaptive = false) {
  using F = core::Fields<PomdpConfig>;
  std::vector<core::Field<PomdpConfig>> fields = {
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
      F::number("memory_mb", "MiB", above(0.0, 1e6), [](auto& c) -> auto& { return c.despot.memory_mb; },
                "the search's own memory bound: past it no further trial starts and the decision counts as a "
                "timeout (never reached at the shipped budgets)"),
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
      F::number("pedestrian_noise_floor", "", in(0.0, 1.0),
                [](auto& c) -> auto& { return c.pomdp.pedestrian_noise_floor; },
                "the least of that noise, as a fraction of it: what a person standing still drifts per step"),
      F::number("observation_cell", "m", above(0.0, 10.0), [](auto& c) -> auto& { return c.pomdp.observation_cell; },
                "cell of the observation hash: positions in one cell are one observation"),
      F::number("collision_gate", "m/s", in(0.0, 1.0), [](auto& c) -> auto& { return c.pomdp.collision_gate; },
                "inside the POMDP a contact is a collision only while the vehicle moves faster than this; 0: at any "
                "speed (the paper's R_col); 0.05: the world's metric gate, which makes slow nudges free"),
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
                "those touching it; inf: exact, the paper's)")
          .infinity_allowed(),
      F::number("belief_sigma", "m/s", above(0.0, 10.0), [](auto& c) -> auto& { return c.belief.sigma; },
                "spread of observed velocities around an intention's prediction"),
      F::number("belief_sigma_floor", "", above(0.0, 1.0), [](auto& c) -> auto& { return c.belief.sigma_floor; },
                "for a person observed moving at speed u the spread is belief_sigma x clamp(u / 1.2 m/s, this, 1), around "
                "every prediction alike: below 1 slow motion (a step aside) is measured finely (1: one spread)"),
      F::choice("belief_likelihood", {"pref-vel", "model"},
                [](const PomdpConfig& c) {
                  return std::string(c.belief.likelihood == Likelihood::kModel ? "model" : "pref-vel");
                },
                [](PomdpConfig& c, const std::string& w) {
                  c.belief.likelihood = w == "model" ? Likelihood::kModel : Likelihood::kPrefVel;
                },
                "what an intention predicts in the belief update: pref-vel walks straight to the goal, model uses "
                "the planner's motion model"),
  };
  if (!adaptive) {
    fields.push_back(F::choice("motion_model", sim::model_names(), &PomdpConfig::motion_model,
                               "the pedestrians' model inside the POMDP"));
    return core::FieldTable<PomdpConfig>(pomdp_defaults(default_model), std::move(fields));
  }
  // The adaptive belief weighs every behaviour by its own model: no likelihood to choose.
  std::erase_if(fields, [](const core::Field<PomdpConfig>& f) { return f.spec.name == "belief_likelihood"; });
  fields.push_back(F::number("prior_porca", "", in(0.0, 1.0), [](auto& c) -> auto& { return c.behaviours.porca; },
                             "prior weight of a person who yields to the vehicle (PORCA)"));
  fields.push_back(F::number("prior_social_force", "", in(0.0, 1.0),
                             [](auto& c) -> auto& { return c.behaviours.social_force; },
                             "prior weight of a person pushed by social forces"));
  fields.push_back(F::number("prior_oblivious", "", in(0.0, 1.0), [](auto& c) -> auto& { return c.behaviours.oblivious; },
                             "prior weight of a person who ignores the vehicle and the others (Pref-Vel)"));
  fields.push_back(F::number("prior_vehicle_blind", "", in(0.0, 1.0),
                             [](auto& c) -> auto& { return c.behaviours.vehicle_blind; },
                             "prior weight of a person who avoids the others but not the vehicle (PORCA, the vehicle unseen)"));
  fields.push_back(F::number("belief_behaviour_mix", "", in(0.0, 0.999),
                             [](auto& c) -> auto& { return c.belief.behaviour_mix; },
                             "per update, the weight pulling each person's behaviour back to the prior (their goal's "
                             "mix is the intention planners' 0.01): small, as a way of treating the vehicle persists"));
  fields.push_back(F::flag("safety_brake", &PomdpConfig::safety_brake,
                           "replace an action under which a sampled behaviour collides within one period by DECELERATE "
                           "when that collides less (counted as safety_overrides)"));
  fields.push_back(F::flag("keep_clear", [](auto& c) -> auto& { return c.keep_clear.on; },
                           "do not enter a narrow stretch of the path (footprint closer than keep_clear_gap to a "
                           "wall) while anyone is within keep_clear_margin of it: DECELERATE instead (counted as "
                           "keep_clear_holds)"));
  fields.push_back(F::number("keep_clear_gap", "m", in(0.0, 5.0), [](auto& c) -> auto& { return c.keep_clear.gap; },
                             "a stretch is narrow where the footprint passes a wall closer than this (a walker's width "
                             "and a little)"));
  fields.push_back(F::number("keep_clear_margin", "m", in(0.0, 10.0),
                             [](auto& c) -> auto& { return c.keep_clear.margin; },
                             "a narrow stretch is clear when nobody is, or walking on at their velocity within keep_clear_horizon "
                             "will be, closer than this to the footprint along it"));
  fields.push_back(F::number("keep_clear_horizon", "s", in(0.0, 10.0),
                             [](auto& c) -> auto& { return c.keep_clear.horizon; },
                             "how far ahead people are walked on at their velocity for keep_clear_margin"));
  fields.push_back(F::number("keep_clear_trust", "", in(0.0, 1.0), [](auto& c) -> auto& { return c.keep_clear.trust; },
                             "people the belief takes for PORCA with more than this are trusted to make way and do "
                             "not occupy a narrow stretch (1: nobody is)"));
  // Telling who yields from who does not rests on slow steps aside (docs/PLANNERS.md): the
  // belief's spread shrinks for slow motion as the POMDP's position noise does (to a fifth).
  PomdpConfig defaults = pomdp_defaults(default_model);
  defaults.belief.sigma_floor = 0.2;
  // Keep-speed charges a rollout that ends braking beside standing people that slow speed to the
  // goal, and the exact planner freezes there (docs/SENSITIVITY.md, cell leaf_resume).
  defaults.pomdp.leaf = DrivingPomdpParams::LeafValue::kResume;
  // A step aside must change the observation for the tree to value coming closer to see who
  // yields: cells of a pedestrian's radius rather than 1 m (docs/PLANNERS.md).
  defaults.pomdp.observation_cell = 0.25;
  // A vehicle that stops beside a wall with less than a walker's width to spare closes the
  // passage, and people pushed by forces wedge into it for good (docs/PLANNERS.md, Keep clear).
  defaults.keep_clear.on = true;
  return core::FieldTable<PomdpConfig>(defaults, std::move(fields));
}

/// A wall-clock search needs a positive budget.
void check_budget(const PomdpConfig& c, const std::string& planner) {
  if (c.despot.max_trials == 0 && c.despot.time_per_move <= 0.0) {
    throw InputError("--param " + planner + ".time_per_move: must be > 0 when " + planner + ".trials=0");
  }
}

PlannerSpec pomdp_spec(const std::string& name, std::string summary) {
  return make_planner_spec<PomdpConfig>(
      name, std::move(summary), pomdp_fields(name),
      [name](const PomdpConfig& c, const ScenarioContext& context) {
        // The model inside the POMDP takes the scenario's values for it (crowd.params).
        const auto& sc = context.scenario();
        return std::make_unique<PomdpPlanner>(name, context.shared_scenario(),
                                              sim::make_model(c.motion_model, sc.crowd.params, sc.file, "/crowd/params"),
                                              c.despot, c.pomdp, c.belief);
      },
      check_budget);
}

}  // namespace

const core::FieldTable<PomdpConfig>& pomdp_fields(const std::string& planner) {
  static const core::FieldTable<PomdpConfig> porca = make_pomdp_fields("porca");
  static const core::FieldTable<PomdpConfig> pref_vel = make_pomdp_fields("pref-vel");
  static const core::FieldTable<PomdpConfig> adaptive = make_pomdp_fields("porca", true);
  if (planner == "pomdp-adaptive") return adaptive;
  return planner == "pomdp-porca" ? porca : pref_vel;
}

const PlannerSpec& pomdp_adaptive_spec() {
  static const PlannerSpec spec = make_planner_spec<PomdpConfig>(
      "pomdp-adaptive", "DESPOT on a POMDP whose belief tracks each person's behaviour (PORCA, social force, oblivious, "
                        "vehicle-blind) as well as intention",
      pomdp_fields("pomdp-adaptive"),
      [](const PomdpConfig& c, const ScenarioContext& context) {
        BehaviourSet set = make_behaviours(c.behaviours, context.scenario());
        return std::make_unique<PomdpPlanner>("pomdp-adaptive", context.shared_scenario(), std::move(set.models),
                                              set.priors, c.despot, c.pomdp, c.belief, c.safety_brake,
                                              c.keep_clear);
      },
      [](const PomdpConfig& c, const std::string& planner) {
        check_budget(c, planner);
        const auto& b = c.behaviours;
        if (!(b.porca > 0.0 || b.social_force > 0.0 || b.oblivious > 0.0 || b.vehicle_blind > 0.0)) {
          throw InputError("--param " + planner + ".prior_porca, prior_social_force, prior_oblivious, "
                           "prior_vehicle_blind: all are 0 (allowed: [0, 1] each, at least one > 0)");
        }
      });
  return spec;
}

const PlannerSpec& pomdp_pref_vel_spec() {
  static const PlannerSpec spec =
      pomdp_spec("pomdp-pref-vel", "DESPOT on the intention POMDP with Pref-Vel pedestrians inside (intentions only)");
  return spec;
}

const PlannerSpec& pomdp_porca_spec() {
  static const PlannerSpec spec =
      pomdp_spec("pomdp-porca", "DESPOT on the intention POMDP with PORCA pedestrians inside (the paper's planner)");
  return spec;
}

namespace {
std::vector<std::unique_ptr<models::MotionModel>> one(std::unique_ptr<models::MotionModel> model) {
  std::vector<std::unique_ptr<models::MotionModel>> v;
  v.push_back(std::move(model));
  return v;
}
/// The statistic of the mean belief in a behaviour (a literal, as PlannerStat needs).
const char* behaviour_stat(const models::MotionModel* m) {
  if (m == nullptr) return "p_oblivious";
  if (m->name() == "porca") return "p_porca";
  if (m->name() == "social-force") return "p_social_force";
  if (m->name() == "vehicle-blind") return "p_vehicle_blind";
  return "p_other";
}
}  // namespace

PomdpPlanner::PomdpPlanner(std::string name, sim::ScenarioPtr scenario,
                           std::unique_ptr<models::MotionModel> model, const DespotParams& despot,
                           const DrivingPomdpParams& pomdp, const BeliefParams& belief)
    : name_(std::move(name)), scenario_(scenario), models_(one(std::move(model))),
      despot_params_(despot), pomdp_params_(pomdp), belief_(*scenario, *models_[0], belief),
      keep_clear_(*scenario, {}) {}

PomdpPlanner::PomdpPlanner(std::string name, sim::ScenarioPtr scenario,
                           std::vector<std::unique_ptr<models::MotionModel>> models, const std::vector<double>& priors,
                           const DespotParams& despot, const DrivingPomdpParams& pomdp, const BeliefParams& belief,
                           bool safety_brake, const KeepClearParams& keep_clear)
    : name_(std::move(name)), scenario_(scenario), models_(std::move(models)),
      despot_params_(despot), pomdp_params_(pomdp), belief_(*scenario, belief_behaviours(models_, priors), belief),
      safety_brake_(safety_brake), keep_clear_(*scenario, keep_clear) {
  for (const auto& m : models_) behaviours_.push_back(m.get());
}

sim::Command PomdpPlanner::decide(const sim::Observation& obs, Rng& rng) {
  belief_.update(obs);
  // The n nearest pedestrians within range (ties by id, so the choice is deterministic).
  std::vector<std::pair<double, std::size_t>> near;
  for (std::size_t i = 0; i < obs.pedestrians.size(); ++i) {
    const double d = (obs.pedestrians[i].position - obs.vehicle.position).norm();
    if (d <= pomdp_params_.range) near.emplace_back(d, i);
  }
  std::sort(near.begin(), near.end());
  if (near.size() > static_cast<std::size_t>(pomdp_params_.max_pedestrians)) {
    near.resize(static_cast<std::size_t>(pomdp_params_.max_pedestrians));
  }
  std::vector<std::vector<double>> dist;
  nearest_ids_.clear();
  for (const auto& [d, i] : near) {
    dist.push_back(belief_.joint(obs.pedestrians[i].id));
    nearest_ids_.push_back(obs.pedestrians[i].id);
  }

  // K scenarios from the factored belief.
  particles_.resize(static_cast<std::size_t>(despot_params_.scenarios));
  for (auto& s : particles_) {
    s.arc = obs.path_arc;
    s.speed = obs.speed;
    s.step = 0;
    s.pedestrians.resize(near.size());
    for (std::size_t j = 0; j < near.size(); ++j) {
      const auto& o = obs.pedestrians[near[j].second];
      auto& p = s.pedestrians[j];
      p.position = o.position;
      p.velocity = o.velocity;
      p.radius = o.radius;
      p.patience = 1.0;
      double u = rng.uniform();
      int k = 0;
      const auto& pr = dist[j];
      while (k + 1 < static_cast<int>(pr.size()) && u >= pr[static_cast<std::size_t>(k)]) {
        u -= pr[static_cast<std::size_t>(k)];
        ++k;
      }
      // Entry k of the joint is behaviour k / intentions and intention k % intentions.
      p.intention = k % belief_.intentions();
      p.behaviour = k / belief_.intentions();
    }
  }
  const DrivingPomdp pomdp = behaviours_.empty()
                                 ? DrivingPomdp(*scenario_, *models_[0], *obs.path, pomdp_params_, obs.vehicles)
                                 : DrivingPomdp(*scenario_, behaviours_, *obs.path, pomdp_params_, obs.vehicles);
  if (despot_) {
    despot_->set_model(pomdp);
  } else {
    despot_.emplace(pomdp, despot_params_);
  }
  DespotStats ds;
  int a = despot_->search(particles_, rng.next(), &ds);
  safety_override_ = false;
  if (safety_brake_ && a != 2) {
    const std::uint64_t stream = rng.next();
    const int hits = collisions_within_a_period(pomdp, a, stream);
    if (hits > 0 && collisions_within_a_period(pomdp, 2, stream) < hits) {
      a = 2;
      safety_override_ = true;
    }
  }
  keep_clear_hold_ = keep_clear_.holds(obs, a, [&](std::size_t i) { return trusted_to_make_way(obs.pedestrians[i].id); });
  if (keep_clear_hold_) a = 2;
  root_actions_ = despot_->root_actions();
  stats_.values = {{"trials", static_cast<double>(ds.trials)},
                   {"nodes", static_cast<double>(ds.nodes)},
                   {"expansion_steps", static_cast<double>(ds.particle_steps)},
                   {"rollout_steps", static_cast<double>(ds.rollout_steps)},
                   {"depth", static_cast<double>(ds.max_depth)},
                   {"lower", ds.lower},
                   {"upper", ds.upper}};
  if (safety_brake_) stats_.values.push_back({"safety_overrides", safety_override_ ? 1.0 : 0.0});
  if (keep_clear_.on()) stats_.values.push_back({"keep_clear_holds", keep_clear_hold_ ? 1.0 : 0.0});
  if (!behaviours_.empty()) {
    // How much of the crowd near the vehicle the belief takes for each behaviour (mean marginal).
    std::vector<double> mean(behaviours_.size(), 0.0);
    for (const int id : nearest_ids_) {
      const auto b = belief_.behaviours(id);
      for (std::size_t k = 0; k < b.size(); ++k) mean[k] += b[k] / static_cast<double>(nearest_ids_.size());
    }
    for (std::size_t k = 0; k < mean.size(); ++k) {
      stats_.values.push_back({behaviour_stat(behaviours_[k]), mean[k]});
    }
  }
  stats_.timeout = ds.memory_bound_reached;
  sim::Command c;
  c.action = speed_action(a);
  return c;
}

bool PomdpPlanner::trusted_to_make_way(int id) const {
  for (std::size_t k = 0; k < behaviours_.size(); ++k) {
    if (behaviours_[k] != nullptr && behaviours_[k]->name() == "porca") {
      return belief_.behaviours(id)[k] > keep_clear_.params().trust;
    }
  }
  return false;  // no yielding behaviour in the belief: nobody is trusted
}

int PomdpPlanner::collisions_within_a_period(const DrivingPomdp& pomdp, int action, std::uint64_t stream) const {
  DrivingPomdp::Scratch scratch;
  int hits = 0;
  for (std::size_t k = 0; k < particles_.size(); ++k) {
    DrivingPomdp::State s = particles_[k];
    const StepOutcome out = pomdp.step(s, derive_seed(stream, k), action, scratch);
    hits += out.terminal && out.reward < 0.0;  // a collision (the goal's reward is 0)
  }
  return hits;
}

nlohmann::json PomdpPlanner::decision_info() const {
  nlohmann::json info;
  if (safety_override_) info["safety_override"] = true;
  if (keep_clear_hold_) info["keep_clear_hold"] = true;
  info["bounds"] = nlohmann::json::array();
  for (const auto& b : root_actions_) info["bounds"].push_back({b.action, b.lower, b.upper});
  info["beliefs"] = nlohmann::json::array();
  for (std::size_t k = 0; k < nearest_ids_.size() && k < kTracedBeliefs; ++k) {
    info["beliefs"].push_back({nearest_ids_[k], belief_.distribution(nearest_ids_[k])});
  }
  if (!behaviours_.empty()) {
    info["behaviours"] = nlohmann::json::array();
    for (std::size_t k = 0; k < nearest_ids_.size() && k < kTracedBeliefs; ++k) {
      info["behaviours"].push_back({nearest_ids_[k], belief_.behaviours(nearest_ids_[k])});
    }
  }
  return info;
}

}  // namespace porca::planners
