#!/usr/bin/env python3
"""Checks the layout rules of docs/architecture.md on a checkout:
  1. a room (top-level library folder) includes only from the rooms its CMake target
     links, directly or through them (the build's dependencies are the one statement
     of who may use whom);
  2. inside engine/, dsl/ and kb/ the sub-rooms include only from the sub-rooms below
     them (SUB_ROOMS);
  3. no source file over MAX_FILE_LINES lines and no function body over
     MAX_FUNCTION_LINES lines, except those listed in EXCEPTIONS with a reason;
  4. every public header (a .h of a library room) opens with a comment line.
Prints every violation with its file and line and exits 1 if there is one.
With --dot it prints instead the rooms and their direct links as a Graphviz graph (the
picture of docs/architecture.md is drawn from it).
Usage: check_layout.py [--dot] [ROOT]"""
import os
import re
import sys

MAX_FILE_LINES = 500
MAX_FUNCTION_LINES = 150

# Sub-rooms of the layered rooms, lowest first: each includes only from itself and the
# ones before it ('' is the room's own top level, e.g. engine/inference.h).
SUB_ROOMS = {
    "engine": [["base"], ["graph"], ["exact", "approx"], ["io"], [""]],
    "dsl": [["parser"], ["semantic"], ["ground"]],
    "kb": [["yaml"], ["default"], ["instance"]],
}

# Files allowed over a limit, with the reason (keep this list short and true).
EXCEPTIONS = {}

TOP_ROOMS = {"cli", "bindings", "bench", "tests", "examples"}
SOURCE_EXT = (".h", ".cpp")
INCLUDE_RE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def cmake_links(root):
    """loci_X -> the loci_* targets its CMakeLists links, from the loci_library lines."""
    links, folder_of = {}, {}
    for d in sorted(os.listdir(root)):
        f = os.path.join(root, d, "CMakeLists.txt")
        if not os.path.isfile(f):
            continue
        text = open(f, encoding="utf-8").read()
        for m in re.finditer(r"loci_library\(\s*(loci_\w+)\s+\S+([^)]*)\)", text):
            name, rest = m.group(1), m.group(2)
            links[name] = set(re.findall(r"\bloci_\w+", rest))
            folder_of[name] = d
    return links, folder_of


def allowed_rooms(links, folder_of):
    """folder -> the folders it may include from (itself and its transitive links)."""
    out = {}
    for name, folder in folder_of.items():
        seen, todo = set(), [name]
        while todo:
            t = todo.pop()
            if t in seen or t not in links:
                continue
            seen.add(t)
            todo.extend(links[t])
        out[folder] = {folder_of[t] for t in seen if t in folder_of}
    return out


def source_files(root):
    for dirpath, dirs, files in os.walk(root):
        rel = os.path.relpath(dirpath, root)
        dirs[:] = [d for d in dirs if not (rel == "." and (d.startswith("build") or d.startswith(".") or d == "out"))]
        for f in files:
            if f.endswith(SOURCE_EXT):
                yield os.path.normpath(os.path.join(rel, f))


def sub_room(path):
    parts = path.split(os.sep)
    return parts[1] if len(parts) > 2 else ""


def sub_level(room, sub):
    for i, group in enumerate(SUB_ROOMS[room]):
        if sub in group:
            return i
    return None


def strip_code(text):
    """The text with comments, strings and character literals blanked (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + (m.group(1) if m else "") + '"', i)
            j = n if end < 0 else end + len(m.group(1) if m else "") + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def long_functions(text):
    """(first line, length) of every function body at namespace or class scope whose
    length in lines exceeds MAX_FUNCTION_LINES. A body is a '{' whose preceding code
    ends in ')' (after const, noexcept, override, a trailing return type or a
    constructor's initialiser list)."""
    code = strip_code(text)
    found, stack, line = [], [], 1
    for i, c in enumerate(code):
        if c == "\n":
            line += 1
        elif c == "{":
            head = code[max(0, i - 400):i]
            head = re.sub(r"\b(const|noexcept|override|final|mutable)\b|->\s*[\w:<>,\s*&]+$", "", head).rstrip()
            is_fn = head.endswith(")") or re.search(r"\)\s*:\s*[\w:]+\s*[({].*[)}]\s*$", head, re.S) is not None
            nested = any(kind == "fn" for kind, _ in stack)
            stack.append(("fn" if is_fn and not nested else "block", line))
        elif c == "}" and stack:
            kind, start = stack.pop()
            if kind == "fn" and line - start + 1 > MAX_FUNCTION_LINES:
                found.append((start, line - start + 1))
    return found


def dot(links, folder_of):
    """The room graph: a node per library room, an edge per direct link (transitive ones
    left out, so the picture shows the layers)."""
    lines = ["digraph rooms {", "  rankdir=BT;", '  node [shape=box, style="rounded,filled", fillcolor="#eef3fb", fontname="Helvetica"];']
    direct = {n: {t for t in ts if t in folder_of} for n, ts in links.items()}
    def reach(n, skip):
        seen, todo = set(), [t for t in direct[n] if t != skip]
        while todo:
            t = todo.pop()
            if t not in seen:
                seen.add(t)
                todo.extend(direct.get(t, ()))
        return seen
    for n in sorted(direct):
        lines.append(f'  "{folder_of[n]}/";')
        for t in sorted(direct[n]):
            if t not in reach(n, t):
                lines.append(f'  "{folder_of[n]}/" -> "{folder_of[t]}/";')
    lines.append("}")
    return "\n".join(lines) + "\n"


def main():
    args = [a for a in sys.argv[1:] if a != "--dot"]
    root = os.path.abspath(args[0] if args else os.path.join(os.path.dirname(__file__), ".."))
    links, folder_of = cmake_links(root)
    if "--dot" in sys.argv[1:]:
        sys.stdout.write(dot(links, folder_of))
        return 0
    allowed = allowed_rooms(links, folder_of)
    problems = []
    for path in sorted(source_files(root)):
        room = path.split(os.sep)[0]
        text = open(os.path.join(root, path), encoding="utf-8", errors="replace").read()
        lines = text.count("\n") + 1
        if lines > MAX_FILE_LINES and path not in EXCEPTIONS:
            problems.append(f"{path}: {lines} lines (at most {MAX_FILE_LINES})")
        for start, length in long_functions(text):
            if path not in EXCEPTIONS:
                problems.append(f"{path}:{start}: a function of {length} lines (at most {MAX_FUNCTION_LINES})")
        if room in TOP_ROOMS or room not in allowed:
            continue
        if path.endswith(".h") and not text.lstrip().startswith("//"):
            problems.append(f"{path}:1: a public header opens with a comment saying what it holds")
        for m in INCLUDE_RE.finditer(text):
            inc = m.group(1)
            target = inc.split("/")[0]
            ln = text.count("\n", 0, m.start()) + 1
            if "/" not in inc or not os.path.exists(os.path.join(root, inc)):
                continue
            if target not in allowed[room]:
                problems.append(f"{path}:{ln}: includes {inc}, but {room}/ does not link {target}/ (see {room}/CMakeLists.txt)")
            elif target == room and room in SUB_ROOMS:
                mine, theirs = sub_level(room, sub_room(path)), sub_level(room, sub_room(inc.replace("/", os.sep)))
                if mine is not None and theirs is not None and theirs > mine:
                    problems.append(f"{path}:{ln}: includes {inc}, from a higher part of {room}/")
    for p in problems:
        print(p)
    print(f"check_layout: {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
