// The intention belief (the paper's §V-A, the belief tracker): for each tracked pedestrian, a
// distribution over the scenario's goals plus "stop".
//
// Each new observation multiplies it by the likelihood of the observed motion under each
// intention: a Gaussian on the difference between the observed velocity (displacement over the
// elapsed time) and the velocity that intention predicts, then mixes in a small uniform term so
// that no intention dies, and normalises. What an intention predicts is the likelihood's choice:
//  - Likelihood::kPrefVel: walking straight at pref_speed toward the goal (slowing to arrive), or
//    standing for "stop": the intention alone, whatever the surroundings.
//  - Likelihood::kModel: the planner's own motion model run on the previous observation (all
//    pedestrians, the vehicle at its speed then, the obstacles) with that intention: what the
//    paper's reference [10] does, and what makes "stop" explain a person stepping aside for the
//    vehicle under PORCA. One crowd step per intention and observation; in a model step each
//    pedestrian's new velocity depends on its own intention and the others' current velocities
//    only, so one step with everybody given intention g answers for every pedestrian at once.
// docs/PLANNERS.md compares the two on the benchmark's crowds (porca belief-eval).
// Pedestrians seen for the first time start uniform; those unseen for `forget_after` are dropped.
//
// With several behaviours (the adaptive POMDP), the belief is over pairs (behaviour, intention):
// each behaviour predicts with its own model (a null one: Pref-Vel, the oblivious walker), a
// Gaussian weighs every pair, and a new pedestrian starts from the behaviours' prior times a
// uniform intention; the uniform mix spreads the intentions within each behaviour, and a smaller
// one (behaviour_mix) pulls the behaviours back toward their prior.
// distribution() is then the intention's marginal, behaviours() the other. There the spread
// shrinks for slow observed motion (sigma_floor): what tells a person who yields from one who does not
// is a step aside at a tenth of walking speed, which a spread fit for walkers would not notice.
#pragma once

#include <unordered_map>
#include <vector>

#include "models/motion_model.h"
#include "sim/planner_interface.h"
#include "sim/scenario.h"

namespace porca::planners {

enum class Likelihood { kPrefVel, kModel };

struct BeliefParams {
  double pref_speed = 1.2;     ///< m/s: the walking speed an intention predicts (the paper's).
  double sigma = 0.5;          ///< m/s, > 0: spread of observed velocities around the prediction.
  /// (0, 1]: for a person observed moving at speed u the spread is sigma x clamp(u / pref_speed,
  /// floor, 1), the same around every hypothesis' prediction; the shape of the POMDP's own position
  /// noise (DrivingPomdpParams::pedestrian_noise, whose floor is a fifth). Slow motion is measured
  /// finely: a step aside at 0.1 m/s is strong evidence against standing. Keyed to the observation,
  /// not to each prediction: keyed to the prediction, a hypothesis that predicted slowly (PORCA's
  /// "stop" held up by the people around) gained a narrower spread and its 1/sigma^2 and took
  /// walkers for people about to stop. 1 (the intention planners'): one spread. Too small: a
  /// model's small errors about slow people count as much as a wrong intention.
  double sigma_floor = 1.0;
  double uniform_mix = 0.01;   ///< [0, 1): weight of the uniform term after each update.
  /// [0, 1): with several behaviours, the weight with which each update pulls the behaviour
  /// marginal back to its prior (uniform_mix then spreads only the intentions, within each
  /// behaviour). A person's goal may change; how they treat a vehicle does not, so this is small:
  /// at uniform_mix's 0.01 per 1/3 s, a person who stepped aside for the vehicle is taken for the
  /// prior again half a minute later, and a vehicle waiting beside them waits for good.
  double behaviour_mix = 0.001;
  double forget_after = 2.0;   ///< s: tracks unseen this long are dropped.
  Likelihood likelihood = Likelihood::kPrefVel;
};

/// One way a person may move, for the belief: its model (null: oblivious, Pref-Vel) and prior.
struct Behaviour {
  const models::MotionModel* model = nullptr;
  double prior = 1.0;  ///< > 0; the priors are normalised.
};

class IntentionBelief {
 public:
  /// `goals`: the intentions' goal points; the last intention index (goals.size()) is "stop".
  /// Only Likelihood::kPrefVel (the model-free one) can be used this way.
  IntentionBelief(std::vector<sim::Vec2> goals, const BeliefParams& params = {});
  /// Either likelihood; kModel runs `model` (which must outlive the belief) in `scenario`.
  IntentionBelief(const sim::Scenario& scenario, const models::MotionModel& model,
                  const BeliefParams& params);
  IntentionBelief(sim::Scenario&&, const models::MotionModel&, const BeliefParams&) = delete;  ///< would dangle
  /// Over behaviours x intentions; params.likelihood is not read (each behaviour's model is).
  IntentionBelief(const sim::Scenario& scenario, std::vector<Behaviour> behaviours, const BeliefParams& params);

  void update(const sim::Observation& obs);

  int intentions() const { return static_cast<int>(goals_.size()) + 1; }
  int stop_index() const { return static_cast<int>(goals_.size()); }
  /// The intention distribution of pedestrian `id` (uniform when unknown).
  std::vector<double> distribution(int id) const;
  int behaviour_count() const { return static_cast<int>(behaviours_.size()); }
  /// The behaviour distribution of pedestrian `id` (the prior when unknown).
  std::vector<double> behaviours(int id) const;
  /// The joint distribution: entry b * intentions() + g for behaviour b and intention g.
  std::vector<double> joint(int id) const;
  bool tracked(int id) const { return tracks_.count(id) > 0; }
  std::size_t size() const { return tracks_.size(); }

 private:
  struct Track {
    sim::Vec2 position;
    double time;
    std::vector<double> p;
  };
  /// Per pedestrian of the previous observation, behaviour and intention: the velocity the
  /// behaviour's model predicts (model_velocity_[(behaviour * intentions + intention) * n + index]).
  void predict_with_model(double dt);
  /// m/s: the spread around every prediction for this observed velocity (see sigma_floor).
  double spread(const sim::Vec2& observed) const;
  /// The Gaussian weight of an observed velocity under a prediction (up to a common factor).
  static double likelihood(const sim::Vec2& observed, const sim::Vec2& expected, double sigma);
  void multiply(Track& t, const sim::Vec2& observed_velocity, double dt, int previous_index);

  /// The prediction of intention `g` under behaviour `b` for a pedestrian (its index in the
  /// previous observation, or -1) at `position`.
  sim::Vec2 expected_velocity(std::size_t b, std::size_t g, int previous_index, const sim::Vec2& position,
                              double dt) const;
  /// A new pedestrian's joint distribution: the behaviour prior times uniform intentions.
  std::vector<double> make_initial() const;
  bool with_model() const;

  std::vector<sim::Vec2> goals_;
  BeliefParams params_;
  std::vector<Behaviour> behaviours_;  ///< At least one; priors normalised.
  std::vector<double> initial_;  ///< make_initial(), fixed once the priors are.
  const sim::Scenario* scenario_ = nullptr;
  std::unordered_map<int, Track> tracks_;
  // kModel: the previous observation and the scratch of its crowd steps.
  sim::Observation previous_;
  bool has_previous_ = false;
  std::unordered_map<int, int> previous_index_;  ///< id -> index in previous_.pedestrians.
  std::vector<models::Agent> agents_;
  std::vector<models::AgentUpdate> updates_;
  std::vector<sim::Vec2> model_velocity_;
  models::ModelWorkspace workspace_;
};

}  // namespace porca::planners
