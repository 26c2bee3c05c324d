#!/usr/bin/env python3
"""tools/gen_dispatch.py — build-time generator of the entry points nobody has written yet.

Run by src/CMakeLists.txt:

    gen_dispatch.py --include include/gl_compat --sources src \\
                    --tests tests conformance/cases \\
                    --out-cpp build/src/generated/Dispatch.cpp --out-coverage .../coverage.md

1. Declared entry points: every prototype in GL/gl.h, GL/glext.h (regardless of
   GL_GLEXT_PROTOTYPES) and GL/glu.h, plus the OSMesa* and gl_compat* functions of GL/osmesa.h,
   gl_compat.h and gl_compat_texmap.h. The headers are parsed (not gl.xml), so this agrees with
   them exactly;
   gl.h/glext.h note gl.xml aliases as "/* alias of glX */" after a prototype.
2. Implemented entry points: definitions in any .cpp under --sources written as
   `... GLAPIENTRY glName(...) {` (also gluName, OSMesaName, gl_compatName).
3. Dispatch.cpp defines, for every declared gl/glu function not implemented:
   - an alias (gl.xml <alias>) of an implemented function: forwards to it, casting where the
     parameter types differ;
   - a colour-index call Mesa accepts silently in RGBA mode (glIndexi, glIndexMask,
     glClearIndex, glIndexPointer...): does nothing;
   - any other gl function: gl_compat::unimplemented("glFoo") (GL_INVALID_OPERATION, one line
     on stderr) and returns 0 / nullptr;
   - a glu function: gl_compat::unimplementedGlu("gluFoo") and returns GLU_INVALID_OPERATION
     (GLint), GL_FALSE (GLboolean) or nullptr.
   It also defines gl_compat::lookupProc (src/state/ProcTable.h): a sorted name -> address
   table of everything implemented, forwarded or no-op, searched by binary search.
4. coverage.md lists every declared entry point with its status; "tested" means the name is
   called (`name(`) in a file under one of the --tests directories. Its last column says how a
   display list treats each GL command.
5. With --list-table (tools/list_commands.txt), the display-list files of tools/gen_lists.py
   (ExecNames.h, ListOps.h, ListWrappers.cpp, ListReplay.cpp) are written next to --out-cpp; the
   custom handlers are looked up in --dlist-sources (src/state/dlist).

Files are rewritten only when their text changes, so a build re-runs the generator after any
source edit without recompiling what includes the generated headers.

Output is deterministic (no dates), so docs/coverage.md can be refreshed by running it by hand:
    python3 tools/gen_dispatch.py --include include/gl_compat --sources src \\
        --tests tests conformance/cases --out-cpp /tmp/Dispatch.cpp --out-coverage docs/coverage.md \\
        --list-table tools/list_commands.txt --dlist-sources src/state/dlist
"""

import argparse
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from glspec import norm_type  # noqa: E402  (one spelling of C types for both tools)
import gen_lists  # noqa: E402  (display lists: tools/list_commands.txt)

PREFIXES = ("gl", "glu", "OSMesa", "gl_compat")

# Colour-index entry points that Mesa accepts without error in an RGBA context and that have
# no visible effect there (SPEC_NOTES section 0: "glIndexi and other colour-index calls raise
# no error in RGBA"). Implementing one for real takes it out of this list automatically.
COLOR_INDEX_NOOPS = {
    "glIndexd", "glIndexdv", "glIndexf", "glIndexfv", "glIndexi", "glIndexiv",
    "glIndexs", "glIndexsv", "glIndexub", "glIndexubv",
    "glIndexMask", "glClearIndex", "glIndexPointer", "glIndexPointerEXT",
}

ALIAS_MARK = "@@alias:"


class Func:
    def __init__(self, name, ret, params, header, group, alias):
        self.name = name
        self.ret = ret          # normalised C type text
        self.params = params    # list of (type, name or None)
        self.header = header    # "gl.h", "glext.h", "glu.h", "osmesa.h", "gl_compat*.h"
        self.group = group      # feature/extension block, or a section name
        self.alias = alias      # gl.xml alias target, or None

    @property
    def kind(self):
        if self.name.startswith("glu") and self.header == "glu.h":
            return "glu"
        if self.name.startswith("OSMesa"):
            return "osmesa"
        if self.name.startswith("gl_compat"):
            return "gl_compat"
        return "gl"


def split_params(text):
    text = " ".join(text.split())
    if text in ("", "void"):
        return []
    params = []
    for p in text.split(","):
        p = p.strip()
        m = re.match(r"^(.*?)([A-Za-z_]\w*)\s*$", p)
        # A parameter without a name ("GLenum") or whose last word is a type keyword.
        if not m or not m.group(1).strip() or m.group(1).strip() in ("const", "unsigned", "signed"):
            params.append((norm_type(p), None))
        else:
            params.append((norm_type(m.group(1)), m.group(2)))
    return params


DECL_RE = re.compile(
    r"GLAPI\s+([^;{}()]*?)\bGLAPIENTRY\s+(\w+)\s*\(([^;{}]*?)\)\s*;"
    r"(?:[ \t]*" + re.escape(ALIAS_MARK) + r"(\w+)@@)?")
BLOCK_RE = re.compile(r"#ifndef\s+(GL_\w+)\s*\n#define\s+\1\s+1\b")
SECTION_RE = re.compile(r"/\* ---- (.*?) -+ \*/")


def strip_comments(text):
    text = re.sub(r"/\*\s*alias of (\w+)\s*\*/", lambda m: ALIAS_MARK + m.group(1) + "@@", text)
    text = re.sub(r"/\*(?!\s*----).*?\*/", lambda m: "\n" * m.group(0).count("\n"), text,
                  flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    return text


def parse_header(path, header, default_group):
    """Returns the declared functions of one header, in declaration order."""
    with open(path, encoding="utf-8") as f:
        raw = f.read()
    text = strip_comments(raw)
    marks = []  # (offset, group)
    for m in BLOCK_RE.finditer(text):
        marks.append((m.start(), m.group(1)))
    for m in SECTION_RE.finditer(text):
        marks.append((m.start(), default_group + ": " + m.group(1)))
    marks.sort()
    funcs = []
    for m in DECL_RE.finditer(text):
        group = default_group
        for off, g in marks:
            if off < m.start():
                group = g
        funcs.append(Func(m.group(2), norm_type(m.group(1)), split_params(m.group(3)), header,
                          group, m.group(4)))
    return funcs


def declared_functions(include_dir):
    funcs = []
    for rel, header, group in (("GL/gl.h", "gl.h", "gl.h"), ("GL/glext.h", "glext.h", "glext.h"),
                               ("GL/glu.h", "glu.h", "GLU"), ("GL/osmesa.h", "osmesa.h", "OSMesa"),
                               ("gl_compat.h", "gl_compat.h", "gl_compat"),
                               ("gl_compat_texmap.h", "gl_compat_texmap.h", "gl_compat texmap")):
        path = os.path.join(include_dir, rel)
        if not os.path.exists(path):
            if header in ("gl.h", "glext.h", "glu.h"):
                raise SystemExit("gen_dispatch: missing %s" % path)
            continue
        for fn in parse_header(path, header, group):
            if header in ("osmesa.h", "gl_compat.h", "gl_compat_texmap.h") and \
                    not fn.name.startswith(("OSMesa", "gl_compat")):
                continue
            funcs.append(fn)
    seen = {}
    unique = []
    for fn in funcs:
        if fn.name in seen:
            continue  # a later redeclaration (never happens with our generated headers)
        seen[fn.name] = fn
        unique.append(fn)
    return unique


DEF_RE = re.compile(r"\bGLAPIENTRY\s+((?:gl|OSMesa)\w*)\s*\(")
# Looks like a definition of an entry point without GLAPIENTRY: warned about, not counted.
LOOSE_DEF_RE = re.compile(r"^[ \t]*(?:extern\s+\"C\"\s+)?(?:GLAPI\s+)?(?:const\s+)?[A-Za-z_]\w*"
                          r"[\s\*]+((?:gl[A-Z_]|glu[A-Z]|OSMesa[A-Z])\w*)\s*\(", re.M)


def after_parens_is_body(text, open_paren):
    depth = 0
    i = open_paren
    n = len(text)
    while i < n:
        c = text[i]
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
            if depth == 0:
                break
        i += 1
    j = i + 1
    while j < n:
        c = text[j]
        if c == "{":
            return True
        if c == ";" or c == "}":
            return False
        j += 1
    return False


def strip_code(text):
    """Removes comments and string/char literals, keeping line structure."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif c == '"' or c == "'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def scan_sources(dirs, declared_names):
    implemented = {}  # name -> "path:line"
    warnings = []
    for d in dirs:
        for root, subdirs, files in os.walk(d):
            subdirs.sort()
            for fname in sorted(files):
                if not fname.endswith(".cpp"):
                    continue
                path = os.path.join(root, fname)
                with open(path, encoding="utf-8", errors="replace") as f:
                    text = strip_code(f.read())
                found_here = set()
                for m in DEF_RE.finditer(text):
                    if after_parens_is_body(text, m.end() - 1):
                        name = m.group(1)
                        line = text.count("\n", 0, m.start()) + 1
                        if name in implemented:
                            warnings.append("%s:%d: %s is also defined at %s" %
                                            (path, line, name, implemented[name]))
                        implemented.setdefault(name, "%s:%d" % (path, line))
                        found_here.add(name)
                for m in LOOSE_DEF_RE.finditer(text):
                    name = m.group(1)
                    if name in found_here or name not in declared_names:
                        continue
                    prefix = text[text.rfind("\n", 0, m.start()) + 1:m.start(1)]
                    if "GLAPIENTRY" in prefix or "::" in prefix or "return" in prefix.split():
                        continue
                    if after_parens_is_body(text, m.end() - 1):
                        line = text.count("\n", 0, m.start(1)) + 1
                        warnings.append("%s:%d: %s looks defined without GLAPIENTRY; the "
                                        "generator ignores it and will define a stub" %
                                        (path, line, name))
    return implemented, warnings


CALL_RE = re.compile(r"\b([A-Za-z_]\w*)\s*\(")


def scan_tests(dirs):
    called = set()
    for d in dirs:
        if not os.path.isdir(d):
            continue
        for root, subdirs, files in os.walk(d):
            subdirs.sort()
            for fname in sorted(files):
                path = os.path.join(root, fname)
                try:
                    with open(path, encoding="utf-8", errors="replace") as f:
                        text = f.read()
                except OSError:
                    continue
                if "\0" in text[:4096]:
                    continue
                called.update(CALL_RE.findall(text))
    return called


def param_decl(ptype, pname):
    if pname is None:
        return ptype
    return ptype + pname if ptype.endswith("*") else ptype + " " + pname


def is_pointer(ctype):
    return ctype.endswith("*")


def zero_return(fn):
    if fn.ret == "void":
        return ""
    if is_pointer(fn.ret):
        return " return nullptr;"
    if fn.kind == "glu":
        if fn.ret == "GLint":
            return " return GLU_INVALID_OPERATION;"
        if fn.ret == "GLboolean":
            return " return GL_FALSE;"
    return " return 0;"


def signature(fn, named):
    if not fn.params:
        plist = "void"
    elif named:
        plist = ", ".join(param_decl(t, n or "p%d" % i) for i, (t, n) in enumerate(fn.params))
    else:
        plist = ", ".join(t for t, _n in fn.params)
    return "%s GLAPIENTRY %s(%s)" % (fn.ret, fn.name, plist)


def alias_classes(funcs):
    """Union of gl.xml alias edges: name -> class representative."""
    parent = {}

    def find(x):
        parent.setdefault(x, x)
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for fn in funcs:
        find(fn.name)
        if fn.alias:
            a, b = find(fn.name), find(fn.alias)
            if a != b:
                parent[max(a, b)] = min(a, b)
    return {fn.name: find(fn.name) for fn in funcs}


def forward_target(fn, by_name, implemented, classes):
    """The implemented function fn should forward to, or None."""
    if fn.kind != "gl":
        return None
    cands = [n for n, c in classes.items() if c == classes[fn.name] and n != fn.name
             and n in implemented and by_name[n].kind == "gl"
             and len(by_name[n].params) == len(fn.params)]
    if not cands:
        return None
    if fn.alias in cands:
        return fn.alias
    # Prefer the core name (the one others alias to), then the shortest, then by name.
    cands.sort(key=lambda n: (by_name[n].alias is not None, len(n), n))
    return cands[0]


def forwarder(fn, target):
    args = []
    for i, ((t, n), (tt, _tn)) in enumerate(zip(fn.params, target.params)):
        name = n or "p%d" % i
        args.append(name if t == tt else "(%s)%s" % (tt, name))
    call = "%s(%s)" % (target.name, ", ".join(args))
    if fn.ret == "void":
        body = " %s;" % call
    elif fn.ret == target.ret:
        body = " return %s;" % call
    else:
        body = " return (%s)%s;" % (fn.ret, call)
    return "%s {%s }" % (signature(fn, True), body)


def generate(funcs, implemented, include_dir):
    by_name = {fn.name: fn for fn in funcs}
    classes = alias_classes(funcs)
    status = {}
    stubs, forwards, noops = [], [], []
    for fn in funcs:
        if fn.name in implemented:
            status[fn.name] = ("implemented", None)
            continue
        if fn.kind in ("osmesa", "gl_compat"):
            status[fn.name] = ("missing", None)
            continue
        target = forward_target(fn, by_name, implemented, classes)
        if target:
            status[fn.name] = ("alias", target)
            forwards.append(forwarder(fn, by_name[target]))
        elif fn.kind == "gl" and fn.name in COLOR_INDEX_NOOPS:
            status[fn.name] = ("noop", None)
            noops.append("%s {%s }" % (signature(fn, False), zero_return(fn)))
        else:
            status[fn.name] = ("missing", None)
            call = "unimplementedGlu" if fn.kind == "glu" else "unimplemented"
            stubs.append("%s { gl_compat::%s(\"%s\");%s }" %
                         (signature(fn, False), call, fn.name, zero_return(fn)))
    table = sorted(n for n, (s, _t) in status.items() if s != "missing")
    # lookupProc's binary search uses strcmp: Python's str order is the same for ASCII names.
    assert all(n.isascii() for n in table) and len(set(table)) == len(table)

    out = []
    out.append("// Dispatch.cpp — generated by tools/gen_dispatch.py; do not edit.")
    out.append("// Stubs for declared but unimplemented entry points, alias forwarders, colour-index")
    out.append("// no-ops, and the name -> address table behind gl_compat::lookupProc.")
    out.append("#ifndef GL_GLEXT_PROTOTYPES")
    out.append("#define GL_GLEXT_PROTOTYPES 1")
    out.append("#endif")
    out.append("#include <GL/gl.h>")
    out.append("#include <GL/glext.h>")
    out.append("#include <GL/glu.h>")
    if os.path.exists(os.path.join(include_dir, "GL", "osmesa.h")):
        out.append("#include <GL/osmesa.h>")
    if os.path.exists(os.path.join(include_dir, "gl_compat.h")):
        out.append("#include <gl_compat.h>")
    if os.path.exists(os.path.join(include_dir, "gl_compat_texmap.h")):
        out.append("#include <gl_compat_texmap.h>")
    out.append("")
    out.append("#include <algorithm>")
    out.append("#include <array>")
    out.append("#include <cstring>")
    out.append("")
    out.append('#include "state/ProcTable.h"')
    out.append('#include "state/Unimplemented.h"')
    out.append("")
    out.append('extern "C" {')
    out.append("")
    out.append("// ---- Aliases of implemented functions (gl.xml <alias>): %d" % len(forwards))
    out += forwards
    out.append("")
    out.append("// ---- Colour-index calls, accepted silently in RGBA mode as Mesa does: %d" % len(noops))
    out += noops
    out.append("")
    out.append("// ---- Not implemented yet: %d" % len(stubs))
    out += stubs
    out.append("")
    out.append('}  // extern "C"')
    out.append("")
    out.append("namespace gl_compat {")
    out.append("namespace {")
    out.append("")
    out.append("struct ProcEntry {")
    out.append("  const char* name;")
    out.append("  void* address;")
    out.append("};")
    out.append("")
    out.append("// Sorted by strcmp order (ASCII), for binary search.")
    out.append("const std::array<ProcEntry, %d> kProcs = {{" % len(table))
    for n in table:
        out.append('    {"%s", reinterpret_cast<void*>(&%s)},' % (n, n))
    out.append("}};")
    out.append("")
    out.append("}  // namespace")
    out.append("")
    out.append("void* lookupProc(const char* name) {")
    out.append("  if (!name) return nullptr;")
    out.append("  auto it = std::lower_bound(kProcs.begin(), kProcs.end(), name,")
    out.append("                             [](const ProcEntry& e, const char* n) { return std::strcmp(e.name, n) < 0; });")
    out.append("  if (it != kProcs.end() && std::strcmp(it->name, name) == 0) return it->address;")
    out.append("  return nullptr;")
    out.append("}")
    out.append("")
    out.append("}  // namespace gl_compat")
    return "\n".join(out) + "\n", status


def coverage(funcs, status, called, klass=None):
    labels = []
    for fn in funcs:
        s, target = status[fn.name]
        if s == "implemented":
            label = "implemented, tested" if fn.name in called else "implemented, untested"
        elif s == "alias":
            label = "alias of %s" % target
        elif s == "noop":
            label = "no-op (colour index)"
        else:
            label = "missing"
        labels.append(label)

    def bucket(label):
        return "alias" if label.startswith("alias of") else label

    order = ["implemented, tested", "implemented, untested", "alias", "no-op (colour index)",
             "missing"]
    kinds = [("gl", "GL (gl.h, glext.h)"), ("glu", "GLU (glu.h)"), ("osmesa", "OSMesa (osmesa.h)"),
             ("gl_compat", "gl_compat extras (gl_compat.h, gl_compat_texmap.h)")]
    counts = {(k, b): 0 for k, _ in kinds for b in order}
    for fn, label in zip(funcs, labels):
        counts[(fn.kind, bucket(label))] += 1
    out = ["# Entry-point coverage", "",
           "Generated by `tools/gen_dispatch.py` at build time (`<build>/src/generated/coverage.md`);",
           "this copy is refreshed by running it by hand (command in the script's docstring).",
           "\"tested\" means a file under `tests/` or `conformance/cases/` calls the function.",
           "An alias forwards to the named implemented function; a missing GL function records",
           "GL_INVALID_OPERATION and prints one line; a missing GLU function returns",
           "GLU_INVALID_OPERATION or NULL.", ""]
    header = "| Status | " + " | ".join(title for _k, title in kinds) + " | All |"
    out.append(header)
    out.append("|" + "---|" * (len(kinds) + 2))
    for b in order:
        row = [counts[(k, b)] for k, _ in kinds]
        name = "alias of an implemented function" if b == "alias" else b
        out.append("| %s | %s | %d |" % (name, " | ".join(str(x) for x in row), sum(row)))
    tot = [sum(counts[(k, b)] for b in order) for k, _ in kinds]
    out.append("| **total** | %s | **%d** |" % (" | ".join("**%d**" % x for x in tot), sum(tot)))
    out.append("")
    if klass:
        out.append("The display-list column comes from `tools/list_commands.txt` (GL 1.5 §5.4): "
                   "\"compiled\" commands are")
        out.append("recorded inside glNewList/glEndList, \"executed immediately\" ones never are; "
                   "an alias follows its target.")
        out.append("")
        out.append("| Entry point | Declared in | Status | Display list |")
        out.append("|---|---|---|---|")
    else:
        out.append("| Entry point | Declared in | Status |")
        out.append("|---|---|---|")
    for fn, label in zip(funcs, labels):
        where = fn.group if fn.header not in ("gl.h", "glext.h") else "%s %s" % (fn.header, fn.group)
        if klass:
            dl = gen_lists.label(klass[fn.name]) if fn.name in klass else ""
            if status[fn.name][0] == "alias":
                dl = "as " + status[fn.name][1]
            out.append("| `%s` | %s | %s | %s |" % (fn.name, where, label, dl))
        else:
            out.append("| `%s` | %s | %s |" % (fn.name, where, label))
    return "\n".join(out) + "\n"


def write(path, text):
    d = os.path.dirname(path)
    if d:
        os.makedirs(d, exist_ok=True)
    try:
        with open(path, encoding="utf-8", newline="\n") as f:
            if f.read() == text:
                return  # unchanged: keep the time stamp (Ninja's restat skips the dependents)
    except OSError:
        pass
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)


def main():
    ap = argparse.ArgumentParser(description="Generate entry-point stubs, proc table, coverage.")
    ap.add_argument("--include", required=True, help="include/gl_compat")
    ap.add_argument("--sources", required=True, nargs="+", help="directories scanned for .cpp")
    ap.add_argument("--tests", default=[], nargs="*", help="directories scanned for calls")
    ap.add_argument("--out-cpp", required=True)
    ap.add_argument("--out-coverage", required=True)
    ap.add_argument("--list-table", help="tools/list_commands.txt: display-list classes")
    ap.add_argument("--dlist-sources", help="src/state/dlist: the hand-written custom handlers")
    args = ap.parse_args()

    funcs = declared_functions(args.include)
    declared = {fn.name for fn in funcs}
    implemented, warnings = scan_sources(args.sources, declared)
    for name in sorted(implemented):
        if name not in declared:
            warnings.append("%s: %s is defined but not declared in our public headers; not in "
                            "the proc table or coverage" % (implemented[name], name))
    for w in warnings:
        print("gen_dispatch: warning: " + w, file=sys.stderr)
    impl = {n for n in implemented if n in declared}
    cpp, status = generate(funcs, impl, args.include)
    called = scan_tests(args.tests)
    write(args.out_cpp, cpp)
    klass = None
    if args.list_table:
        table = gen_lists.load_table(args.list_table)
        handlers = gen_lists.scan_custom_handlers(args.dlist_sources or "")
        files, klass = gen_lists.generate(funcs, impl, table, handlers)
        out_dir = os.path.dirname(args.out_cpp)
        for name, text in files.items():
            write(os.path.join(out_dir, name), text)
        for fn in funcs:
            k = klass.get(fn.name)
            if fn.name in impl and k and k[0] == "none":
                print("gen_dispatch: warning: %s: %s; it executes at once inside a display list"
                      % (fn.name, k[1]), file=sys.stderr)
    write(args.out_coverage, coverage(funcs, status, called, klass))


if __name__ == "__main__":
    main()
