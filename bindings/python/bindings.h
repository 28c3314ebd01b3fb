// The parts of the Python module `loci._loci` (the package `loci` re-exports it), one per
// area of the library; module.cpp registers them in this order (the engine's exception
// types first), and the helpers they share.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/graph/evidence.h"
#include "engine/graph/factor_graph.h"

namespace loci::python {

void bindEngine(pybind11::module_& m);     // FactorGraph, Factor (engine_bindings.cpp)
void bindInference(pybind11::module_& m);  // infer, Result, MapResult (infer_bindings.cpp)
void bindModels(pybind11::module_& m);     // model files and the model language (model_bindings.cpp)
void bindMap(pybind11::module_& m);
void bindScene(pybind11::module_& m);
void bindSearch(pybind11::module_& m);
// loci.search's derived problems (search_derive_bindings.cpp), called by bindSearch.
void bindSearchDerivation(pybind11::module_& search);

// A JSON document as Python dicts and lists (through Python's json module, so that
// numbers, nulls and key order come out as json.loads gives them).
pybind11::object toPython(const nlohmann::ordered_json& j);
// The JSON text of `doc`: a str is taken as JSON text, anything else (a dict, a list) is
// encoded with json.dumps.
std::string jsonText(const pybind11::handle& doc);

// The value of an integer: a Python int or anything that converts to one losslessly
// (__index__: numpy's integer scalars, as np.argmax returns them); nullopt for anything
// else (a str, a float, an array).
std::optional<long long> integerOf(const pybind11::handle& h);
// A variable of g named by its name (str) or its id (an integer); throws InvalidArgument.
VarId variableOf(const FactorGraph& g, const pybind11::handle& var);
// A factor's table as an n-d array, one axis per variable of factor.vars() (linear space).
pybind11::array_t<double> tableOf(const Factor& f);
// Evidence from {variable: state}, a state being its name, its index, or a sequence of
// likelihood weights (soft evidence).
Evidence evidenceOf(const FactorGraph& g, const pybind11::dict& evidence);
// "<loci.Name text>", the one form every __repr__ of the module takes.
std::string reprOf(const std::string& name, const std::string& text);

}  // namespace loci::python
