#!/usr/bin/python3
"""ctest capi.ctypes_layout: the addon's ctypes binding (blender_addon/lucent/
capi.py) describes exactly the C ABI of capi/include/lucent.h.

Three sources must agree:
- the header, parsed here: every typedef struct's fields in order, the enum
  constants, the version and every LUCENT_API function with its parameter count;
- the C compiler: abi_layout (tests/capi/abi_layout.c, strict C99) prints
  sizeof, offsetof and the size of every field; it must list every field the
  header declares and no other;
- ctypes under this Python: each Structure's _fields_ (names and order), every
  field's offset and size and the struct's sizeof; each enum constant's value
  (LUCENT_OK -> capi.OK, LUCENT_LIGHT_DISK -> capi.LIGHT_DISK); FUNCTIONS holds
  every exported function (not the header's inline ones, nor the 0.2 symbols
  only the library declares) with as many argtypes as parameters.

  check_ctypes_layout.py --layout build/tests/capi_abi_layout \\
      --header capi/include/lucent.h --addon blender_addon
"""

import argparse
import ctypes
import re
import subprocess
import sys


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def public_part(text):
    """The header as a caller sees it: the LUCENT_BUILDING_LIBRARY-only branch removed."""
    return re.sub(r"#ifndef LUCENT_BUILDING_LIBRARY(.*?)#else.*?#endif", r"\1", text, flags=re.S)


def header_structs(text):
    """{struct name: [field names in order]} of every `typedef struct X { ... } X;`."""
    out = {}
    for m in re.finditer(r"typedef\s+struct\s+(\w+)\s*\{(.*?)\}\s*(\w+)\s*;", text, flags=re.S):
        name, body, alias = m.groups()
        if name != alias:
            raise SystemExit("header: struct %s is typedef'd as %s" % (name, alias))
        fields = []
        for decl in body.split(";"):
            decl = " ".join(decl.split())
            if not decl:
                continue
            for part in decl.split(","):
                fm = re.search(r"(\w+)\s*(\[[^\]]*\])?\s*$", part)
                if not fm:
                    raise SystemExit("header: cannot read the declaration %r of %s" % (decl, name))
                fields.append(fm.group(1))
        out[name] = fields
    return out


def header_enums(text):
    """{constant: value} of every enum constant written as NAME = number."""
    out = {}
    for m in re.finditer(r"typedef\s+enum\s+\w+\s*\{(.*?)\}", text, flags=re.S):
        for cm in re.finditer(r"(LUCENT_\w+)\s*=\s*(\d+)", m.group(1)):
            out[cm.group(1)] = int(cm.group(2))
    return out


def header_functions(text):
    """{function: parameter count} of every LUCENT_API declaration."""
    out = {}
    for m in re.finditer(r"(?m)^LUCENT_API\s+[^;{]*?\b(lucent_\w+)\s*\(([^;]*?)\)\s*;", text, flags=re.S):
        params = " ".join(m.group(2).split())
        out[m.group(1)] = 0 if params in ("", "void") else params.count(",") + 1
    return out


def compiled_layout(exe):
    """({struct: sizeof}, {struct: [(field, offset, size)]}) printed by abi_layout."""
    out = subprocess.run([exe], capture_output=True, text=True, check=True).stdout
    sizes, fields = {}, {}
    for line in out.splitlines():
        words = line.split()
        if len(words) == 3 and words[1] == "sizeof":
            sizes[words[0]] = int(words[2])
            fields.setdefault(words[0], [])
        elif len(words) == 3:
            struct, field = words[0].split(".")
            fields.setdefault(struct, []).append((field, int(words[1]), int(words[2])))
        else:
            raise SystemExit("abi_layout printed %r" % line)
    return sizes, fields


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--layout", required=True, help="the built abi_layout program")
    ap.add_argument("--header", required=True, help="capi/include/lucent.h")
    ap.add_argument("--addon", required=True, help="blender_addon (the folder holding lucent/)")
    args = ap.parse_args()
    sys.path.insert(0, args.addon)
    from lucent import capi  # noqa: E402 (pure Python, no bpy)

    raw = open(args.header).read()
    text = public_part(strip_comments(raw))
    structs = header_structs(text)
    sizes, compiled = compiled_layout(args.layout)
    problems = []

    def problem(msg):
        problems.append(msg)
        print("MISMATCH: %s" % msg)

    if not structs:
        problem("no struct found in the header")
    for name, fields in structs.items():
        c_fields = compiled.get(name)
        if c_fields is None:
            problem("%s: not printed by abi_layout.c (add it there)" % name)
            continue
        if [f for f, _, _ in c_fields] != fields:
            problem("%s: abi_layout.c prints fields %s, the header declares %s"
                    % (name, [f for f, _, _ in c_fields], fields))
            continue
        cls = getattr(capi, name, None)
        if cls is None or not issubclass(cls, ctypes.Structure):
            problem("%s: no ctypes Structure of that name in capi.py" % name)
            continue
        py_fields = [f[0] for f in cls._fields_]
        if py_fields != fields:
            problem("%s: capi.py has fields %s, the header %s" % (name, py_fields, fields))
            continue
        before = len(problems)
        for field, offset, size in c_fields:
            d = getattr(cls, field)
            if (d.offset, d.size) != (offset, size):
                problem("%s.%s: C offset %d size %d, ctypes offset %d size %d"
                        % (name, field, offset, size, d.offset, d.size))
        if ctypes.sizeof(cls) != sizes[name]:
            problem("%s: C sizeof %d, ctypes sizeof %d" % (name, sizes[name], ctypes.sizeof(cls)))
        if ctypes.alignment(cls) > 8 or sizes[name] % ctypes.alignment(cls):
            problem("%s: odd alignment %d" % (name, ctypes.alignment(cls)))
        if len(problems) == before:
            print("ok: %s, %d fields, sizeof %d, offsets and sizes equal" % (name, len(fields), sizes[name]))
    for name in compiled:
        if name not in structs:
            problem("abi_layout.c prints %s, which the header does not declare" % name)

    enums = header_enums(text)
    for const, value in enums.items():
        py = const[len("LUCENT_"):]
        if getattr(capi, py, None) != value:
            problem("%s = %d in the header, capi.%s = %r" % (const, value, py, getattr(capi, py, None)))
    print("ok: %d enum constants" % len(enums))
    for part in ("MAJOR", "MINOR", "PATCH"):
        m = re.search(r"#define LUCENT_VERSION_%s (\d+)" % part, text)
        if not m or int(m.group(1)) != getattr(capi, "VERSION_" + part):
            problem("LUCENT_VERSION_%s differs from capi.VERSION_%s" % (part, part))

    functions = header_functions(text)
    for fn, nparams in functions.items():
        if fn not in capi.FUNCTIONS:
            problem("%s is in the header but not in capi.FUNCTIONS" % fn)
        elif len(capi.FUNCTIONS[fn][1]) != nparams:
            problem("%s: %d parameters in the header, %d argtypes in capi.py"
                    % (fn, nparams, len(capi.FUNCTIONS[fn][1])))
    for fn in capi.FUNCTIONS:
        if fn not in functions:
            problem("capi.FUNCTIONS has %s, which the header does not export" % fn)
    print("ok: %d functions" % len(functions))

    if problems:
        print("FAIL: %d mismatches between lucent.h, the C compiler and capi.py" % len(problems))
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
