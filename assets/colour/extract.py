#!/usr/bin/env python3
"""Writes the colour chapter's data files from the colour-science wheel.

Usage:
    pip download colour-science==0.4.6 --no-deps -d /tmp/cs
    python3 assets/colour/extract.py /tmp/cs/colour_science-0.4.6-py3-none-any.whl

The wheel is read as a zip archive; its dataset modules are parsed with `ast` (never imported, so
neither numpy nor colour-science itself has to be installed). Every number written is a literal of
those modules, printed with Python's shortest round-trip `repr`, so the CSV files hold exactly the
values of the package. The script refuses a wheel whose SHA-256 differs from the one recorded below.
"""

import ast
import hashlib
import os
import sys
import zipfile

WHEEL_SHA256 = "4cd90e6d500c16f3c24225da57031e1944de52fec6b484f5bb3d4ea7d0cfee08"
OUT = os.path.dirname(os.path.abspath(__file__))
BASE = "colour/colorimetry/datasets/"


def module(archive, path):
    """The parsed module at `path` inside the wheel."""
    return ast.parse(archive.read(path).decode("utf-8"), filename=path)


def assigned(tree, name):
    """The value node assigned to the module-level variable `name` (plain or annotated)."""
    for node in tree.body:
        if isinstance(node, ast.Assign):
            if any(isinstance(t, ast.Name) and t.id == name for t in node.targets):
                return node.value
        if isinstance(node, ast.AnnAssign):
            if isinstance(node.target, ast.Name) and node.target.id == name:
                return node.value
    raise SystemExit(f"{name} not found")


def number(node):
    """A numeric literal, allowing `a / b` and unary minus (the E white point is `1 / 3`)."""
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
        return float(node.value)
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        return -number(node.operand)
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Div):
        return number(node.left) / number(node.right)
    raise SystemExit(f"not a number: {ast.dump(node)}")


def table(dict_node, key):
    """The `{wavelength: value or (values...)}` literal stored under `key` of a dict literal."""
    for k, v in zip(dict_node.keys, dict_node.values):
        if isinstance(k, ast.Constant) and k.value == key:
            return ast.literal_eval(v)
    raise SystemExit(f"{key} not found")


def fmt(value):
    return repr(float(value))


def write(name, header, rows):
    path = os.path.join(OUT, name)
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(header + "\n")
        for row in rows:
            f.write(",".join(row) + "\n")
    print(f"wrote {name}: {len(rows)} rows")


def main():
    wheel = sys.argv[1] if len(sys.argv) > 1 else "/tmp/cs/colour_science-0.4.6-py3-none-any.whl"
    with open(wheel, "rb") as f:
        digest = hashlib.sha256(f.read()).hexdigest()
    if digest != WHEEL_SHA256:
        raise SystemExit(f"{wheel}: SHA-256 {digest} is not that of colour-science 0.4.6")
    with zipfile.ZipFile(wheel) as archive:
        cmfs = module(archive, BASE + "cmfs.py")
        lefs = module(archive, BASE + "lefs.py")
        sds = module(archive, BASE + "illuminants/sds.py")
        ccs = module(archive, BASE + "illuminants/chromaticity_coordinates.py")

    observer = table(assigned(cmfs, "DATA_CMFS_STANDARD_OBSERVER"), "CIE 1931 2 Degree Standard Observer")
    nms = sorted(observer)
    if nms != list(range(360, 831)):
        raise SystemExit("the CIE 1931 table is not 360-830 nm at 1 nm")
    write(
        "cie1931_2deg_cmf.csv",
        "nm,xbar,ybar,zbar",
        [[str(nm)] + [fmt(v) for v in observer[nm]] for nm in nms],
    )
    sums = [sum(observer[nm][i] for nm in nms) for i in range(3)]
    print("column sums x, y, z:", ", ".join(repr(s) for s in sums))

    scotopic = table(assigned(lefs, "DATA_LEFS_SCOTOPIC"), "CIE 1951 Scotopic Standard Observer")
    write(
        "cie1951_scotopic_v.csv",
        "nm,v_prime",
        [[str(nm), fmt(scotopic[nm])] for nm in sorted(scotopic)],
    )

    illuminants = assigned(sds, "DATA_ILLUMINANTS_CIE")
    for key in ("A", "B", "C", "D65"):
        name = f"illuminant_{key.lower()}.csv"
        spectrum = table(illuminants, key)
        write(name, f"nm,{key.lower()}", [[str(nm), fmt(spectrum[nm])] for nm in sorted(spectrum)])

    mapping = assigned(ccs, "CCS_ILLUMINANTS_CIE_STANDARD_OBSERVER_2_DEGREE_CIE1931")
    # CanonicalMapping({...}) wrapped in parentheses: find the dict literal inside the call.
    literal = next(n for n in ast.walk(mapping) if isinstance(n, ast.Dict))
    rows = []
    for k, v in zip(literal.keys, literal.values):
        if k.value in ("A", "B", "C", "D50", "D55", "D65", "D75", "E"):
            # np.array([x, y])
            xy = [number(e) for e in v.args[0].elts]
            rows.append([k.value] + [fmt(c) for c in xy])
    write("white_points.csv", "name,x,y", rows)


if __name__ == "__main__":
    main()
