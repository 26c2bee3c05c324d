"""tools/glspec.py — reads Khronos's gl.xml and says which GL features, extensions, enums and
commands gl_compat's public headers declare. Used by gen_gl_headers.py (which writes gl.h and
glext.h from it); gen_dispatch.py does not need gl.xml: it parses the generated headers.

Only facts (names, signatures, values) come from gl.xml; the header text is our own.
"""

import xml.etree.ElementTree as ET

DEFAULT_GL_XML = "/usr/share/khronos-api/gl.xml"

# Blocks of gl.h, in order. (name, kind, emit PFN typedefs). Prototypes are unconditional in
# gl.h, as in Mesa's gl.h: 1.0-1.3, the ARB_imaging subset and ARB_multitexture. Mesa's gl.h
# has no PFN typedefs for 1.0/1.1; we follow it (a program that defines them itself would
# otherwise collide in C99).
GL_H_BLOCKS = [
    ("GL_VERSION_1_0", "feature", False),
    ("GL_VERSION_1_1", "feature", False),
    ("GL_VERSION_1_2", "feature", True),
    ("GL_ARB_imaging", "extension", True),
    ("GL_VERSION_1_3", "feature", True),
    ("GL_ARB_multitexture", "extension", True),
]

# Extensions gl_compat will eventually advertise (besides those already in gl.h).
GLEXT_EXTENSIONS = [
    "GL_ARB_multitexture", "GL_ARB_transpose_matrix", "GL_ARB_multisample",
    "GL_ARB_texture_env_add", "GL_ARB_texture_env_combine", "GL_ARB_texture_env_crossbar",
    "GL_ARB_texture_env_dot3", "GL_ARB_texture_cube_map", "GL_ARB_texture_border_clamp",
    "GL_ARB_texture_mirrored_repeat", "GL_ARB_texture_non_power_of_two",
    "GL_ARB_texture_compression", "GL_ARB_depth_texture", "GL_ARB_shadow",
    "GL_ARB_point_parameters", "GL_ARB_window_pos", "GL_ARB_vertex_buffer_object",
    "GL_ARB_imaging", "GL_ARB_point_sprite", "GL_ARB_occlusion_query",
    "GL_EXT_abgr", "GL_EXT_bgra", "GL_EXT_blend_color", "GL_EXT_blend_minmax",
    "GL_EXT_blend_subtract", "GL_EXT_blend_func_separate", "GL_EXT_compiled_vertex_array",
    "GL_EXT_copy_texture", "GL_EXT_draw_range_elements", "GL_EXT_fog_coord",
    "GL_EXT_multi_draw_arrays", "GL_EXT_packed_pixels", "GL_EXT_point_parameters",
    "GL_EXT_polygon_offset", "GL_EXT_rescale_normal", "GL_EXT_secondary_color",
    "GL_EXT_separate_specular_color", "GL_EXT_shadow_funcs", "GL_EXT_stencil_wrap",
    "GL_EXT_subtexture", "GL_EXT_texture", "GL_EXT_texture3D", "GL_EXT_texture_cube_map",
    "GL_EXT_texture_edge_clamp", "GL_EXT_texture_env_add", "GL_EXT_texture_env_combine",
    "GL_EXT_texture_env_dot3", "GL_EXT_texture_filter_anisotropic", "GL_EXT_texture_lod_bias",
    "GL_EXT_texture_object", "GL_EXT_vertex_array",
    "GL_IBM_texture_mirrored_repeat", "GL_NV_blend_square", "GL_NV_texgen_reflection",
    "GL_SGIS_generate_mipmap", "GL_SGIS_texture_edge_clamp", "GL_SGIS_texture_lod",
]

GLEXT_FEATURES = ["GL_VERSION_1_4", "GL_VERSION_1_5"]

# Names legacy code uses that gl.xml no longer has (Mesa's gl.h still defines them).
EXTRA_ENUMS = {
    "GL_VERSION_1_1": [("GL_ALL_CLIENT_ATTRIB_BITS", "0xFFFFFFFF")],
}

# Types, written as the header writes them. Plain C types (no <KHR/khrplatform.h>), chosen to
# be the same C types khrplatform.h picks on Linux, so code mixing headers sees no conflict.
TYPE_DEFS = [
    ("GLenum", "typedef unsigned int GLenum;"),
    ("GLboolean", "typedef unsigned char GLboolean;"),
    ("GLbitfield", "typedef unsigned int GLbitfield;"),
    ("GLvoid", "typedef void GLvoid;"),
    ("GLbyte", "typedef signed char GLbyte;"),
    ("GLshort", "typedef short GLshort;"),
    ("GLint", "typedef int GLint;"),
    ("GLubyte", "typedef unsigned char GLubyte;"),
    ("GLushort", "typedef unsigned short GLushort;"),
    ("GLuint", "typedef unsigned int GLuint;"),
    ("GLsizei", "typedef int GLsizei;"),
    ("GLfloat", "typedef float GLfloat;"),
    ("GLclampf", "typedef float GLclampf;"),
    ("GLdouble", "typedef double GLdouble;"),
    ("GLclampd", "typedef double GLclampd;"),
    ("GLchar", "typedef char GLchar;"),
    ("GLcharARB", "typedef char GLcharARB;"),
    ("GLhalf", "typedef unsigned short GLhalf;"),
    ("GLhalfARB", "typedef unsigned short GLhalfARB;"),
    # khronos_intptr_t / khronos_ssize_t are 'signed long int' on every Linux ABI.
    ("GLintptr", "typedef long GLintptr;"),
    ("GLsizeiptr", "typedef long GLsizeiptr;"),
    ("GLintptrARB", "typedef long GLintptrARB;"),
    ("GLsizeiptrARB", "typedef long GLsizeiptrARB;"),
]
TYPE_NAMES = {n for n, _ in TYPE_DEFS}


class Command:
    def __init__(self, name, ret, params, alias):
        self.name = name
        self.ret = ret            # C return type text, e.g. "void", "const GLubyte *"
        self.params = params      # list of (type text, param name)
        self.alias = alias        # gl.xml <alias name=...> or None
        self.ptypes = set()       # GL type names used

    def param_list(self):
        if not self.params:
            return "void"
        return ", ".join(join_decl(t, n) for t, n in self.params)


def join_decl(ctype, name):
    """'const GLfloat *' + 'v' -> 'const GLfloat *v'; 'GLenum' + 'mode' -> 'GLenum mode'."""
    ctype = " ".join(ctype.split())
    if ctype.endswith("*"):
        return ctype + name
    return ctype + " " + name


def norm_type(text):
    """Canonical spelling of a C type: 'const GLubyte *', 'void **', 'const void *const *'."""
    toks = text.replace("*", " * ").split()
    out = ""
    for i, t in enumerate(toks):
        if i == 0:
            out = t
        elif t == "*":
            out += "*" if toks[i - 1] == "*" else " *"
        elif toks[i - 1] == "*":
            out += t
        else:
            out += " " + t
    return out


def _api_ok(elem):
    api = elem.get("api")
    return api is None or api == "gl"


def _profile_ok(elem):
    # Compatibility profile: everything but core-only requirements.
    return elem.get("profile") in (None, "compatibility", "common")


class Registry:
    def __init__(self, path=DEFAULT_GL_XML):
        self.root = ET.parse(path).getroot()
        self.enums = {}      # name -> value text (api gl)
        self.commands = {}   # name -> Command
        self._read_enums()
        self._read_commands()

    def _read_enums(self):
        for enums in self.root.findall("enums"):
            for e in enums.findall("enum"):
                if not _api_ok(e):
                    continue
                val = e.get("value")
                t = e.get("type")
                if t:
                    val += t
                self.enums[e.get("name")] = val

    def _read_commands(self):
        for cmds in self.root.findall("commands"):
            for c in cmds.findall("command"):
                proto = c.find("proto")
                name = proto.find("name").text
                # The tail of <name> is never part of the type; text before <name> is.
                ret_parts = [proto.text or ""]
                for x in proto:
                    if x.tag == "name":
                        break
                    ret_parts.append((x.text or "") + (x.tail or ""))
                ret = norm_type("".join(ret_parts))
                cmd_types = set()
                for x in proto.iter("ptype"):
                    cmd_types.add(x.text)
                params = []
                for p in c.findall("param"):
                    parts = [p.text or ""]
                    pname = None
                    for x in p:
                        if x.tag == "name":
                            pname = x.text
                            break
                        parts.append((x.text or "") + (x.tail or ""))
                        if x.tag == "ptype":
                            cmd_types.add(x.text)
                    params.append((norm_type("".join(parts)), pname))
                alias = c.find("alias")
                cmd = Command(name, ret, params, alias.get("name") if alias is not None else None)
                cmd.ptypes = cmd_types
                self.commands[name] = cmd

    def find_block(self, name):
        """Returns (enum names, command names) required by a feature or extension, in
        document order, compatibility profile, api gl; or None if absent."""
        for f in self.root.findall("feature"):
            if f.get("api") == "gl" and f.get("name") == name:
                return self._collect(f)
        for ext in self.root.iter("extension"):
            if ext.get("name") == name:
                sup = ext.get("supported", "").split("|")
                if "gl" not in sup:
                    return None
                return self._collect(ext)
        return None

    def _collect(self, elem):
        enums, cmds = [], []
        for req in elem.findall("require"):
            if not _api_ok(req) or not _profile_ok(req):
                continue
            for x in req:
                n = x.get("name")
                if x.tag == "enum" and n not in enums:
                    enums.append(n)
                elif x.tag == "command" and n not in cmds:
                    cmds.append(n)
        return enums, cmds

    def extension_order(self):
        return [e.get("name") for e in self.root.iter("extension")]


def select(reg):
    """The exact content of gl.h and glext.h: two lists of blocks
    (name, enums, commands, emit_pfn, prototypes_unconditional). A command appears in the
    first block that requires it only (as in Khronos's headers); enums are repeated in every
    block that needs them (identical macro redefinitions are legal C). Also returns the list
    of requested extensions missing from gl.xml."""
    seen_cmds = set()
    missing = []

    def block(name, pfn):
        found = reg.find_block(name)
        if found is None:
            missing.append(name)
            return None
        enums, cmds = found
        mine = [c for c in cmds if c not in seen_cmds]
        seen_cmds.update(mine)
        for e in enums:
            if e not in reg.enums:
                raise SystemExit("gl.xml: enum %s of %s has no value" % (e, name))
        for extra, value in EXTRA_ENUMS.get(name, []):
            reg.enums.setdefault(extra, value)
            enums = enums + [extra]
        return (name, enums, mine, pfn)

    gl_blocks = []
    for name, _kind, pfn in GL_H_BLOCKS:
        b = block(name, pfn)
        if b:
            gl_blocks.append(b)
    in_gl_h = {n for n, _k, _p in GL_H_BLOCKS}
    ext_blocks = []
    for name in GLEXT_FEATURES:
        b = block(name, True)
        if b:
            ext_blocks.append(b)
    order = {n: i for i, n in enumerate(reg.extension_order())}
    wanted = [e for e in GLEXT_EXTENSIONS if e not in in_gl_h]
    for name in sorted(wanted, key=lambda n: (order.get(n, 1 << 30), n)):
        b = block(name, True)
        if b:
            ext_blocks.append(b)
    return gl_blocks, ext_blocks, missing
