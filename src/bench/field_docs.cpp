#include "bench/field_docs.h"

#include <fstream>
#include <sstream>

#include "planners/registry.h"
#include "sim/metric_spec.h"
#include "sim/model_spec.h"
#include "core/input_error.h"
#include "sim/scenario_fields.h"

namespace porca::bench {

namespace {

constexpr const char* kBegin = "<!-- fields: ";
constexpr const char* kEnd = "<!-- end fields -->";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::vector<std::pair<std::string, std::string>> field_tables() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [name, specs] : sim::scenario_field_specs()) out.emplace_back(name, core::markdown_table(specs));
  out.emplace_back("metrics", sim::metrics_markdown());
  for (const sim::ModelSpec* m : sim::model_specs()) {
    if (!m->params.empty()) out.emplace_back("model." + m->name, core::markdown_table(m->params));
  }
  for (const planners::PlannerSpec* p : planners::planner_specs()) {
    out.emplace_back("planner." + p->name, core::markdown_table(p->params));
  }
  return out;
}

std::string refresh_field_tables(const std::string& text, const std::string& file) {
  const auto tables = field_tables();
  std::string out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t begin = text.find(kBegin, pos);
    if (begin == std::string::npos) break;
    const std::size_t name_end = text.find(" -->\n", begin);
    if (name_end == std::string::npos) throw InputError(file + ": a '" + kBegin + "' mark without ' -->' and a newline");
    const std::string name = text.substr(begin + std::string(kBegin).size(), name_end - begin - std::string(kBegin).size());
    const std::size_t end = text.find(kEnd, name_end);
    if (end == std::string::npos) throw InputError(file + ": the table '" + name + "' has no '" + kEnd + "'");
    std::string table;
    for (const auto& [n, t] : tables) {
      if (n == name) table = t;
    }
    if (table.empty()) {
      std::string known;
      for (const auto& [n, t] : tables) known += (known.empty() ? "" : ", ") + n;
      throw InputError(file + ": no field table '" + name + "' (tables: " + known + ")");
    }
    out.append(text, pos, name_end + 5 - pos);
    out += table;
    pos = end;
  }
  out.append(text, pos, std::string::npos);
  return out;
}

std::string with_missing_sections(std::string text, const std::string& doc) {
  // A planner or a model new to the list gets a section of its own at the end of its page, so
  // that adding one needs no hand edit of the docs (CONTRIBUTING.md); its author may move it.
  const auto add = [&](const std::string& table, const std::string& title, const std::string& summary) {
    if (text.find(kBegin + table + " -->\n") != std::string::npos) return;
    text += "\n## " + title + "\n\n" + summary + "\n\n" + kBegin + table + " -->\n" + kEnd + "\n";
  };
  if (doc == "docs/PLANNERS.md") {
    for (const planners::PlannerSpec* p : planners::planner_specs()) add("planner." + p->name, p->name, p->summary);
  }
  if (doc == "docs/MODELS.md") {
    for (const sim::ModelSpec* m : sim::model_specs()) {
      if (!m->params.empty()) add("model." + m->name, m->name, m->summary);
    }
  }
  return text;
}

std::vector<std::pair<std::string, std::string>> generated_docs(const std::string& source_dir) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const char* doc : {"docs/SCENARIOS.md", "docs/PLANNERS.md", "docs/MODELS.md", "docs/METRICS.md"}) {
    const std::string path = source_dir + "/" + doc;
    out.emplace_back(doc, refresh_field_tables(with_missing_sections(read_text(path), doc), path));
  }
  out.emplace_back("docs/scenario.schema.json", sim::scenario_schema().dump(2) + "\n");
  return out;
}

}  // namespace porca::bench
