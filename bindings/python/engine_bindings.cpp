// The Python module's engine part: the exception types, factor graphs built from numpy
// tables, and factors read back as n-d arrays. A table's axes follow the factor's
// variables: table[x0, x1, ...] is the value at vars[0] = x0, vars[1] = x1, ...
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sstream>

#include "bindings/python/bindings.h"
#include "engine/base/error.h"
#include "engine/graph/factor_graph.h"

namespace py = pybind11;

namespace loci::python {

VarId variableOf(const FactorGraph& g, const py::handle& var) {
  if (py::isinstance<py::str>(var)) return g.id(var.cast<std::string>());
  const std::optional<long long> id = integerOf(var);
  if (!id)
    throw InvalidArgument("factor graph: a variable is named by its name (str) or its id (int), not " +
                          py::str(py::type::of(var)).cast<std::string>());
  const long long v = *id;
  if (v < 0 || static_cast<std::size_t>(v) >= g.numVariables())
    throw InvalidArgument("factor graph: no variable " + std::to_string(v) + " (it has " +
                          std::to_string(g.numVariables()) + ")");
  return static_cast<VarId>(v);
}

py::array_t<double> tableOf(const Factor& f) {
  const Factor lin = f.toLinear();
  std::vector<py::ssize_t> shape(lin.cards().begin(), lin.cards().end());
  // loci stores the first variable fastest: the n-d array in Fortran order.
  py::array_t<double, py::array::f_style> out(shape);
  std::copy(lin.values().begin(), lin.values().end(), out.mutable_data());
  return out;
}

Evidence evidenceOf(const FactorGraph& g, const py::dict& evidence) {
  Evidence e;
  for (const auto& [key, state] : evidence) {
    const VarId v = variableOf(g, key);
    const Variable& var = g.variable(v);
    if (py::isinstance<py::str>(state)) {
      const auto s = var.stateIndex(state.cast<std::string>());
      if (!s) throw InvalidArgument("variable '" + var.name() + "' has no state '" + state.cast<std::string>() + "'");
      e.clamp(v, *s);
    } else if (const std::optional<long long> index = integerOf(state)) {
      const long long s = *index;
      if (s < 0 || static_cast<std::size_t>(s) >= var.card())
        throw InvalidArgument("variable '" + var.name() + "' has no state " + std::to_string(s) + " (it has " +
                              std::to_string(var.card()) + ")");
      e.clamp(v, static_cast<std::size_t>(s));
    } else {
      const auto w = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(state);
      if (!w || w.ndim() != 1 || static_cast<std::size_t>(w.size()) != var.card())
        throw InvalidArgument("variable '" + var.name() + "': evidence is a state name, a state index or " +
                              std::to_string(var.card()) + " likelihood weights");
      e.likelihood(v, std::vector<double>(w.data(), w.data() + w.size()));
    }
  }
  return e;
}

namespace {

// The flat table (first variable fastest) of an n-d array shaped by the cardinalities,
// or of a flat sequence already in that order.
std::vector<double> valuesOf(const py::handle& table, const std::vector<std::size_t>& cards) {
  const auto a = py::array_t<double, py::array::f_style | py::array::forcecast>::ensure(table);
  if (!a) throw InvalidArgument("factor: the table is not an array of numbers");
  std::size_t n = 1;
  for (std::size_t c : cards) n *= c;
  bool shaped = static_cast<std::size_t>(a.ndim()) == cards.size();
  for (std::size_t i = 0; shaped && i < cards.size(); ++i) shaped = static_cast<std::size_t>(a.shape(i)) == cards[i];
  if (!shaped && !(a.ndim() == 1 && static_cast<std::size_t>(a.size()) == n)) {
    std::ostringstream os;
    os << "factor: the table has shape (";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) os << (i ? ", " : "") << a.shape(i);
    os << "), expected (";
    for (std::size_t i = 0; i < cards.size(); ++i) os << (i ? ", " : "") << cards[i];
    os << ") or " << n << " values with the first variable changing fastest";
    throw InvalidArgument(os.str());
  }
  return {a.data(), a.data() + a.size()};
}

std::string factorText(const FactorGraph* g, const Factor& f) {
  std::ostringstream os;
  os << "(";
  for (std::size_t i = 0; i < f.arity(); ++i)
    os << (i ? ", " : "") << (g ? g->variable(f.vars()[i]).name() : std::to_string(f.vars()[i]));
  os << "), shape (";
  for (std::size_t i = 0; i < f.arity(); ++i) os << (i ? ", " : "") << f.cards()[i];
  os << ")";
  return os.str();
}

void bindFactor(py::module_& m) {
  py::class_<Factor>(m, "Factor", "A factor: its variables' ids and its table (an n-d array, one axis per variable).")
      .def_property_readonly("variables", &Factor::vars, "The variable ids, one per axis of the table (increasing).")
      .def_property_readonly("cardinalities", &Factor::cards, "The number of states of each variable, one per axis.")
      .def_property_readonly("table", &tableOf, "The table as an n-d numpy array (a copy).")
      .def("__repr__", [](const Factor& f) { return reprOf("Factor", factorText(nullptr, f)); });
}

void bindGraph(py::module_& m) {
  py::class_<FactorGraph>(m, "FactorGraph",
                          "Discrete variables with named states and factors over them; variables are named by\n"
                          "their name or their id (the order they were added in).")
      .def(py::init<>())
      .def(
          "add_variable",
          [](FactorGraph& g, const std::string& name, const py::object& states) {
            if (const auto n = integerOf(states)) {
              if (*n < 1)
                throw InvalidArgument("add_variable: '" + name + "' needs at least one state, not " + std::to_string(*n));
              return g.addVariable(Variable(name, static_cast<std::size_t>(*n)));
            }
            bool names = !py::isinstance<py::str>(states) && py::isinstance<py::sequence>(states);
            std::vector<std::string> list;
            for (std::size_t i = 0; names && i < py::len(states); ++i) {
              const py::object s = states[py::int_(i)];
              names = py::isinstance<py::str>(s);
              if (names) list.push_back(s.cast<std::string>());
            }
            if (!names)
              throw InvalidArgument("add_variable: the states of '" + name + "' are a list of names (str) or a count (int)");
            return g.addVariable(Variable(name, std::move(list)));
          },
          py::arg("name"), py::arg("states"),
          "Adds a variable with named states (a list of str) or with that many states (an int, named\n"
          "'0', '1', ...); returns its id.")
      .def(
          "add_factor",
          [](FactorGraph& g, const py::sequence& vars, const py::object& table) {
            std::vector<VarId> ids;
            std::vector<std::size_t> cards;
            for (const auto& v : vars) {
              ids.push_back(variableOf(g, v));
              cards.push_back(g.variable(ids.back()).card());
            }
            return g.addFactor(Factor(ids, cards, valuesOf(table, cards)));
          },
          py::arg("vars"), py::arg("table"),
          "Adds a factor over `vars` (names or ids); `table` is an n-d array with one axis per variable,\n"
          "table[x0, x1, ...] the value at vars[0] = x0, vars[1] = x1, ..., or a flat sequence with the\n"
          "first variable changing fastest. Returns the factor's index.")
      .def("id", &FactorGraph::id, py::arg("name"), "The id of the variable named `name`.")
      .def(
          "states", [](const FactorGraph& g, const py::object& var) { return g.variable(variableOf(g, var)).states(); },
          py::arg("var"), "The state names of a variable (by name or id).")
      .def_property_readonly(
          "variables",
          [](const FactorGraph& g) {
            std::vector<std::string> out;
            for (const Variable& v : g.variables()) out.push_back(v.name());
            return out;
          },
          "The variable names, by id.")
      .def_property_readonly("cardinalities", &FactorGraph::cards, "The number of states of each variable, by id.")
      .def_property_readonly("factors", &FactorGraph::factors, "The factors, by index.")
      .def("factor", &FactorGraph::factor, py::arg("index"), "The factor at `index`.")
      .def(
          "factor_variables",
          [](const FactorGraph& g, std::size_t i) {
            std::vector<std::string> out;
            for (VarId v : g.factor(i).vars()) out.push_back(g.variable(v).name());
            return out;
          },
          py::arg("index"), "The names of the factor's variables, one per axis of its table.")
      .def_property_readonly("num_variables", &FactorGraph::numVariables, "How many variables.")
      .def_property_readonly("num_factors", &FactorGraph::numFactors, "How many factors.")
      .def("__repr__", [](const FactorGraph& g) {
        return reprOf("FactorGraph", std::to_string(g.numVariables()) + " variables, " +
                                         std::to_string(g.numFactors()) + " factors");
      });
}

}  // namespace

void bindEngine(py::module_& m) {
  auto base = py::register_exception<Error>(m, "Error");
  py::register_exception<InvalidArgument>(m, "InvalidArgument", base.ptr());
  py::register_exception<InconsistentEvidence>(m, "InconsistentEvidence", base.ptr());
  py::register_exception<ModelTooLarge>(m, "ModelTooLarge", base.ptr());
  py::register_exception<FormatError>(m, "FormatError", base.ptr());
  py::register_exception<DataError>(m, "DataError", base.ptr());
  bindFactor(m);
  bindGraph(m);
}

}  // namespace loci::python
