// The Python module's inference part: loci.infer with the method as a string (the CLI's
// names: "jt", "bp", "brute") and loopy BP's settings as keyword arguments, and its
// result with the marginals as numpy arrays, by variable id or by name.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <sstream>

#include "bindings/python/bindings.h"
#include "engine/base/error.h"
#include "engine/inference.h"

namespace py = pybind11;

namespace loci::python {
namespace {

// The methods by the names `loci infer --method` takes.
const std::vector<std::pair<std::string, Method>> kMethods{
    {"jt", Method::JunctionTree}, {"bp", Method::LoopyBP}, {"brute", Method::BruteForce}};

Method methodOf(const py::handle& method) {
  if (py::isinstance<Method>(method)) return method.cast<Method>();
  const std::string name = py::str(method);
  std::string known;
  for (const auto& [n, m] : kMethods) {
    if (n == name) return m;
    known += (known.empty() ? "'" : ", '") + n + "'";
  }
  throw py::value_error("unknown inference method '" + name + "' (expected one of: " + known + ")");
}

// A result with the names of the graph it came from, so marginals can be asked by name.
struct Result {
  InferenceResult r;
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> states;
};

py::array_t<double> arrayOf(const std::vector<double>& p) { return py::array_t<double>(p.size(), p.data()); }

std::size_t indexOf(const Result& res, const py::handle& var) {
  if (py::isinstance<py::str>(var)) {
    const std::string name = var.cast<std::string>();
    for (std::size_t i = 0; i < res.names.size(); ++i)
      if (res.names[i] == name) return i;
    throw InvalidArgument("result: no variable named '" + name + "'");
  }
  const std::optional<long long> id = integerOf(var);
  if (!id) throw InvalidArgument("result: a variable is named by its name (str) or its id (int)");
  const long long i = *id;
  if (i < 0 || static_cast<std::size_t>(i) >= res.names.size())
    throw InvalidArgument("result: no variable " + std::to_string(i));
  return static_cast<std::size_t>(i);
}

struct BPSettings {
  std::optional<std::string> schedule;
  std::optional<double> damping, tolerance;
  std::optional<std::size_t> maxIterations;
  std::optional<bool> logDomain;
  std::optional<double> maxSeconds;

  bool any() const { return schedule || damping || tolerance || maxIterations || logDomain || maxSeconds; }
  void applyTo(LoopyBPParams& p) const {
    if (schedule) {
      const auto s = parseBPSchedule(*schedule);
      if (!s) {
        std::string known;
        for (BPSchedule x : {BPSchedule::Parallel, BPSchedule::Sequential, BPSchedule::Random, BPSchedule::Residual})
          known += (known.empty() ? "'" : ", '") + toString(x) + "'";
        throw py::value_error("unknown BP schedule '" + *schedule + "' (expected one of: " + known + ")");
      }
      p.schedule = *s;
    }
    if (damping) p.damping = *damping;
    if (tolerance) p.tolerance = *tolerance;
    if (maxIterations) p.maxIterations = *maxIterations;
    if (logDomain) p.logDomain = *logDomain;
    if (maxSeconds) p.maxSeconds = *maxSeconds;
  }
};

Result run(const FactorGraph& g, const py::dict& evidence, const py::handle& method, bool map, const BPSettings& bp) {
  InferOptions o;
  o.method = methodOf(method);
  o.map = map;
  if (bp.any() && o.method != Method::LoopyBP)
    throw py::value_error("schedule, damping, tolerance, max_iterations, log_domain and max_seconds are settings "
                          "of method='bp'");
  bp.applyTo(o.bp);
  const Evidence e = evidenceOf(g, evidence);
  Result res;
  for (const Variable& v : g.variables()) {
    res.names.push_back(v.name());
    res.states.push_back(v.states());
  }
  py::gil_scoped_release release;
  res.r = infer(g, e, o);
  return res;
}

void bindMapResult(py::module_& m) {
  py::class_<MapResult>(m, "MapResult", "A MAP assignment: the state index of every variable, by id, and its score.")
      .def_property_readonly(
          "assignment", [](const MapResult& r) { return py::array_t<std::size_t>(r.assignment.size(), r.assignment.data()); },
          "The state index of every variable, by id (a numpy array).")
      .def_readonly("log_score", &MapResult::logScore, "The sum of the log factor values at the assignment.")
      .def_readonly("log_probability", &MapResult::logProbability, "log_score - log Z when Z is known, else None.")
      .def_readonly("feasible", &MapResult::feasible, "Whether the assignment has nonzero probability.")
      .def_readonly("exact", &MapResult::exact, "Whether it is proven optimal (an exact method).")
      .def("__repr__", [](const MapResult& r) {
        std::ostringstream os;
        os << "log_score " << r.logScore << (r.feasible ? ", feasible" : ", infeasible") << (r.exact ? ", exact" : "");
        return reprOf("MapResult", os.str());
      });
}

void bindResult(py::module_& m) {
  py::class_<Result>(m, "Result", "What infer() returns: marginals (numpy arrays), log Z, MAP and how the run ended.")
      .def_property_readonly(
          "method", [](const Result& r) { return r.r.method; }, "The method that ran, e.g. 'junction tree'.")
      .def_property_readonly(
          "marginals",
          [](const Result& r) {
            py::list out;
            for (const auto& p : r.r.marginals) out.append(arrayOf(p));
            return out;
          },
          "The marginal of every variable, by id: a list of 1-d numpy arrays.")
      .def(
          "marginal", [](const Result& r, const py::object& var) { return arrayOf(r.r.marginals.at(indexOf(r, var))); },
          py::arg("var"), "The marginal of one variable (by name or id) as a 1-d numpy array.")
      .def(
          "named_marginals",
          [](const Result& r) {
            py::dict out;
            for (std::size_t i = 0; i < r.names.size(); ++i) out[py::str(r.names[i])] = arrayOf(r.r.marginals[i]);
            return out;
          },
          "{variable name: marginal array}.")
      .def_property_readonly("log_z", [](const Result& r) { return r.r.logZ; }, "Natural log of Z, or None.")
      .def_property_readonly("map", [](const Result& r) { return r.r.map; }, "The MapResult (with map=True), or None.")
      .def(
          "map_states",
          [](const Result& r) {
            if (!r.r.map) throw InvalidArgument("result: no MAP assignment (call infer with map=True)");
            py::dict out;
            for (std::size_t i = 0; i < r.names.size(); ++i)
              out[py::str(r.names[i])] = r.states[i].at(r.r.map->assignment.at(i));
            return out;
          },
          "The MAP assignment as {variable name: state name}.")
      .def_property_readonly(
          "iterations", [](const Result& r) { return r.r.iterations; }, "BP passes (0 for exact methods).")
      .def_property_readonly(
          "seconds", [](const Result& r) { return r.r.seconds; }, "Wall time of the run.")
      .def_property_readonly(
          "converged", [](const Result& r) { return r.r.converged(); }, "Exact, or BP converged within the tolerance.")
      .def_property_readonly(
          "stop_reason", [](const Result& r) { return toString(r.r.stop); },
          "Why the run stopped: exact, converged, iteration limit, ...")
      .def("__repr__", [](const Result& r) {
        std::ostringstream os;
        os << r.r.method << ", " << r.names.size() << " variables, " << toString(r.r.stop);
        if (r.r.logZ) os << ", log Z " << *r.r.logZ;
        return reprOf("Result", os.str());
      });
}

}  // namespace

void bindInference(py::module_& m) {
  py::enum_<Method>(m, "Method", "The inference methods; infer() also takes their names 'jt', 'bp', 'brute'.")
      .value("JunctionTree", Method::JunctionTree)
      .value("LoopyBP", Method::LoopyBP)
      .value("BruteForce", Method::BruteForce);
  bindMapResult(m);
  bindResult(m);
  const LoopyBPParams d;
  std::ostringstream doc;
  doc << "Marginals (and the MAP assignment with map=True) given evidence {variable: state}, a variable\n"
         "named by its name or id, a state by its name, its index or an array of likelihood weights.\n"
         "method: 'jt' (junction tree, exact), 'bp' (loopy belief propagation) or 'brute' (enumeration).\n"
         "Loopy BP's settings (method='bp' only; None keeps the default): schedule 'parallel', 'sequential',\n"
         "'random' or 'residual' (default '"
      << toString(d.schedule) << "'); damping in [0, 1) (default " << d.damping << "); tolerance (default " << d.tolerance << "); max_iterations (passes, default "
      << d.maxIterations << "); log_domain (default False); max_seconds (default no limit).";
  m.def(
      "infer",
      [](const FactorGraph& g, const std::optional<py::dict>& evidence, const py::object& method, bool map,
         std::optional<std::string> schedule, std::optional<double> damping, std::optional<double> tolerance,
         std::optional<std::size_t> maxIterations, std::optional<bool> logDomain, std::optional<double> maxSeconds) {
        return run(g, evidence.value_or(py::dict()), method, map,
                   {schedule, damping, tolerance, maxIterations, logDomain, maxSeconds});
      },
      py::arg("graph"), py::arg("evidence") = py::none(), py::arg("method") = "jt", py::arg("map") = false, py::kw_only(),
      py::arg("schedule") = py::none(), py::arg("damping") = py::none(), py::arg("tolerance") = py::none(),
      py::arg("max_iterations") = py::none(), py::arg("log_domain") = py::none(), py::arg("max_seconds") = py::none(),
      doc.str().c_str());
}

}  // namespace loci::python
