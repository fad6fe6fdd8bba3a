// porca._porca: the compiled half of the Python package `porca` (python/porca/__init__.py holds
// the Python half: the Planner base class, bench with processes, the gym-style environment).
#include "bindings.h"
#include "core/input_error.h"
#include "core/version.h"

PYBIND11_MODULE(_porca, m) {
  namespace py = pybind11;
  m.doc() = "porca: autonomous driving among many pedestrians (docs/PYTHON.md)";
  // Bad input (a scenario field out of range, an unknown planner, a NaN in a command) is a
  // ValueError that names the file, the field, the value and the allowed range, as the CLI's
  // exit-2 messages do.
  py::register_exception<porca::InputError>(m, "InputError", PyExc_ValueError);
  porca::python::bind_scenarios(m);
  porca::python::bind_world(m);
  porca::python::bind_planners(m);
  porca::python::bind_bench(m);
  porca::python::bind_metrics(m);
  m.attr("__version__") = porca::core::build_version();
}
