// quasar._quasar — the pybind11 layer over the C++ façade (src/quasar/quasar.hpp). The
// Python package (python/quasar/__init__.py) wraps it in the documented API; this file
// only converts types, releases the GIL around long work and maps quasar::Error to Python
// exceptions carrying the kind and the file:line:column.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "quasar/quasar.hpp"

namespace py = pybind11;

namespace {

/// quasar.Error and one subclass per ErrorKind (created once per interpreter).
struct Exceptions {
  PyObject* base = nullptr;
  PyObject* input = nullptr;
  PyObject* usage = nullptr;
  PyObject* node_limit = nullptr;
  PyObject* time_limit = nullptr;
  PyObject* memory_limit = nullptr;
  PyObject* io = nullptr;
  PyObject* internal = nullptr;

  PyObject* of(quasar::ErrorKind k) const {
    switch (k) {
      case quasar::ErrorKind::input:
        return input;
      case quasar::ErrorKind::usage:
        return usage;
      case quasar::ErrorKind::node_limit:
        return node_limit;
      case quasar::ErrorKind::time_limit:
        return time_limit;
      case quasar::ErrorKind::memory_limit:
        return memory_limit;
      case quasar::ErrorKind::io:
        return io;
      case quasar::ErrorKind::internal:
        return internal;
    }
    return base;
  }
};

const char* kind_name(quasar::ErrorKind k) {
  switch (k) {
    case quasar::ErrorKind::input:
      return "input";
    case quasar::ErrorKind::usage:
      return "usage";
    case quasar::ErrorKind::node_limit:
      return "node_limit";
    case quasar::ErrorKind::time_limit:
      return "time_limit";
    case quasar::ErrorKind::memory_limit:
      return "memory_limit";
    case quasar::ErrorKind::io:
      return "io";
    case quasar::ErrorKind::internal:
      return "internal";
  }
  return "error";
}

/// u / b given, or a regret result: a memory (default: the initial one, u = 0, b = none).
std::optional<quasar::RegretMemory> memory(const quasar::Result& r, std::optional<std::int64_t> u,
                                           std::optional<std::int64_t> b) {
  if (!u && !b && r.objective() != "regret") return std::nullopt;
  return quasar::RegretMemory{u.value_or(0), b};
}

PyObject* new_exception(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string full = std::string("quasar.") + name;
  PyObject* e = PyErr_NewExceptionWithDoc(full.c_str(), doc, base, nullptr);
  if (!e) throw py::error_already_set();
  m.add_object(name, py::handle(e));
  return e;
}

}  // namespace

PYBIND11_MODULE(_quasar, m) {
  m.doc() = "quasar's C++ core (use the `quasar` package, not this module)";
  m.def("version", &quasar::version);

  // Module-lifetime exception objects: references are held by the module's attributes.
  static Exceptions ex;
  ex.base = new_exception(m, "Error", PyExc_Exception,
                          "A quasar error: .kind, .message, .file, .line, .column "
                          "(position fields are None when the error has no position).");
  ex.input = new_exception(m, "InputError", ex.base, "Malformed input (file, formula, scenario).");
  ex.usage = new_exception(m, "UsageError", ex.base, "A bad argument or option value.");
  {
    // Limits are also the built-in exceptions Python code expects for them.
    PyObject* bases = PyTuple_Pack(2, ex.base, PyExc_TimeoutError);
    ex.time_limit = new_exception(m, "TimeLimitError", bases, "The timeout passed.");
    Py_DECREF(bases);
    bases = PyTuple_Pack(2, ex.base, PyExc_MemoryError);
    ex.memory_limit = new_exception(m, "MemoryLimitError", bases, "Out of memory / state limit.");
    Py_DECREF(bases);
  }
  ex.node_limit = new_exception(m, "NodeLimitError", ex.base, "The decision-diagram node limit.");
  ex.io = new_exception(m, "FileError", ex.base, "A file could not be read or written.");
  ex.internal = new_exception(m, "InternalError", ex.base, "A bug in quasar.");

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const quasar::Error& e) {
      PyObject* type = ex.of(e.kind());
      py::object inst = py::reinterpret_borrow<py::object>(type)(e.what());
      inst.attr("kind") = kind_name(e.kind());
      inst.attr("message") = e.message();
      const auto& loc = e.location();
      inst.attr("file") = loc && !loc->file.empty() ? py::object(py::str(loc->file)) : py::none();
      inst.attr("line") = loc && loc->line > 0 ? py::object(py::int_(loc->line)) : py::none();
      inst.attr("column") = loc && loc->column > 0 ? py::object(py::int_(loc->column)) : py::none();
      PyErr_SetObject(type, inst.ptr());
    }
  });

  py::class_<quasar::Problem>(m, "Problem")
      .def(py::init<>())
      .def_readwrite("scenario", &quasar::Problem::scenario)
      .def_readwrite("domain", &quasar::Problem::domain)
      .def_readwrite("problem", &quasar::Problem::problem)
      .def_readwrite("task", &quasar::Problem::task)
      .def_readwrite("aliases", &quasar::Problem::aliases)
      .def_readwrite("alias_pij", &quasar::Problem::alias_pij)
      .def_readwrite("facts", &quasar::Problem::facts)
      .def_readwrite("set", &quasar::Problem::set)
      .def_readwrite("weight", &quasar::Problem::weight)
      .def_readwrite("turns", &quasar::Problem::turns)
      .def_readwrite("human_bound", &quasar::Problem::human_bound)
      .def_readwrite("human_prefixes", &quasar::Problem::human_prefixes)
      .def_readwrite("human_actions", &quasar::Problem::human_actions)
      .def_readwrite("unit_costs", &quasar::Problem::unit_costs);

  py::class_<quasar::SolveOptions>(m, "SolveOptions")
      .def(py::init<>())
      .def_readwrite("objective", &quasar::SolveOptions::objective)
      .def_readwrite("engine", &quasar::SolveOptions::engine)
      .def_readwrite("tr", &quasar::SolveOptions::tr)
      .def_readwrite("algorithm", &quasar::SolveOptions::algorithm)
      .def_readwrite("product", &quasar::SolveOptions::product)
      .def_readwrite("ltlf_backend", &quasar::SolveOptions::ltlf_backend)
      .def_readwrite("timeout_s", &quasar::SolveOptions::timeout_s)
      .def_readwrite("node_limit", &quasar::SolveOptions::node_limit)
      .def_readwrite("verify", &quasar::SolveOptions::verify)
      .def_readwrite("budget", &quasar::SolveOptions::budget)
      .def_readwrite("reg_factor", &quasar::SolveOptions::reg_factor)
      .def_readwrite("count_graphs", &quasar::SolveOptions::count_graphs);

  using R = quasar::Result;
  using OptU32 = std::optional<std::uint32_t>;
  using OptI64 = std::optional<std::int64_t>;
  const auto nogil = py::call_guard<py::gil_scoped_release>();
  py::class_<R>(m, "Result")
      .def("winning", &R::winning)
      .def("value", &R::value)
      .def("iterations", &R::iterations)
      .def("json", &R::json, nogil)
      .def("warnings", &R::warnings)
      .def("objective", &R::objective)
      // Regret strategies have memory (u, b); the other objectives take none.
      .def(
          "optimal_actions",
          [](const R& r, const std::vector<std::string>& atoms, OptU32 dfa, OptU32 k,
             std::optional<std::int64_t> u, std::optional<std::int64_t> b) {
            py::gil_scoped_release release;
            return r.optimal_actions(atoms, dfa, k, memory(r, u, b));
          },
          py::arg("atoms"), py::arg("dfa") = OptU32(), py::arg("k") = OptU32(),
          py::arg("u") = OptI64(), py::arg("b") = OptI64())
      .def(
          "value_at",
          [](const R& r, const std::vector<std::string>& atoms, OptU32 dfa, OptU32 k,
             std::optional<std::int64_t> u, std::optional<std::int64_t> b) {
            py::gil_scoped_release release;
            return r.value_at(atoms, dfa, k, memory(r, u, b));
          },
          py::arg("atoms"), py::arg("dfa") = OptU32(), py::arg("k") = OptU32(),
          py::arg("u") = OptI64(), py::arg("b") = OptI64())
      .def("dfa_step", &R::dfa_step, py::arg("dfa"), py::arg("atoms"))
      .def("dfa_initial", &R::dfa_initial)
      .def("strategy_json", &R::strategy_json, nogil)
      .def("explanation_json", &R::explanation_json, py::arg("conjuncts"), nogil)
      .def("rollout_json", &R::rollout_json, py::arg("policy"), py::arg("seed"),
           py::arg("max_steps"), py::arg("epsilon") = 0.1, nogil)
      .def("simulation_json", &R::simulation_json, py::arg("runs"), py::arg("seed"),
           py::arg("max_steps"), py::arg("epsilon") = 0.1, nogil)
      .def("play_json", &R::play_json, py::arg("policy"), py::arg("seed"), py::arg("max_steps"),
           nogil)
      .def("play_html", &R::play_html, py::arg("policy"), py::arg("seed"), py::arg("max_steps"),
           nogil)
      .def("prism_model", &R::prism_model, nogil);

  m.def("analyze_json", &quasar::analyze_json, py::arg("problem"), py::arg("options"),
        py::arg("max_human_bound"), nogil, "What if: one solve per point (GIL released).");
  m.def("solve", &quasar::solve, py::arg("problem"), py::arg("options"), nogil,
        "Solve a problem (the GIL is released while it runs).");

  py::class_<quasar::Dfa>(m, "Dfa")
      .def_readonly("propositions", &quasar::Dfa::propositions)
      .def_readonly("num_states", &quasar::Dfa::num_states)
      .def_readonly("initial", &quasar::Dfa::initial)
      .def_readonly("accepting", &quasar::Dfa::accepting)
      .def_property_readonly("edges",
                             [](const quasar::Dfa& d) {
                               py::list out;
                               for (const auto& e : d.edges)
                                 out.append(py::make_tuple(e.from, e.to, e.guard));
                               return out;
                             })
      .def_readonly("hoa", &quasar::Dfa::hoa)
      .def_readonly("dot", &quasar::Dfa::dot)
      .def_readonly("dot_ltlf2dfa", &quasar::Dfa::dot_ltlf2dfa);
  m.def("dfa", &quasar::dfa, py::arg("formula"), py::arg("backend") = "native",
        py::arg("timeout_s") = 0.0, nogil);
}
