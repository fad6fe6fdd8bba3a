// The built-in motion models' specs and the model registry (model_spec.h).
#include <algorithm>
#include <stdexcept>

#include "models/orca.h"
#include "models/porca.h"
#include "models/simple_models.h"
#include "models/social_force.h"
#include "core/input_error.h"
#include "sim/model_spec.h"

namespace porca::sim {

using core::above;
using core::FieldSpec;
using core::FieldTable;
using core::Fields;
using core::in;
using core::markdown_table;
using core::object_schema;

namespace {

struct NoParams {};

const FieldTable<NoParams>& no_fields() {
  static const FieldTable<NoParams> table(NoParams{}, {});
  return table;
}

/// ORCA's five, which PORCA reads too (models/orca_params.h).
const FieldTable<models::OrcaParams>& orca_fields() {
  using F = Fields<models::OrcaParams>;
  using P = models::OrcaParams;
  static const FieldTable<P> table(P{}, {
      F::number("time_horizon", "s", above(0.0, 100.0), &P::time_horizon,
                "ORCA's horizon between agents: longer reacts earlier and to more people"),
      F::number("time_horizon_obst", "s", above(0.0, 100.0), &P::time_horizon_obst, "the same for static obstacles"),
      F::number("neighbor_dist", "m", above(0.0, 1000.0), &P::neighbor_dist, "only agents closer than this are neighbours"),
      F::integer("max_neighbors", in(0.0, 1000.0), &P::max_neighbors,
                 "at most this many nearest neighbours make constraints"),
      F::number("vehicle_margin", "m", in(0.0, 5.0), &P::vehicle_margin, "extra clearance pedestrians keep from the vehicle"),
  });
  return table;
}

/// PORCA's own five beside ORCA's (models/patience.h, models/responsibility.h).
const FieldTable<models::PorcaParams>& patience_fields() {
  using F = Fields<models::PorcaParams>;
  static const FieldTable<models::PorcaParams> table(models::PorcaParams{}, {
      F::number("patience_threshold", "x pref speed", in(0.0, 1.0),
                [](auto& p) -> auto& { return p.patience.threshold_ratio; },
                "below this share of the preferred speed a pedestrian counts as stuck (PORCA)"),
      F::number("patience_min", "", in(0.01, 1.0), [](auto& p) -> auto& { return p.patience.min_patience; },
                "the lowest patience, rho_min (PORCA)"),
      F::number("patience_decay_time", "s", above(0.0, 1000.0), [](auto& p) -> auto& { return p.patience.decay_time; },
                "patience decays as exp(-t / this) while stuck (PORCA)"),
      F::number("responsibility_ramp", "m", above(0.0, 100.0),
                [](auto& p) -> auto& { return p.responsibility.ramp_distance; },
                "a pedestrian's share of avoiding the vehicle grows below this gap (PORCA)"),
      F::number("responsibility_max", "", in(0.5, 1.0), [](auto& p) -> auto& { return p.responsibility.max_share; },
                "the share at zero gap (PORCA)"),
  });
  return table;
}

/// The social force crowd's (models/social_force_params.h: sources [HM95], [HFV00], [M09]). The
/// cut-offs have names of their own: ORCA's neighbor_dist means something else.
const FieldTable<models::SocialForceParams>& social_force_fields() {
  using F = Fields<models::SocialForceParams>;
  using P = models::SocialForceParams;
  static const FieldTable<P> table(P{}, {
      F::number("relaxation_time", "s", above(0.0, 10.0), &P::relaxation_time,
                "tau: relaxation toward the preferred velocity [HFV00: 0.5 s] (social force)"),
      F::number("interaction_strength", "m/s^2", in(0.0, 100.0), &P::interaction_strength,
                "A: strength of the person-person interaction [M09: 4.5] (social force)"),
      F::number("relative_velocity_weight", "", in(0.0, 10.0), &P::relative_velocity_weight,
                "lambda: weight of the relative velocity in the interaction direction [M09: 2.0] (social force)"),
      F::number("range_per_interaction", "m", above(0.0, 10.0), &P::range_per_interaction,
                "gamma: the interaction range is gamma |D| [M09: 0.35] (social force)"),
      F::number("speed_angle_decay", "", in(0.0, 100.0), &P::speed_angle_decay,
                "n': fall-off of the decelerating part with the angle [M09: 3.0] (social force)"),
      F::number("turn_angle_decay", "", in(0.0, 100.0), &P::turn_angle_decay,
                "n: fall-off of the turning part with the angle [M09: 2.0] (social force)"),
      F::number("wall_strength", "m/s^2", in(0.0, 1000.0), &P::wall_strength,
                "A_w: wall repulsion [HFV00: 2000 N / 80 kg] (social force)"),
      F::number("wall_range", "m", above(0.0, 10.0), &P::wall_range, "B_w: wall repulsion range [HFV00: 0.08 m] (social force)"),
      F::number("interaction_cutoff", "m", above(0.0, 1000.0), &P::neighbor_dist,
                "people farther than this exert no force (ours; social force)"),
      F::integer("interaction_neighbors", in(0.0, 1000.0), &P::max_neighbors,
                 "at most this many nearest people interact (ours; social force)"),
      F::number("wall_cutoff", "m", above(0.0, 100.0), &P::wall_dist, "walls farther than this exert no force (ours; social force)"),
  });
  return table;
}

ModelSpec porca_spec() {
  ModelSpec s;
  s.name = "porca";
  s.summary = "ORCA + patience objective + changing responsibility (the paper)";
  s.params = orca_fields().specs();
  for (const auto& f : patience_fields().specs()) s.params.push_back(f);
  s.configure = [](JsonValue& params) -> ModelFactory {
    models::PorcaParams p = patience_fields().defaults();
    orca_fields().read_fields(params, p.orca);
    patience_fields().read_fields(params, p);
    return [p] { return std::make_unique<models::Porca>(p); };
  };
  return s;
}

std::vector<const ModelSpec*>& model_list() {
  static const ModelSpec const_vel = make_model_spec<NoParams>(
      "const-vel", "keeps the current velocity", no_fields(),
      [](const NoParams&) { return std::make_unique<models::ConstVel>(); });
  static const ModelSpec pref_vel = make_model_spec<NoParams>(
      "pref-vel", "walks straight to the goal at the preferred speed, ignoring others", no_fields(),
      [](const NoParams&) { return std::make_unique<models::PrefVel>(); });
  static const ModelSpec orca = make_model_spec<models::OrcaParams>(
      "orca", "reciprocal velocity obstacles + LP (van den Berg et al. 2011)", orca_fields(),
      [](const models::OrcaParams& p) { return std::make_unique<models::Orca>(p); });
  static const ModelSpec porca = porca_spec();
  static const ModelSpec social_force = make_model_spec<models::SocialForceParams>(
      "social-force", "social forces, anisotropic (Helbing & Molnar 1995; Moussaid et al. 2009)",
      social_force_fields(), [](const models::SocialForceParams& p) { return std::make_unique<models::SocialForce>(p); });
  static std::vector<const ModelSpec*> specs = {&const_vel, &pref_vel, &orca, &porca, &social_force};
  return specs;
}

const ModelSpec* find_model(const std::string& name) {
  for (const ModelSpec* s : model_list()) {
    if (s->name == name) return s;
  }
  return nullptr;
}

}  // namespace

const std::vector<const ModelSpec*>& model_specs() { return model_list(); }

std::vector<std::string> model_names() {
  std::vector<std::string> out;
  for (const ModelSpec* s : model_list()) out.push_back(s->name);
  return out;
}

const ModelSpec& model_spec(const std::string& name, const std::string& where) {
  if (const ModelSpec* s = find_model(name)) return *s;
  std::string known;
  for (const auto& n : model_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError(where + ": unknown model '" + name + "' (" + known + ")");
}

void add_model(const ModelSpec& spec) {
  if (find_model(spec.name)) throw std::invalid_argument("add_model: a model '" + spec.name + "' exists already");
  model_list().push_back(&spec);
}

std::vector<FieldSpec> crowd_param_specs() {
  std::vector<FieldSpec> out;
  for (const ModelSpec* s : model_list()) {
    for (const auto& f : s->params) {
      const bool seen = std::any_of(out.begin(), out.end(), [&](const FieldSpec& g) { return g.name == f.name; });
      if (!seen) out.push_back(f);
    }
  }
  return out;
}

void check_crowd_params(JsonValue& params) {
  if (!params.is_object()) params.fail("an object");
  for (const ModelSpec* s : model_list()) (void)s->configure(params);
  params.finish();
}

ModelFactory model_factory(const std::string& name, const nlohmann::json& params, const std::string& where,
                           const std::string& path) {
  const ModelSpec& spec = model_spec(name, where);
  const nlohmann::json values = params.is_null() ? nlohmann::json::object() : params;
  JsonValue all(values, where, path);
  check_crowd_params(all);  // a key no model reads is a typo here too
  JsonValue object(values, where, path);
  return spec.configure(object);
}

std::unique_ptr<models::MotionModel> make_model(const std::string& name, const nlohmann::json& params,
                                                const std::string& where, const std::string& path) {
  return model_factory(name, params, where, path)();
}

}  // namespace porca::sim
