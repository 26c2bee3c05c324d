"""tools/gen_lists.py — the display-list half of gen_dispatch.py (GL 1.5 §5.4).

From tools/list_commands.txt (its header explains the format and the rules for unlisted commands)
and the implemented entry points, it writes into the generated directory:

  ExecNames.h      force-included (-include) into the library's sources: declares, hidden, the
                   hand-written implementation of every wrapped command as gl_compat_exec_glFoo
                   and `#define glFoo gl_compat_exec_glFoo`, so the hand-written files stay as
                   they are and their internal calls skip the recorder (§5.4: only commands the
                   application issues are compiled). Sources compiled with
                   GL_COMPAT_PUBLIC_NAMES (src/glu, the generated files) keep the public names:
                   gluBuild2DMipmaps inside a list records its glTexImage2D calls.
  ListOps.h        the opcodes (one per wrapped command, plus `internal` ones) and an inline
                   recorder rec_glFoo(ListBuilder&, args) per compiled command; declarations of the
                   hand-written compile_/replay_ functions of the `custom` ones.
  ListWrappers.cpp the public glFoo: records while a list is compiling (and returns unless
                   GL_COMPILE_AND_EXECUTE), else calls gl_compat_exec_glFoo.
  ListReplay.cpp   dlist::replayStream: one switch over the opcodes calling the exec functions.
"""

import os
import re

CLASSES = ("compile", "immediate", "custom", "internal")
VEC_RE = re.compile(r"([1-4])(b|s|i|f|d|ub|us|ui)v(ARB|EXT|NV|MESA)?$")


def load_table(path):
    """name -> (class, {param: size spec}); raises SystemExit on a malformed line."""
    table = {}
    with open(path, encoding="utf-8") as f:
        for lineno, line in enumerate(f, 1):
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            words = line.split()
            if len(words) < 2 or words[1] not in CLASSES:
                raise SystemExit("%s:%d: expected `name class [param=size ...]`" % (path, lineno))
            sizes = {}
            for w in words[2:]:
                if "=" not in w:
                    raise SystemExit("%s:%d: bad size %r" % (path, lineno, w))
                p, s = w.split("=", 1)
                if not re.match(r"^(\d+|pname\(\w+\)|arg\(\w+\)|bytes\(\w+\))$", s):
                    raise SystemExit("%s:%d: bad size %r" % (path, lineno, s))
                sizes[p] = s
            table[words[0]] = (words[1], sizes)
    return table


CUSTOM_RE = re.compile(r"\b(compile|replay)_(\w+)\s*\([^;{}]*\)\s*\{")


def scan_custom_handlers(dlist_dir):
    """Names with both compile_<name> and replay_<name> defined (replay_ alone for internal)."""
    found = {"compile": set(), "replay": set()}
    if os.path.isdir(dlist_dir):
        for fname in sorted(os.listdir(dlist_dir)):
            if fname.endswith(".cpp"):
                with open(os.path.join(dlist_dir, fname), encoding="utf-8") as f:
                    for m in CUSTOM_RE.finditer(f.read()):
                        found[m.group(1)].add(m.group(2))
    return found


def pointee(ctype):
    t = ctype[:-1].strip() if ctype.endswith("*") else ctype
    t = re.sub(r"\bconst\b", "", t).strip()
    return "uint8_t" if t in ("void", "GLvoid") else t


def classify(fn, table, handlers):
    """(kind, detail) for a gl function: kind is compile / custom / immediate / none.

    compile: detail is a list per parameter, None for by-value, a size spec for a pointer.
    none: detail says why the command cannot be compiled yet."""
    entry = table.get(fn.name)
    cls, sizes = entry if entry else (None, {})
    if cls == "immediate":
        return "immediate", "§5.4"
    if cls is None and (re.match(r"^gl(Get|Is|Gen|Delete)[A-Z]", fn.name) or
                        re.search(r"Pointer(EXT|ARB)?$", fn.name) or fn.ret != "void"):
        return "immediate", "rule"
    if cls == "custom":
        if fn.name in handlers["compile"] and fn.name in handlers["replay"]:
            return "custom", None
        return "none", "custom compile code not written yet"
    if fn.ret != "void":
        return "none", "returns a value"
    names = [n for _t, n in fn.params]
    for p in sizes:
        if p not in names:
            raise SystemExit("gen_lists: %s has no parameter %r (tools/list_commands.txt)" %
                             (fn.name, p))
    ptrs = [i for i, (t, _n) in enumerate(fn.params) if t.endswith("*")]
    detail = [None] * len(fn.params)
    vec = VEC_RE.search(fn.name)
    for i in ptrs:
        t, n = fn.params[i]
        if t.count("*") != 1 or not t.startswith("const "):
            return "none", "pointer parameter %s is not a plain const pointer" % n
        spec = sizes.get(n)
        if spec is None and vec and i == ptrs[-1]:
            spec = vec.group(1)
        if spec is None and fn.name.endswith("v") and "pname" in names and len(ptrs) == 1:
            spec = "pname(pname)"
        if spec is None:
            return "none", "no size for pointer parameter %s in tools/list_commands.txt" % n
        detail[i] = spec
    return "compile", detail


def _arg_index(fn, pname):
    return [n for _t, n in fn.params].index(pname)


def _count_expr(fn, spec, i):
    """C++ (stored, padded) element counts for pointer parameter i."""
    if spec.isdigit():
        return spec, spec
    kind, p = re.match(r"^(\w+)\((\w+)\)$", spec).groups()
    a = "a%d" % _arg_index(fn, p)
    if kind == "pname":
        return "::gl_compat::dlist::pnameCount(%s)" % a, "16"
    if kind == "arg":
        return "(%s > 0 ? size_t(%s) : 0)" % (a, a), "0"
    return "(%s > 0 ? size_t(%s) : 0)" % (a, a), "0"  # bytes: uint8_t elements


def _plist(fn):
    if not fn.params:
        return "void"
    return ", ".join(("%s a%d" % (t, i)) if not t.endswith("*") else "%sa%d" % (t, i)
                     for i, (t, _n) in enumerate(fn.params))


def _args(fn):
    return ", ".join("a%d" % i for i in range(len(fn.params)))


def generate(funcs, implemented, table, handlers):
    """Returns ({file name: text}, {name: (kind, detail)}) for every gl function."""
    klass = {}
    for fn in funcs:
        if fn.kind == "gl":
            klass[fn.name] = classify(fn, table, handlers)
    wrapped = [fn for fn in funcs if fn.kind == "gl" and fn.name in implemented
               and klass[fn.name][0] in ("compile", "custom")]
    internal = sorted(n for n, (c, _s) in table.items() if c == "internal")
    for n in internal:
        if n not in handlers["replay"]:
            raise SystemExit("gen_lists: internal opcode %s needs replay_%s in src/state/dlist/"
                             % (n, n))
    files = {}

    # ---- ExecNames.h
    h = ["// ExecNames.h — generated by tools/gen_lists.py; do not edit.",
         "// Force-included into the library's sources: the hand-written entry points of the",
         "// commands display lists record are renamed gl_compat_exec_glFoo (hidden); the public",
         "// glFoo (ListWrappers.cpp) records or calls them.",
         "#pragma once",
         "#ifdef __cplusplus",
         "#include <GL/gl.h>",
         "#include <GL/glext.h>",
         "#include <GL/glu.h>",
         "#include <GL/osmesa.h>",
         "#include <gl_compat.h>",
         "#include <gl_compat_texmap.h>",
         "",
         'extern "C" {']
    for fn in wrapped:
        h.append('__attribute__((visibility("hidden"))) %s GLAPIENTRY gl_compat_exec_%s(%s);' %
                 (fn.ret, fn.name, _plist(fn)))
    h.append('}  // extern "C"')
    h.append("")
    h.append("#ifndef GL_COMPAT_PUBLIC_NAMES")
    h.append("// Every public header is in: a definition of a public entry point takes its default")
    h.append("// visibility from the header's declaration, an exec one stays hidden.")
    h.append("#undef GLAPI")
    h.append("#define GLAPI")
    for fn in wrapped:
        h.append("#define %s gl_compat_exec_%s" % (fn.name, fn.name))
    h.append("#endif  // GL_COMPAT_PUBLIC_NAMES")
    h.append("#endif  // __cplusplus")
    files["ExecNames.h"] = "\n".join(h) + "\n"

    # ---- ListOps.h
    o = ["// ListOps.h — generated by tools/gen_lists.py from tools/list_commands.txt; do not edit.",
         "// Display-list opcodes and the recorder of each compiled command (GL 1.5 §5.4).",
         "#pragma once",
         "#include <cstddef>",
         "#include <cstdint>",
         "",
         '#include "state/dlist/ListBuilder.h"',
         "",
         "namespace gl_compat::dlist {",
         "",
         "enum class Op : uint16_t {",
         "  End = 0,"]
    ops = [fn.name for fn in wrapped] + internal
    for n in ops:
        o.append("  %s," % n)
    o.append("  Count")
    o.append("};")
    o.append("")
    o.append("// Replays the commands of a stream; depth is the list nesting (GL_MAX_LIST_NESTING).")
    o.append("void replayStream(ListReader& r, int depth);")
    o.append("// Elements a pname-taking vector command reads (glLightfv, glTexEnvfv...).")
    o.append("size_t pnameCount(GLenum pname);")
    o.append("")
    for n in internal:
        o.append("void replay_%s(ListReader& r, int depth);" % n)
    for fn in wrapped:
        if klass[fn.name][0] == "custom":
            o.append("void compile_%s(ListBuilder& b%s);" %
                     (fn.name, "".join(", " + p for p in _plist(fn).split(", ")) if fn.params else ""))
            o.append("void replay_%s(ListReader& r, int depth);" % fn.name)
    o.append("")
    for fn in wrapped:
        kind, detail = klass[fn.name]
        if kind != "compile":
            continue
        body = ["  b.op(Op::%s);" % fn.name]
        for i, (t, _n) in enumerate(fn.params):
            if detail[i] is None:
                body.append("  b.put<%s>(a%d);" % (t, i))
            else:
                cnt, pad = _count_expr(fn, detail[i], i)
                body.append("  b.putArray<%s>(a%d, %s, %s);" % (pointee(t), i, cnt, pad)
                            if pointee(t) != "uint8_t" else
                            "  b.putArray<uint8_t>(static_cast<const uint8_t*>(a%d), %s, %s);" %
                            (i, cnt, pad))
        o.append("inline void rec_%s(ListBuilder& b%s) {" %
                 (fn.name, "".join(", " + p for p in _plist(fn).split(", ")) if fn.params else ""))
        o += body
        o.append("}")
    o.append("")
    o.append("}  // namespace gl_compat::dlist")
    files["ListOps.h"] = "\n".join(o) + "\n"

    # ---- ListWrappers.cpp
    w = ["// ListWrappers.cpp — generated by tools/gen_lists.py; do not edit.",
         "// The public entry point of every command a display list records: while a list is",
         "// compiling it appends the command to the list (§5.4) and returns, unless the list is",
         "// GL_COMPILE_AND_EXECUTE; otherwise it calls the hand-written gl_compat_exec_ function.",
         '#include "generated/ListOps.h"',
         '#include "state/dlist/ListBuilder.h"',
         "",
         'extern "C" {',
         ""]
    for fn in wrapped:
        kind, _d = klass[fn.name]
        rec = ("::gl_compat::dlist::rec_%s" if kind == "compile" else
               "::gl_compat::dlist::compile_%s") % fn.name
        args = _args(fn)
        w.append("void GLAPIENTRY %s(%s) {" % (fn.name, _plist(fn)))
        w.append("  if (::gl_compat::ListBuilder* lb = ::gl_compat::dlist::compilingList()) [[unlikely]] {")
        w.append("    %s(*lb%s);" % (rec, ", " + args if args else ""))
        w.append("    if (!lb->execute) return;")
        w.append("  }")
        w.append("  gl_compat_exec_%s(%s);" % (fn.name, args))
        w.append("}")
    w.append("")
    w.append('}  // extern "C"')
    files["ListWrappers.cpp"] = "\n".join(w) + "\n"

    # ---- ListReplay.cpp
    r = ["// ListReplay.cpp — generated by tools/gen_lists.py; do not edit.",
         "// Replay of a display list's command stream: one switch over the opcodes, calling the",
         "// hand-written implementations (their errors happen now, at execution: §5.4).",
         '#include "generated/ListOps.h"',
         "",
         "namespace gl_compat::dlist {",
         "",
         "void replayStream(ListReader& r, int depth) {",
         "  while (!r.atEnd()) {",
         "    switch (r.op<Op>()) {"]
    for fn in wrapped:
        kind, detail = klass[fn.name]
        if kind == "custom":
            r.append("      case Op::%s: replay_%s(r, depth); break;" % (fn.name, fn.name))
            continue
        reads = []
        for i, (t, _n) in enumerate(fn.params):
            if detail[i] is None:
                reads.append("const %s a%d = r.get<%s>();" % (t, i, t))
            else:
                pt = pointee(t)
                reads.append("%sa%d = r.getArray<%s>();" % (t, i, pt) if pt != "uint8_t" else
                             "%sa%d = r.getArray<uint8_t>();" % (t, i))
        r.append("      case Op::%s: {" % fn.name)
        for s in reads:
            r.append("        " + s)
        r.append("        gl_compat_exec_%s(%s);" % (fn.name, _args(fn)))
        r.append("        break;")
        r.append("      }")
    for n in internal:
        r.append("      case Op::%s: replay_%s(r, depth); break;" % (n, n))
    r.append("      default: return;  // Op::End, or a stream we did not write: stop")
    r.append("    }")
    r.append("  }")
    r.append("}")
    r.append("")
    r.append("}  // namespace gl_compat::dlist")
    files["ListReplay.cpp"] = "\n".join(r) + "\n"
    return files, klass


def label(klass_entry):
    kind, detail = klass_entry
    if kind == "compile":
        return "compiled"
    if kind == "custom":
        return "compiled (custom)"
    if kind == "immediate":
        return "executed immediately"
    return "not compiled: " + detail
