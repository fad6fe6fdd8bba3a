// porca schema (the JSON schema of scenario files), porca docs (the generated field tables in docs/).
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "bench/field_docs.h"
#include "commands.h"
#include "sim/crowd_file.h"
#include "sim/scenario_fields.h"

namespace porca::cli {

namespace {

struct DocsOptions {
  std::string source = ".";
  bool check = false;
};

std::string current_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void docs(const DocsOptions& o) {
  int stale = 0;
  for (const auto& [doc, content] : bench::generated_docs(o.source)) {
    const std::string path = o.source + "/" + doc;
    if (current_text(path) == content) continue;
    if (o.check) {
      std::cout << "stale " << path << " (porca docs rewrites it)\n";
      ++stale;
    } else {
      write_file_atomically(path, content);
      std::cout << "wrote " << path << "\n";
    }
  }
  if (stale) throw ExitCode{3};
}

}  // namespace

void add_docs_commands(CLI::App& app) {
  CLI::App* schema = app.add_subcommand("schema", "Print the JSON schema of scenario files (from the field tables)");
  schema->callback([] { std::cout << sim::scenario_schema().dump(2) << "\n"; });

  auto o = std::make_shared<DocsOptions>();
  CLI::App* d = app.add_subcommand(
      "docs", "Rewrite the field tables in docs/ and docs/scenario.schema.json from the parameter tables");
  d->add_option("--source", o->source, "The source tree (default: the current directory)");
  d->add_flag("--check", o->check, "Change nothing; exit 3 and name the files that are stale");
  d->callback([o] { docs(*o); });
}

}  // namespace porca::cli
