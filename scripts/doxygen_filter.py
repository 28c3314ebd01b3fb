#!/usr/bin/env python3
"""Doxygen input filter: loci's headers document with plain // comments (see
docs/architecture.md); this turns them into Doxygen's forms on the fly, so the sources
keep one comment style and the API reference still shows them.

- the header's opening comment block becomes the file's documentation (@file);
- a // block on its own lines becomes /// (documents the declaration below it);
- a trailing // after code becomes ///< (documents that member).
The comments are plain text (equations such as q_{i\\a}, <tags> in prose), so the
characters Doxygen treats as commands or markup are escaped.
"""
import re
import sys

LEADING = re.compile(r"^(\s*)//(?!/)\s?(.*)$")
TRAILING = re.compile(r"^(.*?[;,])(\s*)//(?!/)\s?(.*)$")
SPECIAL = re.compile(r"([\\@<>#%&$])")


def plain(text):
    return SPECIAL.sub(r"\\\1", text)


def filtered(lines):
    out = []
    opening = True  # still inside the file's first comment block
    for line in lines:
        lead = LEADING.match(line)
        if lead:
            indent, text = lead.groups()
            if opening and not out:
                out.append("/// @file")
            out.append(f"{indent}/// {plain(text)}".rstrip())
            continue
        if opening and out:
            # A blank line ends the file's comment, so it does not also document the
            # first declaration below it.
            out.append("")
        opening = False
        trail = TRAILING.match(line)
        # Only code lines: a // inside a string literal is left alone.
        if trail and trail.group(1).count('"') % 2 == 0:
            code, space, text = trail.groups()
            out.append(f"{code}{space}///< {plain(text)}".rstrip())
        else:
            out.append(line)
    return out


def main():
    with open(sys.argv[1], encoding="utf-8") as f:
        lines = f.read().split("\n")
    sys.stdout.write("\n".join(filtered(lines)))


if __name__ == "__main__":
    main()
