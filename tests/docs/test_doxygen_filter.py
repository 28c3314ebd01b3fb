"""scripts/doxygen_filter.py: the // comments of loci's headers reach Doxygen as its
documentation forms, and code is left as it was."""
import importlib.util
import sys
from pathlib import Path

root = Path(sys.argv[1])
spec = importlib.util.spec_from_file_location("doxygen_filter", root / "scripts/doxygen_filter.py")
dfilter = importlib.util.module_from_spec(spec)
spec.loader.exec_module(dfilter)

header = """// Loopy belief propagation.
//
// cavity q_{i\\a} -> <tag> #1 @x 5%
#pragma once
#include <string>

// What a run reports.
struct Progress {
  int passes = 0;  // completed passes
  const char* url = "http://example.org";  // where it came from
  const char* sep = "a; // b";
  int x = 1;
};
/// already Doxygen
"""
out = dfilter.filtered(header.split("\n"))
# Text Doxygen would read as commands or markup is escaped.
expected_start = ["/// @file", "/// Loopy belief propagation.", "///",
                  "/// cavity q_{i\\\\a} -\\> \\<tag\\> \\#1 \\@x 5\\%", ""]
assert out[:5] == expected_start, out[:5]
assert "#pragma once" in out and "#include <string>" in out
assert "/// What a run reports." in out, out
assert "  int passes = 0;  ///< completed passes" in out, out
# A // inside a string literal is code, not a comment; one after it is.
assert '  const char* url = "http://example.org";  ///< where it came from' in out, out
assert '  const char* sep = "a; // b";' in out, out
assert "  int x = 1;" in out and "/// already Doxygen" in out

# Every header of the tree passes through, and each keeps its code lines.
for h in sorted(root.glob("engine/**/*.h")):
    lines = h.read_text(encoding="utf-8").split("\n")
    code = [l for l in lines if l.strip() and not l.lstrip().startswith("//")]
    got = dfilter.filtered(lines)
    kept = [l for l in got if l.strip() and not l.lstrip().startswith("//")]
    assert len(kept) == len(code), h
print("doxygen filter: ok")
