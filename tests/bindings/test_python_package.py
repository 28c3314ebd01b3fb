"""The installed package loci (run_python_package_test.sh installs it into a fresh venv):
JT and BP through numpy on a model built from numpy tables and on a shipped .uai, against
a brute-force enumeration written here in numpy; evidence by name; the method names and
BP's keyword settings; numpy integers as ids and states; the model language; dicts for scenes and the map; the shipped data
found from the installed package; a repr and a docstring on every class; the typed stubs.

usage: test_python_package.py SOURCE_DIR
"""
import ast
import inspect
import json
import os
import sys

import numpy as np

import loci
import loci.search
from python_checks import expect_raises

RNG = np.random.default_rng(12)


def joint_of(cards, factors):
    """The unnormalised joint as an n-d array; factors are (variable ids, n-d table)."""
    joint = np.ones(cards)
    for vars_, table in factors:
        order = np.argsort(vars_)
        t = np.transpose(table, order)  # axes in increasing variable order
        shape = [1] * len(cards)
        for v in vars_:
            shape[v] = cards[v]
        joint = joint * t.reshape(shape)
    return joint


def brute(cards, factors, clamp=None, soft=None):
    """Marginals and log Z by enumeration, given {id: state} clamps and {id: weights}."""
    joint = joint_of(cards, factors)
    for v, s in (clamp or {}).items():
        mask = np.zeros(cards[v])
        mask[s] = 1.0
        shape = [1] * len(cards)
        shape[v] = cards[v]
        joint = joint * mask.reshape(shape)
    for v, w in (soft or {}).items():
        shape = [1] * len(cards)
        shape[v] = cards[v]
        joint = joint * np.asarray(w).reshape(shape)
    z = joint.sum()
    axes = range(len(cards))
    return [joint.sum(axis=tuple(a for a in axes if a != v)) / z for v in axes], np.log(z)


def read_uai(path):
    """A UAI file's cardinalities and factors, read here (tables: last variable fastest)."""
    tokens = open(path).read().split()
    pos = 1
    n = int(tokens[pos]); pos += 1
    cards = [int(t) for t in tokens[pos:pos + n]]; pos += n
    m = int(tokens[pos]); pos += 1
    scopes = []
    for _ in range(m):
        k = int(tokens[pos])
        scopes.append([int(t) for t in tokens[pos + 1:pos + 1 + k]])
        pos += 1 + k
    factors = []
    for scope in scopes:
        size = int(tokens[pos]); pos += 1
        values = np.array([float(t) for t in tokens[pos:pos + size]]); pos += size
        factors.append((scope, values.reshape([cards[v] for v in scope])))
    return cards, factors


def close(got, want, tol):
    assert all(np.allclose(g, w, atol=tol, rtol=0) for g, w in zip(got, want)), (got, want)


def check_numpy_model():
    """A random model with a loop, from n-d tables, some given with their axes out of order."""
    cards = [2, 3, 2, 4]
    g = loci.FactorGraph()
    names = [f"x{i}" for i in range(len(cards))]
    for name, c in zip(names, cards):
        g.add_variable(name, [f"s{k}" for k in range(c)])
    scopes = [[0, 1], [2, 1], [3, 2, 0], [3]]  # a loop through x0, x1, x2
    factors = [(s, RNG.uniform(0.1, 2.0, size=[cards[v] for v in s])) for s in scopes]
    for s, table in factors:
        g.add_factor([names[v] for v in s], table)
    # Read back: the stored factor has increasing variables; its table is the input's transpose.
    for i, (s, table) in enumerate(factors):
        f = g.factor(i)
        assert f.variables == sorted(s) and g.factor_variables(i) == [names[v] for v in sorted(s)]
        assert np.array_equal(f.table, np.transpose(table, np.argsort(s))), i
    assert g.variables == names and g.cardinalities == cards

    want, log_z = brute(cards, factors, clamp={1: 2})
    r = loci.infer(g, {"x1": "s2"}, "jt", map=True)
    close(r.marginals, want, 1e-10)
    assert abs(r.log_z - log_z) < 1e-10 and r.converged and r.stop_reason == "exact"
    assert np.allclose(r.marginal("x3"), want[3], atol=1e-10) and np.allclose(r.marginal(3), want[3], atol=1e-10)
    assert set(r.named_marginals()) == set(names)
    joint = joint_of(cards, factors)[:, 2:3]
    best = np.unravel_index(np.argmax(joint), joint.shape)
    assert r.map_states() == {n: f"s{k if i != 1 else 2}" for i, (n, k) in enumerate(zip(names, best))}

    brute_r = loci.infer(g, {"x1": 2}, method="brute")
    close(brute_r.marginals, want, 1e-10)
    # numpy's integer scalars (as np.argmax gives them) name variables and states as ints do.
    by_numpy = loci.infer(g, {np.int64(1): np.argmax([0, 0, 1])})
    close(by_numpy.marginals, want, 1e-10)
    assert np.array_equal(by_numpy.marginal(np.int32(3)), by_numpy.marginal("x3"))
    assert g.states(np.int64(0)) == ["s0", "s1"]

    # Soft evidence as weights, and a clamp by index.
    w = np.array([0.2, 1.0, 0.5, 3.0])
    want_soft, log_z_soft = brute(cards, factors, clamp={0: 1}, soft={3: w})
    r = loci.infer(g, {"x3": w, 0: 1})
    close(r.marginals, want_soft, 1e-10)
    assert abs(r.log_z - log_z_soft) < 1e-10

    # Loopy BP: near the exact marginals; every schedule, damped, in the log domain.
    for schedule in ("parallel", "sequential", "random", "residual"):
        r = loci.infer(g, {"x1": "s2"}, "bp", schedule=schedule, damping=0.2, tolerance=1e-12,
                       max_iterations=5000, log_domain=schedule == "residual")
        assert r.method == "bp" and r.converged, (schedule, r.method, r.stop_reason)
        close(r.marginals, want, 0.05)
    one = loci.infer(g, {"x1": "s2"}, "bp", tolerance=1e-15, max_iterations=1)
    assert one.iterations == 1 and not one.converged and one.stop_reason == "iteration limit", one.stop_reason
    return g


def check_tree_bp():
    """On a tree BP is exact: its marginals and log Z (Bethe) against enumeration."""
    cards = [3, 2, 2, 3, 2]
    g = loci.FactorGraph()
    for i, c in enumerate(cards):
        g.add_variable(f"t{i}", c)
    scopes = [[0, 1], [1, 2], [1, 3], [3, 4], [0]]
    factors = [(s, RNG.uniform(0.1, 2.0, size=[cards[v] for v in s])) for s in scopes]
    for s, table in factors:
        g.add_factor(s, table)
    want, log_z = brute(cards, factors, clamp={4: 1})
    r = loci.infer(g, {"t4": "1"}, method="bp", tolerance=1e-13)
    close(r.marginals, want, 1e-8)
    assert abs(r.log_z - log_z) < 1e-8, (r.log_z, log_z)


def check_uai(src):
    """The shipped sprinkler network: read by loci and by read_uai above."""
    path = os.path.join(src, "examples", "engine", "sprinkler.uai")
    g = loci.load_model(path)
    cards, factors = read_uai(path)
    assert g.cardinalities == cards and g.num_factors == len(factors)
    for v in range(len(cards)):
        want, log_z = brute(cards, factors, clamp={v: 1})
        r = loci.infer(g, {str(v): 1}, "jt")
        close(r.marginals, want, 1e-12)
        assert abs(r.log_z - log_z) < 1e-12
    # A Bayesian network with evidence on a root alone: BP's upward messages are uniform
    # (each CPT sums to 1 over its child), so BP's fixed point is the forward pass that
    # takes every variable's parents as independent; exact for 0 and 1, not for 2, whose
    # parents are correlated.
    for clamp in ({}, {0: 0}, {0: 1}):
        want, _ = brute(cards, factors, clamp=clamp)
        evidence = {str(v): s for v, s in clamp.items()}
        close(loci.infer(g, evidence, method=loci.Method.JunctionTree).marginals, want, 1e-12)
        forward = {}
        for scope, table in factors:  # each CPT's child is its scope's last variable, parents first
            t = table
            for parent in scope[:-1]:
                t = np.tensordot(forward[parent], t, axes=(0, 0))
            forward[scope[-1]] = np.eye(cards[scope[-1]])[clamp[scope[-1]]] if scope[-1] in clamp else t
        bp = loci.infer(g, evidence, "bp", tolerance=1e-13)
        close(bp.marginals, [forward[v] for v in range(len(cards))], 1e-9)
        close(bp.marginals[:2], want[:2], 1e-9)


def check_bif(src, tmp):
    """The shipped asia-like BIF: names and states kept, through XMLBIF and back; a Markov network is refused."""
    g = loci.load_model(os.path.join(src, "examples", "engine", "asia.bif"))
    assert g.num_variables == 8 and g.num_factors == 8
    assert g.states("dyspnoea") == ["none", "mild", "severe"]
    xml = os.path.join(tmp, "asia.xmlbif")
    loci.save_model(g, xml)
    back = loci.load_model(xml)
    assert back.variables == g.variables
    close(loci.infer(back, {"xray": "abnormal"}).marginals, loci.infer(g, {"xray": "abnormal"}).marginals, 1e-12)
    markov = loci.FactorGraph()
    markov.add_variable("x", 2)
    markov.add_factor(["x"], [1.0, 3.0])
    expect_raises(loci.InvalidArgument, lambda: loci.save_model(markov, os.path.join(tmp, "m.bif")),
                  "not a Bayesian network")


def check_errors(g):
    expect_raises(ValueError, lambda: loci.infer(g, method="bf"), "'jt', 'bp', 'brute'")
    expect_raises(ValueError, lambda: loci.infer(g, method="bp", schedule="flood"), "'residual'")
    expect_raises(ValueError, lambda: loci.infer(g, method="jt", damping=0.5), "method='bp'")
    expect_raises(loci.InvalidArgument, lambda: loci.infer(g, {"x1": "nope"}), "nope")
    expect_raises(loci.InvalidArgument, lambda: loci.infer(g, {"y": 0}), "'y'")
    expect_raises(loci.InvalidArgument, lambda: loci.infer(g, {"x1": 3}), "no state 3")
    expect_raises(loci.InvalidArgument, lambda: g.add_factor(["x0", "x1"], np.ones((3, 2))), "expected (2, 3)")
    expect_raises(loci.InvalidArgument, lambda: g.add_factor(["x0"], [1.0, -1.0]), "negative")
    expect_raises(loci.InvalidArgument, lambda: loci.infer(g).marginal("nope"), "nope")
    expect_raises(loci.InvalidArgument, lambda: loci.infer(g).map_states(), "map=True")
    expect_raises(loci.InvalidArgument, lambda: loci.infer(g).marginal(1.5), "name (str) or its id")
    expect_raises(loci.InvalidArgument, lambda: g.add_variable("z", -2), "at least one state")
    expect_raises(loci.InvalidArgument, lambda: g.add_variable("z", 2.0), "a list of names (str) or a count")
    expect_raises(loci.InvalidArgument, lambda: g.add_variable("z", ["a", 3]), "a list of names (str) or a count")
    expect_raises(loci.InvalidArgument, lambda: g.add_variable("z", "ab"), "a list of names (str) or a count")
    assert g.num_variables == 4, "a refused variable must not be added"
    try:
        loci.infer(g, methd="bp")
    except TypeError:
        pass
    else:
        raise AssertionError("a misspelt keyword must be rejected")


MODEL = """
domain Colour = {red, green, blue};
type Thing;
var colour(t: Thing): Colour;
var lit(t: Thing): bool;
cpt prior: colour(t) for t: Thing { [0.5, 0.3, 0.2] }
cpt light: lit(t) | colour(t) for t: Thing { red: [0.9, 0.1] green: [0.4, 0.6] blue: [0.2, 0.8] }
"""


def check_model_language(tmp):
    instances = {"instances": {"Thing": ["a", "b"]}}
    gm = loci.ground(text=MODEL, instances=instances)
    assert sorted(gm.model_variables) == ["colour(a)", "colour(b)", "lit(a)", "lit(b)"], gm.model_variables
    g = gm.graph
    factors = [(f.variables, f.table) for f in g.factors]
    want, _ = brute(g.cardinalities, factors, clamp={g.id("lit(a)"): 1})
    r = loci.infer(g, {"lit(a)": "true"})
    close(r.marginals, want, 1e-12)
    p = np.array([0.5, 0.3, 0.2]) * np.array([0.1, 0.6, 0.8])
    assert np.allclose(r.marginal("colour(a)"), p / p.sum(), atol=1e-12)
    # From files: the model and the instances written out.
    model_file, inst_file = os.path.join(tmp, "m.loci"), os.path.join(tmp, "i.json")
    open(model_file, "w").write(MODEL)
    json.dump(instances, open(inst_file, "w"))
    again = loci.ground(model_file, instances=inst_file)
    close(loci.infer(again.graph, {"lit(a)": "true"}).marginals, want, 1e-12)
    expect_raises(loci.ModelError, lambda: loci.ground(text=MODEL + "var x(", instances=instances), "<text>:")
    expect_raises(ValueError, lambda: loci.ground(model_file, text=MODEL, instances=instances), "not both")
    # save_model and load_model round trip through .fg, the names kept by the sidecar m.fg.names.json.
    fg = os.path.join(tmp, "m.fg")
    loci.save_model(g, fg)
    back = loci.load_model(fg)
    assert back.cardinalities == g.cardinalities and back.variables == g.variables
    close(loci.infer(back, {"lit(a)": 1}).marginals, want, 1e-12)
    expect_raises(loci.FormatError, lambda: loci.load_model(os.path.join(tmp, "i.json")), "i.json")


def check_dicts_and_data(src):
    """The shipped data from the installed package, and dicts where JSON text is taken."""
    default = loci.KnowledgeBase.default_file()
    here = os.path.dirname(loci.__file__)
    assert os.path.realpath(default).startswith(os.path.realpath(here)), (default, here)
    scene = os.path.join(src, "examples", "scenes", "book_in_box_on_table.json")
    text = open(scene).read()
    assert loci.reason_scene(json.loads(text)) == loci.reason_scene(text)
    kb = loci.KnowledgeBase([default, os.path.join(src, "examples", "map", "site-example.yaml")])
    doc = json.load(open(os.path.join(src, "examples", "map", "instances-example.json")))
    a, b = loci.ConceptualMap(kb), loci.ConceptualMap(kb)
    a.apply_json(doc)
    b.apply_json(json.dumps(doc))
    assert a.report() == b.report() and a.areas
    problem = loci.search.Problem.from_file(os.path.join(src, "examples", "search", "book_two_rooms.json"))
    return [kb, a, a.apply_json({"places": []}), problem, loci.search.BeliefState(problem), loci.search.Planner()]


def public(obj):
    return {n for n in dir(obj) if not n.startswith("_")}


def has_doc(obj):
    """A docstring beyond pybind11's signature line."""
    lines = [l for l in (inspect.getdoc(obj) or "").splitlines() if l.strip()]
    return len(lines) > 1 or (lines and "(" not in lines[0].split(" ")[0])


def check_reprs_and_docs(objects):
    classes = [o for m in (loci, loci.search) for o in vars(m).values() if inspect.isclass(o)]
    for cls in classes:
        assert has_doc(cls) or issubclass(cls, Exception), f"{cls.__name__} has no docstring"
        if not issubclass(cls, Exception):
            assert "__repr__" in vars(cls), f"{cls.__name__} has no __repr__"
            for name, member in vars(cls).items():
                if name.startswith("_") or name in ("name", "value") or isinstance(member, cls):
                    continue  # pybind11's own, an enum's values
                documented = bool(member.__doc__) if isinstance(member, property) else has_doc(member)
                assert documented, f"{cls.__name__}.{name} has no docstring"
    for obj in objects:
        text = repr(obj)
        assert text.startswith("<loci.") and " object at 0x" not in text, text
    for m in (loci, loci.search):
        for name in public(m):
            if callable(getattr(m, name)) and not inspect.isclass(getattr(m, name)):
                assert has_doc(getattr(m, name)), f"{m.__name__}.{name} has no docstring"


def stub_names(path):
    """{name: member names} of a stub's classes, functions and re-exports (the public API it types)."""
    tree = ast.parse(open(path).read())
    out = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            out[node.name] = {n.name for n in node.body if isinstance(n, (ast.FunctionDef, ast.AnnAssign))
                              and not isinstance(n, ast.AnnAssign)} | \
                             {n.target.id for n in node.body if isinstance(n, ast.AnnAssign)} | \
                             {t.id for n in node.body if isinstance(n, ast.Assign) for t in n.targets}
        elif isinstance(node, ast.FunctionDef):
            out[node.name] = set()
        elif isinstance(node, ast.ImportFrom) and node.module is None and node.names[0].asname:
            out.update({a.asname: set() for a in node.names})  # a re-export: `from . import search as search`
    return out


def check_stubs():
    """Every public name of loci and loci.search, and of their classes, is in the stub."""
    here = os.path.dirname(loci.__file__)
    for module, stub in ((loci, "__init__.pyi"), (loci.search, "search.pyi")):
        names = stub_names(os.path.join(here, stub))
        for name in public(module):
            if inspect.ismodule(getattr(module, name)) and name != "search":
                continue
            assert name in names, f"{module.__name__}.{name} is missing from {stub}"
            obj = getattr(module, name)
            if inspect.isclass(obj) and not issubclass(obj, Exception):
                members = public(obj) - {"name", "value"}  # pybind11 enums' own
                missing = members - names[name]
                assert not missing, f"{stub}: {name} lacks {sorted(missing)}"
                extra = names[name] - public(obj) - {"__init__"}
                assert not extra, f"{stub}: {name} names {sorted(extra)}, which the module lacks"
        for name in names:
            assert hasattr(module, name), f"{stub} names {name}, which {module.__name__} lacks"


def main():
    src = sys.argv[1]
    tmp = os.environ.get("TMPDIR") or "/tmp"
    g = check_numpy_model()
    check_tree_bp()
    check_uai(src)
    check_bif(src, tmp)
    check_errors(g)
    check_model_language(tmp)
    objects = check_dicts_and_data(src) + [g, g.factor(0), loci.infer(g, map=True), loci.infer(g, map=True).map,
                                           loci.ground(text=MODEL, instances={"instances": {"Thing": ["a"]}})]
    check_reprs_and_docs(objects)
    check_stubs()
    print(f"python package: ok ({loci.__file__})")


if __name__ == "__main__":
    main()
