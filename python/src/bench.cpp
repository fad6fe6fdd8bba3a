// The benchmark engine from Python: porca._run_bench (one process; porca.bench adds processes on
// top, as shards merged by porca.merge) and porca.merge. The GIL is released for the whole run:
// C++ planners run in parallel threads, Python planners take the GIL for their decisions only.
#include <pybind11/stl.h>

#include "bench/bench.h"
#include "bindings.h"

namespace porca::python {

void bind_bench(py::module_& m) {
  m.def("_run_bench", [](const std::vector<std::string>& scenarios, const std::vector<std::string>& planners,
                         long long trials, int threads, std::uint64_t seed, const std::string& out, bool resume,
                         const std::vector<std::string>& params, const std::vector<std::string>& set,
                         const std::string& shard, bool progress) {
    bench::BenchConfig c;
    c.scenarios = scenarios;
    c.planners = planners;
    c.trials = trials;
    c.threads = threads;
    c.seed = seed;
    c.out = out;
    c.resume = resume;
    c.params = params;
    c.set = set;
    c.shard = shard;
    c.progress = progress;
    nlohmann::json summary;
    {
      py::gil_scoped_release release;
      summary = bench::run_bench(c);
    }
    return to_python(summary);
  }, py::arg("scenarios"), py::arg("planners"), py::arg("trials"), py::arg("threads"), py::arg("seed"), py::arg("out"),
        py::arg("resume"), py::arg("params"), py::arg("set"), py::arg("shard"), py::arg("progress"));

  m.def("_merge", [](const std::vector<std::string>& dirs, const std::string& out, bool progress, bool resume) {
    nlohmann::json summary;
    {
      py::gil_scoped_release release;
      summary = bench::merge_shards(dirs, out, progress, resume);
    }
    return to_python(summary);
  }, py::arg("dirs"), py::arg("out"), py::arg("progress"), py::arg("resume"));

  m.def("source_version", &bench::source_version, "git describe of the source tree the module was built from.");
}

}  // namespace porca::python
