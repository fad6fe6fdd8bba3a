// DESPOT: Determinized Sparse Partially Observable Tree (Somani, Ye, Hsu, Lee, NIPS 2013; Ye,
// Somani, Hsu, Lee, JAIR 2017), an anytime online POMDP solver. docs/PLANNERS.md.
//
// K scenarios: K particles sampled from the belief, each with its own random stream indexed by
// depth (stream(k, d) = derive_seed(search seed, k, d)), so that the model's step is a
// deterministic function of (state, stream value, action). The tree alternates belief nodes
// (the particles that reach them) and action nodes whose children are keyed by observation.
// Values are RWDU values (the papers' eq. 3): sum over a node's particles of weight x
// discount^depth x return, less lambda per belief node in the policy.
//
//  - Lower bound l0(b): the default policy rolled out from each particle for up to
//    `rollout_depth` steps (then the model's leaf value). Upper bound u0(b): the model's
//    optimistic value of each particle.
//  - Trial: from the root, take the action with the largest upper bound, then the child with the
//    largest weighted excess uncertainty WEU(b') = (u(b') - l(b')) - xi * w(b') * (u(root) -
//    l(root)); stop at depth D or when WEU <= 0; expand leaves on the way; back up.
//  - Backups are monotone: a lower bound never falls, an upper bound never rises.
//  - Blockers (the regularisation's pruning): a belief node whose upper bound exceeds its
//    default-policy value by no more than lambda cannot gain from a subtree that costs lambda per
//    node: it is closed (u = l = l0) and never expanded again.
//  - The root action is the one with the largest lower bound.
//
// A Model provides: `State` (copyable), `Scratch` (per-thread memory), num_actions(), discount(),
// step(State&, uint64_t random, int action, Scratch&) -> StepOutcome, upper_bound(const State&),
// leaf_value(const State&) (value after a truncated rollout), default_action(const State&).
// Optionally step_actions(const State&, uint64_t random, State* next, StepOutcome* out, Scratch&)
// fills next[a], out[a] for every action at once, exactly as step() would: expansions use it to
// share the work that does not depend on the action. Optionally rollout_step(State&, uint64_t,
// int, Scratch&): the simulation rollouts use for the lower bound (a cheaper one), step() else.
// Optionally step_actions_after(const State&, uint64_t random, const State& after, int action,
// State* next, StepOutcome* out, Scratch&) with rollouts_move_as_steps() const: step_actions()
// told `after`, the state that step(s, random, action) gives, which a particle's rollout already
// simulated (same state, same stream value): a model takes from it what does not depend on the
// action instead of simulating it again; it must equal step_actions().
// Optionally reset_scratch(Scratch&) const: makes a used scratch act as a fresh one (each search
// calls it instead of constructing its scratch anew).
//
// All search state lives in a Despot object (one per search, or reused): no globals, no statics.
// threads > 1 steps the particles of an expansion and runs their rollouts in parallel (OpenMP);
// results are combined in particle order, so a trial-budgeted search gives the same tree and
// action at any thread count.
#pragma once

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <concepts>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <unordered_map>
#include <vector>

#include "core/rng.h"

namespace porca::planners {

struct StepOutcome {
  double reward = 0.0;
  std::uint64_t observation = 0;
  bool terminal = false;
};

/// A search's budget and shape. These defaults are generic (RockSample uses them); the driving
/// planners' own are their parameter table's (planners/pomdp/pomdp_planner.cpp).
struct DespotParams {
  int scenarios = 500;             ///< K, >= 1: particles (scenarios) per search.
  int max_depth = 90;              ///< D, >= 1: tree depth limit.
  double xi = 0.95;                ///< (0, 1]: target gap fraction for WEU.
  double lambda = 0.0;             ///< >= 0: regularisation per belief node.
  long long max_trials = 0;        ///< > 0: a fixed number of trials (deterministic).
  double time_per_move = 1.0;      ///< s: the wall-clock budget when max_trials == 0.
  int rollout_depth = 90;          ///< Steps of a default-policy rollout, >= 0.
  int threads = 1;                 ///< OpenMP threads inside one search.
  /// Keep every particle's rollout so that a child reached by the same first action continues
  /// it instead of simulating it again (same values to the last bit). Costs a state and
  /// rollout_depth rewards of memory per particle: it pays when a model step costs much more
  /// than copying a state (the driving POMDP), not for RockSample.
  bool continue_rollouts = false;
  /// With continue_rollouts, and a model with step_actions_after() whose rollouts move as its
  /// steps: each rollout keeps its states, and expanding a particle starts from its rollout's
  /// first step instead of simulating it again (same values to the last bit). The kept states
  /// cost copying one per rollout step; false keeps only the last.
  bool expand_from_rollouts = true;
  /// With threads > 1, loops over fewer particles than this stay on one thread (an expansion's
  /// step of its node's particles; its rollouts, counted over all its new nodes). Forking costs a
  /// few microseconds: a model whose steps cost nanoseconds (RockSample) needs many particles to
  /// pay for it, the driving POMDP's rollouts (tens of microseconds each) only two.
  int parallel_min_particles = 8;
  /// MiB, > 0: the search's own memory bound. Once its tree and particles (estimated: the nodes,
  /// and each particle's state with what Model::state_bytes says it holds beyond sizeof) would
  /// pass it, no further trial starts and the search answers from the tree it has
  /// (DespotStats::memory_bound_reached). Large enough never to bind at the budgets the
  /// planners ship with; it keeps `trials=1e7` from exhausting the machine.
  double memory_mb = 4096.0;
};

struct DespotStats {
  long long trials = 0;
  long long nodes = 0;  ///< Belief nodes in the tree.
  long long particle_steps = 0;  ///< Particle-actions stepped in expansions (a step per action).
  long long rollout_steps = 0;   ///< Model steps simulated in rollouts.
  /// Particles whose expansion started from their rollout's first step (expand_from_rollouts).
  long long expansions_from_rollouts = 0;
  int max_depth = 0;
  double lower = 0.0;   ///< Root bounds (values per unit weight).
  double upper = 0.0;
  double ms = 0.0;
  int action = -1;
  bool memory_bound_reached = false;  ///< The search stopped at DespotParams::memory_mb.
};

/// What DESPOT needs of a POMDP (the contract described at the top of this file). A model that
/// lacks a member fails here, with the member's name, not deep inside the search.
template <class M>
concept DespotModel = std::copyable<typename M::State> && std::default_initializable<typename M::Scratch> &&
                      requires(const M m, typename M::State& s, const typename M::State& cs, std::uint64_t random,
                               int action, typename M::Scratch& scratch) {
                        { m.num_actions() } -> std::convertible_to<int>;
                        { m.discount() } -> std::convertible_to<double>;
                        { m.step(s, random, action, scratch) } -> std::same_as<StepOutcome>;
                        { m.upper_bound(cs) } -> std::convertible_to<double>;
                        { m.leaf_value(cs) } -> std::convertible_to<double>;
                        { m.default_action(cs) } -> std::convertible_to<int>;
                      };

template <DespotModel Model>
class Despot {
 public:
  using State = typename Model::State;
  using Scratch = typename Model::Scratch;

  Despot(const Model& model, const DespotParams& params) : model_(&model), params_(params) {}

  /// Points the next searches at another model of the same type (a new decision's, with its own
  /// path and vehicles). The object's memory stays: particle slots (their states' buffers), the
  /// kept rollouts and the expansion buffers are reused, not allocated again for every decision.
  void set_model(const Model& model) { model_ = &model; }

  /// Chooses an action for the belief represented by `particles` (equal weights).
  int search(const std::vector<State>& particles, std::uint64_t seed, DespotStats* stats = nullptr) {
    const auto t0 = std::chrono::steady_clock::now();
    seed_ = seed;
    reset(particles);
    long long trials = 0;
    const double budget = params_.time_per_move;
    bool memory_bound = false;
    while (true) {
      if (params_.max_trials > 0 && trials >= params_.max_trials) break;
      if (memory_bytes() > params_.memory_mb * 1048576.0) {
        memory_bound = true;
        break;
      }
      if (params_.max_trials <= 0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >= budget) {
        break;
      }
      const VNode& root = vnodes_[0];
      if (root.upper - root.lower <= 1e-9 * (1.0 + std::fabs(root.lower))) break;
      trial();
      ++trials;
    }
    int best = -1;
    double best_lower = -std::numeric_limits<double>::infinity();
    for (const int q : vnodes_[0].children) {
      if (qnodes_[static_cast<std::size_t>(q)].lower > best_lower) {
        best_lower = qnodes_[static_cast<std::size_t>(q)].lower;
        best = qnodes_[static_cast<std::size_t>(q)].action;
      }
    }
    if (best < 0) {  // an empty tree (a zero budget): the default policy
      best = model_->default_action(states_[static_cast<std::size_t>(vnodes_[0].particles[0])]);
    }
    if (stats) {
      stats->trials = trials;
      stats->nodes = static_cast<long long>(vnodes_.size());
      stats->particle_steps = particle_steps_;
      stats->rollout_steps = rollout_steps_;
      stats->expansions_from_rollouts = expansions_from_rollouts_;
      stats->max_depth = max_depth_seen_;
      stats->lower = vnodes_[0].lower / vnodes_[0].weight;
      stats->upper = vnodes_[0].upper / vnodes_[0].weight;
      stats->action = best;
      stats->memory_bound_reached = memory_bound;
      stats->ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }
    return best;
  }

  /// The root's actions after the last search: bounds per unit weight (what the choice was made on).
  struct ActionBounds {
    int action;
    double lower, upper;
  };
  std::vector<ActionBounds> root_actions() const {
    std::vector<ActionBounds> out;
    if (vnodes_.empty()) return out;
    const double w = vnodes_[0].weight;
    for (const int q : vnodes_[0].children) {
      const QNode& n = qnodes_[static_cast<std::size_t>(q)];
      out.push_back({n.action, n.lower / w, n.upper / w});
    }
    return out;
  }

  /// For tests: every belief node's bounds, checked after the search.
  bool bounds_ordered(double tolerance) const {
    for (const auto& v : vnodes_) {
      if (v.lower > v.upper + tolerance) return false;
    }
    for (const auto& q : qnodes_) {
      if (q.lower > q.upper + tolerance) return false;
    }
    return true;
  }
  /// For tests: called after every backup with (lower, upper) of every node on the path.
  std::function<void(double, double)> on_backup;

 private:
  struct VNode {
    std::vector<int> particles;  ///< Indices into states_.
    double weight = 0.0;
    int depth = 0;
    int parent = -1;             ///< QNode index.
    std::vector<int> children;   ///< QNode indices, one per action, once expanded.
    double lower = 0.0, upper = 0.0, default_lower = 0.0;
    bool terminal = false;       ///< All particles terminal, or closed as a blocker.
  };
  struct QNode {
    int action = 0;
    int parent = 0;
    double reward = 0.0;  ///< rho(b, a): sum of weight x gamma^depth x reward, less lambda.
    std::vector<int> children;  ///< VNode indices.
    double lower = 0.0, upper = 0.0;
  };

  /// The tree's and the particles' memory, estimated (the bound of DespotParams::memory_mb). A
  /// model whose states hold memory of their own says how much (state_bytes); it is read off the
  /// root's first particle.
  double memory_bytes() const {
    double state = sizeof(State);
    if constexpr (requires(const Model m, const State& s) { { m.state_bytes(s) } -> std::convertible_to<double>; }) {
      if (!vnodes_.empty() && !vnodes_[0].particles.empty()) {
        state += model_->state_bytes(states_[static_cast<std::size_t>(vnodes_[0].particles[0])]);
      }
    }
    const double kept_rollout =
        params_.continue_rollouts
            ? state * (keeps_paths() ? 1.0 + params_.rollout_depth : 1.0) + params_.rollout_depth * sizeof(double)
            : 0.0;
    return static_cast<double>(vnodes_.size()) * (sizeof(VNode) + 4.0 * sizeof(int)) +
           static_cast<double>(qnodes_.size()) * (sizeof(QNode) + 2.0 * sizeof(int)) +
           static_cast<double>(particles_used_) * (state + kept_rollout + sizeof(int));
  }

  std::uint64_t stream(int particle_scenario, int depth) const {
    return derive_seed(derive_seed(seed_, static_cast<std::uint64_t>(particle_scenario)),
                       static_cast<std::uint64_t>(depth));
  }

  Scratch& scratch(int thread) { return scratch_[static_cast<std::size_t>(thread)]; }

  void reset(const std::vector<State>& particles) {
    const int threads = std::max(1, params_.threads);
    // Fresh per search: a model's scratch may carry state from step to step (a neighbour
    // index's order), and a search must not depend on the one before it. A model with
    // reset_scratch() makes a scratch act as a fresh one itself, keeping what cannot carry state
    // (the driving POMDP's table of pure values, whose memory is worth keeping).
    if constexpr (requires(Scratch& sc) { model_->reset_scratch(sc); }) {
      scratch_.resize(static_cast<std::size_t>(threads));
      for (Scratch& sc : scratch_) model_->reset_scratch(sc);
    } else {
      scratch_.assign(static_cast<std::size_t>(threads), Scratch{});
    }
    rollout_steps_counted_.assign(static_cast<std::size_t>(threads), 0);
    vnodes_.clear();
    qnodes_.clear();
    particles_used_ = 0;  // states_ and rollouts_ keep their slots (and their memory)
    particle_steps_ = rollout_steps_ = expansions_from_rollouts_ = 0;
    discount_pow_.resize(static_cast<std::size_t>(params_.max_depth) + 2);
    for (std::size_t d = 0; d < discount_pow_.size(); ++d) {
      discount_pow_[d] = std::pow(model_->discount(), static_cast<double>(d));
    }
    scenario_of_.clear();
    weight_of_.clear();
    reuse_from_.clear();
    max_depth_seen_ = 0;
    const double w = 1.0 / static_cast<double>(particles.size());
    VNode root;
    for (std::size_t i = 0; i < particles.size(); ++i) {
      State copy = particles[i];
      new_particle(copy, static_cast<int>(i), w, -1);
      root.particles.push_back(static_cast<int>(i));
    }
    root.weight = 1.0;
    vnodes_.push_back(std::move(root));
    init_bounds(0, 1);
  }

  /// l0 and u0 of the new belief nodes [first, last) (an expansion's are consecutive) from their
  /// particles. One loop over every particle of every node, so that threads share an expansion's
  /// rollouts: below the root most new nodes hold a single particle, and a loop per node would
  /// never fork. Each node's sums are then formed in its particle order, so the bounds do not
  /// depend on the thread count or the schedule.
  void init_bounds(int first, int last) {
    bound_jobs_.clear();
    for (int v = first; v < last; ++v) {
      const VNode& node = vnodes_[static_cast<std::size_t>(v)];
      if (node.terminal) continue;  // nothing follows a terminal step
      for (const int p : node.particles) bound_jobs_.push_back({v, p, 0.0, 0.0});
    }
    const auto bound = [this](BoundJob& job, int thread) {
      const VNode& node = vnodes_[static_cast<std::size_t>(job.node)];
      const int remaining = std::max(0, std::min(params_.rollout_depth, params_.max_depth - node.depth));
      const double value = rollout(job.particle, node.depth, remaining, thread);
      const double w = weight_of_[static_cast<std::size_t>(job.particle)] * discount_to(node.depth);
      job.lower = w * value;
      job.upper = w * model_->upper_bound(states_[static_cast<std::size_t>(job.particle)]);
    };
    const std::size_t n = bound_jobs_.size();
    // Run in scenario order: an expansion's children hold one particle of each scenario per
    // action, and those siblings' rollouts replay the same streams from the same state but for
    // the vehicle, one after the other (a model may keep what they share: the driving POMDP's
    // crowd memo). Each job's result depends on its particle alone, so any order gives the same
    // bounds; they are summed in node order below.
    job_order_.resize(n);
    for (std::size_t j = 0; j < n; ++j) job_order_[j] = j;
    std::stable_sort(job_order_.begin(), job_order_.end(), [this](std::size_t a, std::size_t b) {
      return scenario_of_[static_cast<std::size_t>(bound_jobs_[a].particle)] <
             scenario_of_[static_cast<std::size_t>(bound_jobs_[b].particle)];
    });
    if (parallel(n)) {
      // Dynamic: the jobs differ in cost (a continued rollout simulates one step, a fresh one up
      // to rollout_depth), and with a handful of them a static split leaves one thread idle.
#pragma omp parallel for num_threads(params_.threads) schedule(dynamic, 1)
      for (std::size_t j = 0; j < n; ++j) bound(bound_jobs_[job_order_[j]], omp_get_thread_num());
    } else {  // without OpenMP's loop: its per-iteration cost shows in cheap models (RockSample)
      // Thread 0 of this search, named explicitly: outside a region of its own,
      // omp_get_thread_num() is the caller's (a bench running trials in parallel).
      for (std::size_t j = 0; j < n; ++j) bound(bound_jobs_[job_order_[j]], 0);
    }
    for (auto& c : rollout_steps_counted_) {
      rollout_steps_ += c;
      c = 0;
    }
    std::size_t j = 0;
    for (int v = first; v < last; ++v) {
      VNode& node = vnodes_[static_cast<std::size_t>(v)];
      if (node.terminal) {
        node.default_lower = node.lower = node.upper = 0.0;
        continue;
      }
      double lower = 0.0, upper = 0.0;
      for (std::size_t i = 0; i < node.particles.size(); ++i, ++j) {
        lower += bound_jobs_[j].lower;
        upper += bound_jobs_[j].upper;
      }
      node.default_lower = lower;
      node.lower = lower;
      node.upper = node.depth >= params_.max_depth ? lower : std::max(upper, lower);
    }
  }

  /// The default policy's discounted return from particle p (at `depth`) over `remaining` steps,
  /// plus the leaf value if it did not end. A particle that reached its node by its parent's
  /// default action starts where its parent's rollout was after one step (same state, same
  /// streams: step k of its rollout is step k + 1 of the parent's), so only the steps beyond the
  /// parent's are simulated; the sum is then formed in the same order as a fresh rollout's, so
  /// the value is the same to the last bit.
  double rollout(int p, int depth, int remaining, int thread) {
    if (!params_.continue_rollouts) return fresh_rollout(p, depth, remaining, thread);
    Scratch& sc = scratch(thread);
    Rollout& r = rollouts_[static_cast<std::size_t>(p)];
    const State& start = states_[static_cast<std::size_t>(p)];
    r.first_action = model_->default_action(start);
    r.rewards.clear();
    r.terminal = false;
    r.end = 0;
    const bool keep = keeps_paths();
    const int from = reuse_from_[static_cast<std::size_t>(p)];
    // The parent's expansion (which read its first step) is done, and only this particle
    // continues it: its states are handed on, not copied.
    Rollout* parent = from >= 0 ? &rollouts_[static_cast<std::size_t>(from)] : nullptr;
    if (parent && static_cast<int>(parent->rewards.size()) - 1 <= remaining &&
        (!parent->terminal || parent->rewards.size() >= 2)) {
      r.rewards.assign(parent->rewards.begin() + 1, parent->rewards.end());
      r.terminal = parent->terminal;
      if (keep) {
        // Its first state is done with: rotated to the back, where its memory is reused.
        std::swap(r.path, parent->path);
        std::rotate(r.path.begin(), r.path.begin() + 1, r.path.begin() + static_cast<std::ptrdiff_t>(parent->end));
        r.end = parent->end - 1;
        parent->end = 0;
      } else {
        r.last = parent->last;
      }
    } else if (!keep) {
      r.last = start;
    }
    // The state the rollout has reached.
    const auto current = [&]() -> const State& { return !keep ? r.last : r.end > 0 ? r.path[r.end - 1] : start; };
    const std::size_t reused = r.rewards.size();
    for (int t = static_cast<int>(reused); t < remaining && !r.terminal; ++t) {
      State* s = &r.last;
      if (keep) {  // the next state begins as a copy of the one before
        if (r.path.size() == r.end) r.path.emplace_back();
        r.path[r.end] = current();
        s = &r.path[r.end++];
      }
      const int a = model_->default_action(*s);
      const StepOutcome o = rollout_step(*s, stream(scenario_of_[static_cast<std::size_t>(p)], depth + t), a, sc);
      r.rewards.push_back(o.reward);
      r.terminal = o.terminal;
    }
    rollout_steps_counted_[static_cast<std::size_t>(thread)] += static_cast<long long>(r.rewards.size() - reused);
    double value = 0.0, discount = 1.0;
    for (const double reward : r.rewards) {
      value += discount * reward;
      discount *= model_->discount();
    }
    if (!r.terminal) value += discount * model_->leaf_value(current());
    return value;
  }

  /// Fork threads for a loop over n particles? Only when there are enough to pay for the fork
  /// and join (which costs more than a few PORCA steps, and far more than RockSample steps).
  bool parallel(std::size_t n) const {
    return params_.threads > 1 && n >= static_cast<std::size_t>(std::max(2, params_.parallel_min_particles));
  }

  /// gamma^depth (std::pow's value, from a table).
  double discount_to(int depth) const {
    const auto d = static_cast<std::size_t>(depth);
    return d < discount_pow_.size() ? discount_pow_[d] : std::pow(model_->discount(), depth);
  }

  /// One step of a rollout: the model's rollout_step() when it has one (a cheaper simulation for
  /// the lower bound only), else its step().
  StepOutcome rollout_step(State& s, std::uint64_t u, int a, Scratch& sc) const {
    if constexpr (requires { model_->rollout_step(s, u, a, sc); }) {
      return model_->rollout_step(s, u, a, sc);
    } else {
      return model_->step(s, u, a, sc);
    }
  }

  /// rollout() without keeping anything: the plain DESPOT rollout.
  double fresh_rollout(int p, int depth, int remaining, int thread) {
    Scratch& sc = scratch(thread);
    State s = states_[static_cast<std::size_t>(p)];
    double value = 0.0, discount = 1.0;
    bool terminal = false;
    int t = 0;
    for (; t < remaining && !terminal; ++t) {
      const int a = model_->default_action(s);
      const StepOutcome o = rollout_step(s, stream(scenario_of_[static_cast<std::size_t>(p)], depth + t), a, sc);
      value += discount * o.reward;
      discount *= model_->discount();
      terminal = o.terminal;
    }
    rollout_steps_counted_[static_cast<std::size_t>(thread)] += t;
    if (!terminal) value += discount * model_->leaf_value(s);
    return value;
  }

  /// A new particle slot holding `state` (swapped in: `state` gets the slot's old memory back).
  int new_particle(State& state, int scenario, double weight, int reuse_from) {
    const std::size_t k = particles_used_++;
    if (k == states_.size()) states_.emplace_back();
    if (params_.continue_rollouts && k == rollouts_.size()) rollouts_.emplace_back();
    std::swap(states_[k], state);
    scenario_of_.push_back(scenario);
    weight_of_.push_back(weight);
    reuse_from_.push_back(reuse_from);
    return static_cast<int>(k);
  }

  /// Steps every particle of node v under every action: next_states_ / outcomes_[i * A + a].
  void step_all(const std::vector<int>& parts, int depth) {
    const std::size_t n = parts.size();
    const auto actions = static_cast<std::size_t>(model_->num_actions());
    next_states_.resize(n * actions);
    outcomes_.resize(n * actions);
    particle_steps_ += static_cast<long long>(n * actions);
    // Particles whose step their rollout already took cost a copy: not worth a fork.
    std::size_t to_simulate = n;
    if (keeps_paths()) {
      for (const int p : parts) to_simulate -= first_rollout_step(p) != nullptr;
      expansions_from_rollouts_ += static_cast<long long>(n - to_simulate);
    }
#pragma omp parallel for num_threads(std::max(1, params_.threads)) schedule(static) if (parallel(to_simulate))
    for (std::size_t i = 0; i < n; ++i) {
      const int p = parts[i];
      const State& from = states_[static_cast<std::size_t>(p)];
      const std::uint64_t u = stream(scenario_of_[static_cast<std::size_t>(p)], depth);
      Scratch& sc = scratch(omp_get_thread_num());
      if (const State* after = first_rollout_step(p)) {
        // The particle's rollout took the default action's step from here with this stream.
        step_actions_after(from, u, *after, rollouts_[static_cast<std::size_t>(p)].first_action,
                           &next_states_[i * actions], &outcomes_[i * actions], sc);
      } else if constexpr (requires { model_->step_actions(from, u, &next_states_[0], &outcomes_[0], sc); }) {
        // The model steps all actions at once (sharing what does not depend on the action);
        // it must equal one step() per action.
        model_->step_actions(from, u, &next_states_[i * actions], &outcomes_[i * actions], sc);
      } else {
        for (std::size_t a = 0; a < actions; ++a) {
          next_states_[i * actions + a] = from;
          outcomes_[i * actions + a] = model_->step(next_states_[i * actions + a], u, static_cast<int>(a), sc);
        }
      }
    }
  }

  /// Rollouts keep their states for the expansions (DespotParams::expand_from_rollouts)?
  bool keeps_paths() const {
    if constexpr (requires(const State& s, std::uint64_t u, State* next, StepOutcome* out, Scratch& sc) {
                    model_->step_actions_after(s, u, s, 0, next, out, sc);
                    { model_->rollouts_move_as_steps() } -> std::convertible_to<bool>;
                  }) {
      return params_.continue_rollouts && params_.expand_from_rollouts && model_->rollouts_move_as_steps();
    } else {
      return false;
    }
  }

  /// The state after the first step of particle p's rollout, if it is kept.
  const State* first_rollout_step(int p) const {
    if (!keeps_paths()) return nullptr;
    const Rollout& r = rollouts_[static_cast<std::size_t>(p)];
    return r.end > 0 ? &r.path[0] : nullptr;
  }

  void step_actions_after(const State& from, std::uint64_t u, const State& after, int action, State* next,
                          StepOutcome* out, Scratch& sc) const {
    if constexpr (requires { model_->step_actions_after(from, u, after, action, next, out, sc); }) {
      model_->step_actions_after(from, u, after, action, next, out, sc);
    }
  }

  void expand(int v) {
    const int depth = vnodes_[static_cast<std::size_t>(v)].depth;
    // A copy: vnodes_ grows below. The member keeps its memory from expansion to expansion.
    parts_.assign(vnodes_[static_cast<std::size_t>(v)].particles.begin(),
                  vnodes_[static_cast<std::size_t>(v)].particles.end());
    const std::vector<int>& parts = parts_;
    const double gd = discount_to(depth);
    const std::size_t n = parts.size();
    const int actions = model_->num_actions();
    step_all(parts, depth);
    const int first_new = static_cast<int>(vnodes_.size());  // the children are pushed from here on
    for (int a = 0; a < actions; ++a) {
      // Group this action's particles by observation, in particle order.
      QNode q;
      q.action = a;
      q.parent = v;
      const int qi = static_cast<int>(qnodes_.size());
      children_by_observation_.reset(n);
      std::vector<int> order;  // new VNodes in creation order
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = i * static_cast<std::size_t>(actions) + static_cast<std::size_t>(a);
        const int p = parts[i];
        const double w = weight_of_[static_cast<std::size_t>(p)];
        q.reward += w * gd * outcomes_[k].reward;
        const bool continues = params_.continue_rollouts &&
                               a == rollouts_[static_cast<std::size_t>(p)].first_action &&
                               !rollouts_[static_cast<std::size_t>(p)].rewards.empty();
        const int sp = new_particle(next_states_[k], scenario_of_[static_cast<std::size_t>(p)], w,
                                    continues ? p : -1);
        // Terminal particles go to their own child: nothing follows them.
        const std::uint64_t key = outcomes_[k].terminal ? ~static_cast<std::uint64_t>(i) : outcomes_[k].observation;
        int& child_index = children_by_observation_.find_or_add(key);
        if (child_index < 0) {
          VNode child;
          child.depth = depth + 1;
          child.parent = qi;
          child.terminal = outcomes_[k].terminal;
          child_index = static_cast<int>(vnodes_.size());
          vnodes_.push_back(std::move(child));
          order.push_back(child_index);
        }
        VNode& c = vnodes_[static_cast<std::size_t>(child_index)];
        c.particles.push_back(sp);
        c.weight += w;
      }
      q.reward -= params_.lambda;
      q.children = order;
      qnodes_.push_back(std::move(q));
      vnodes_[static_cast<std::size_t>(v)].children.push_back(qi);
    }
    // Bounds of the new nodes (their rollouts), once every action's particles are placed.
    init_bounds(first_new, static_cast<int>(vnodes_.size()));
    for (const int qi : vnodes_[static_cast<std::size_t>(v)].children) {
      double lower = qnodes_[static_cast<std::size_t>(qi)].reward, upper = lower;
      for (const int c : qnodes_[static_cast<std::size_t>(qi)].children) {
        lower += vnodes_[static_cast<std::size_t>(c)].lower;
        upper += vnodes_[static_cast<std::size_t>(c)].upper;
        max_depth_seen_ = std::max(max_depth_seen_, vnodes_[static_cast<std::size_t>(c)].depth);
      }
      qnodes_[static_cast<std::size_t>(qi)].lower = lower;
      qnodes_[static_cast<std::size_t>(qi)].upper = upper;
    }
  }

  double weu(int v) const {
    const VNode& b = vnodes_[static_cast<std::size_t>(v)];
    const VNode& root = vnodes_[0];
    return (b.upper - b.lower) - params_.xi * b.weight * (root.upper - root.lower);
  }

  void trial() {
    int v = 0;
    std::vector<int> path{0};
    while (true) {
      VNode& node = vnodes_[static_cast<std::size_t>(v)];
      if (node.terminal || node.depth >= params_.max_depth) break;
      if (node.children.empty()) expand(v);
      // The action with the largest upper bound.
      int best_q = -1;
      double best_u = -std::numeric_limits<double>::infinity();
      for (const int q : vnodes_[static_cast<std::size_t>(v)].children) {
        if (qnodes_[static_cast<std::size_t>(q)].upper > best_u) {
          best_u = qnodes_[static_cast<std::size_t>(q)].upper;
          best_q = q;
        }
      }
      int next = -1;
      double best_weu = 0.0;
      for (const int c : qnodes_[static_cast<std::size_t>(best_q)].children) {
        const double e = weu(c);
        if (e > best_weu) {
          best_weu = e;
          next = c;
        }
      }
      if (next < 0) break;
      v = next;
      path.push_back(v);
    }
    for (auto it = path.rbegin(); it != path.rend(); ++it) backup(*it);
  }

  void backup(int v) {
    VNode& node = vnodes_[static_cast<std::size_t>(v)];
    if (!node.children.empty()) {
      double lower = node.default_lower, upper = -std::numeric_limits<double>::infinity();
      for (const int qi : node.children) {
        QNode& q = qnodes_[static_cast<std::size_t>(qi)];
        double ql = q.reward, qu = q.reward;
        for (const int c : q.children) {
          ql += vnodes_[static_cast<std::size_t>(c)].lower;
          qu += vnodes_[static_cast<std::size_t>(c)].upper;
        }
        q.lower = std::max(q.lower, ql);
        q.upper = std::max(std::min(q.upper, qu), q.lower);
        lower = std::max(lower, q.lower);
        upper = std::max(upper, q.upper);
      }
      node.lower = std::max(node.lower, lower);
      node.upper = std::max(std::min(node.upper, upper), node.lower);
      // A blocker: its subtree cannot pay for the regularisation.
      if (params_.lambda > 0 && node.upper - node.default_lower <= params_.lambda && v != 0) {
        node.lower = node.upper = std::max(node.lower, node.default_lower);
        node.terminal = true;
      }
    }
    if (on_backup) on_backup(node.lower, node.upper);
  }

  const Model* model_;
  DespotParams params_;
  std::uint64_t seed_ = 0;
  std::vector<VNode> vnodes_;
  std::vector<QNode> qnodes_;
  std::vector<State> states_;  ///< The first particles_used_ are this search's.
  std::size_t particles_used_ = 0;
  std::vector<int> scenario_of_;
  std::vector<double> weight_of_;
  std::vector<Scratch> scratch_;
  std::vector<State> next_states_;
  std::vector<StepOutcome> outcomes_;
  /// init_bounds()'s work: one particle of one new node, and its weighted bounds.
  struct BoundJob {
    int node, particle;
    double lower, upper;
  };
  std::vector<BoundJob> bound_jobs_;
  std::vector<std::size_t> job_order_;  ///< init_bounds()'s order of running them.
  std::vector<double> discount_pow_;
  std::vector<int> parts_;  ///< expand()'s copy of the node's particles.
  /// Observation -> child node of one action node, rebuilt per action of an expansion: open
  /// addressing over a table that keeps its memory (an unordered_map allocated per expansion
  /// was a fifth of RockSample's search).
  class ObservationIndex {
   public:
    void reset(std::size_t n) {
      std::size_t size = 8;
      while (size < 2 * n) size *= 2;
      if (keys_.size() < size) {
        keys_.assign(size, 0);
        values_.assign(size, -1);
        stamps_.assign(size, 0);
      }
      mask_ = size - 1;
      if (++stamp_ == 0) {  // wrapped: forget every entry for real
        std::fill(stamps_.begin(), stamps_.end(), 0);
        stamp_ = 1;
      }
    }
    /// The child index stored for `key`, -1 (to be set by the caller) when new.
    int& find_or_add(std::uint64_t key) {
      std::size_t i = static_cast<std::size_t>(mix64(key)) & mask_;
      while (stamps_[i] == stamp_ && keys_[i] != key) i = (i + 1) & mask_;
      if (stamps_[i] != stamp_) {
        stamps_[i] = stamp_;
        keys_[i] = key;
        values_[i] = -1;
      }
      return values_[i];
    }

   private:
    std::vector<std::uint64_t> keys_;
    std::vector<int> values_;
    std::vector<std::uint32_t> stamps_;
    std::uint32_t stamp_ = 0;
    std::size_t mask_ = 0;
  };
  ObservationIndex children_by_observation_;
  /// Per particle (indexed like states_): its default-policy rollout, kept so that a child
  /// reached by the same first action can continue it (see rollout()).
  struct Rollout {
    int first_action = -1;
    std::vector<double> rewards;  ///< Per step, undiscounted.
    bool terminal = false;        ///< The last step ended the episode.
    State last;                   ///< The state after the last step (unused when terminal or kept).
    /// Kept states (keeps_paths()): path[t] is the state after step t + 1, for t < end (the
    /// slots beyond keep their memory for the next rollout).
    std::vector<State> path;
    std::size_t end = 0;
  };
  std::vector<Rollout> rollouts_;
  std::vector<int> reuse_from_;  ///< The parent particle whose rollout it continues, or -1.
  int max_depth_seen_ = 0;
  long long particle_steps_ = 0, rollout_steps_ = 0, expansions_from_rollouts_ = 0;
  std::vector<long long> rollout_steps_counted_;  ///< Per thread, summed into rollout_steps_.
};

}  // namespace porca::planners
