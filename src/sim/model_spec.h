// What a motion model declares about itself: its name, one line of meaning, its parameter table
// and how to build it. The registry is a plain list of these (model_specs.cpp) plus any a program
// adds; a scenario's `crowd.model`, the POMDP planners' `motion_model`, `porca crowd`, `porca
// predict --models` and the docs know models only through it.
//
// Parameters: a scenario's `crowd.params` is one object that every model's table reads its own
// keys from (absent keys take the model's defaults), so that a file can switch `crowd.model`
// (`--set crowd.model=social-force`) without editing its parameters, and a planner's model inside
// the POMDP takes the scenario's values for the same model. A key no model reads is an error; a
// key two models read means the same to both (ORCA's five are PORCA's first five).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/motion_model.h"
#include "core/field_table.h"

namespace porca::sim {

/// Builds one configured model (any number of times, from any thread).
using ModelFactory = std::function<std::unique_ptr<models::MotionModel>()>;

struct ModelSpec {
  std::string name;     ///< As scenario files and the CLI spell it.
  std::string summary;  ///< One line for `porca list` and docs/MODELS.md.
  std::vector<core::FieldSpec> params;
  /// Reads this model's keys of `params` (a crowd.params object), leaving the others for the
  /// other models; throws InputError naming the file, the key, the value and its range.
  std::function<ModelFactory(JsonValue& params)> configure;
};

/// The spec of a model whose parameters are the struct P of `table`.
template <class P>
ModelSpec make_model_spec(std::string name, std::string summary, const core::FieldTable<P>& table,
                          std::function<std::unique_ptr<models::MotionModel>(const P&)> make) {
  ModelSpec s;
  s.name = std::move(name);
  s.summary = std::move(summary);
  s.params = table.specs();
  s.configure = [&table, make = std::move(make)](JsonValue& params) -> ModelFactory {
    P p = table.defaults();
    table.read_fields(params, p);
    return [p, make] { return make(p); };
  };
  return s;
}

/// Every model: the built-in ones, then those added.
const std::vector<const ModelSpec*>& model_specs();
std::vector<std::string> model_names();
/// The model called `name`; throws InputError naming `where` and listing the known ones.
const ModelSpec& model_spec(const std::string& name, const std::string& where = "model");
/// Adds a model after the built-in ones (before any run; not thread-safe). Throws
/// std::invalid_argument for a name already taken. The spec must outlive every use.
void add_model(const ModelSpec& spec);

/// Every parameter any model reads, each once (crowd.params' schema and docs).
std::vector<core::FieldSpec> crowd_param_specs();
/// Checks a crowd.params object: every model's keys read and checked, unknown keys refused.
void check_crowd_params(JsonValue& params);

/// The model `name` with `params` (a crowd.params object; messages name it as `where`, a file
/// or a flag, and `path`, its JSON path there). Throws InputError for an unknown name or a bad value.
ModelFactory model_factory(const std::string& name, const nlohmann::json& params = nlohmann::json::object(),
                           const std::string& where = "crowd.params", const std::string& path = "");
std::unique_ptr<models::MotionModel> make_model(const std::string& name,
                                                const nlohmann::json& params = nlohmann::json::object(),
                                                const std::string& where = "crowd.params", const std::string& path = "");

}  // namespace porca::sim
