// The field tables in docs/, made from the parameter tables (core/field_table.h): a Markdown file
// marks each generated table with
//
//   <!-- fields: vehicle -->
//   ...the table...
//   <!-- end fields -->
//
// and `porca docs` rewrites what stands between the marks (docs/SCENARIOS.md, docs/PLANNERS.md,
// docs/MODELS.md); docs/scenario.schema.json is written whole. A test fails when a committed doc differs from what the tables make.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace porca::bench {

/// Every table by the name a mark uses: the scenario objects ("vehicle", "crowd.params", ...) and
/// the planners ("planner.reactive", ...).
std::vector<std::pair<std::string, std::string>> field_tables();

/// `text` with every marked table made anew. Throws InputError naming `file` for a mark with an
/// unknown name or without its end.
std::string refresh_field_tables(const std::string& text, const std::string& file);

/// The documents `porca docs` keeps, relative to the source tree: path and its content as the
/// tables make it (the Markdown files refreshed from their current text; the schema whole).
std::vector<std::pair<std::string, std::string>> generated_docs(const std::string& source_dir);

}  // namespace porca::bench
