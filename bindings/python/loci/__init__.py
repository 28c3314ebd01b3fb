"""loci: probabilistic inference for spatial knowledge.

Factor graphs with numpy tables in and numpy marginals out (FactorGraph, infer), model
files and the model language (load_model, ground), the conceptual map (KnowledgeBase,
ConceptualMap), scene reasoning (reason_scene) and object search (loci.search). The
compiled part is loci._loci; docs/python.md is the guide.
"""
import sys as _sys

from ._loci import *  # noqa: F401,F403 (the module's public names are its __all__)
from ._loci import __all__, __version__, search  # noqa: F401

# `import loci.search` and `from loci.search import Planner` find the compiled submodule.
_sys.modules[__name__ + ".search"] = search

# Tracebacks and help() name the package, not its compiled part: loci.FactorGraph.
for _module, _name in ((search, __name__ + ".search"), (_sys.modules[__name__], __name__)):
    for _obj in vars(_module).values():
        if isinstance(_obj, type) and _obj.__module__.startswith(__name__ + "._loci"):
            _obj.__module__ = _name
del _module, _name, _obj
