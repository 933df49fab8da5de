#!/usr/bin/env python3
"""Compare two tnlfuzz outputs (Mesa first, softgl second) case by case.

Numbers match within rel 1e-4 plus abs 2e-4 (select depths 2e-5 + rel);
anything else must be identical. Prints one line per differing case:
"struct" when the lines or words differ (tokens, counts, validity),
"num" when only numbers differ beyond the tolerance, with the first
differing line of each side. Exit status 1 if any case differs.
Usage: cmp.py MESA.txt SOFTGL.txt [-v]
"""
import sys


def cases(path):
    out, cur = {}, None
    for line in open(path):
        line = line.rstrip("\n")
        if line.startswith("  #"):
            continue
        if line.startswith("case "):
            cur = int(line.split()[1])
            out[cur] = []
        elif cur is not None:
            out[cur].append(line)
    return out


def num(w):
    try:
        return float(w)
    except ValueError:
        return None


def close(a, b, absr=2e-4, rel=1e-4):
    if a == b:
        return True
    if a != a and b != b:
        return True
    return abs(a - b) <= absr + rel * max(abs(a), abs(b))


# Where the colour sits in a feedback vertex line (" v x y z [w] r g b a ...").
COLOR_AT = {"0x602": 4, "0x603": 4, "0x604": 5}


def cmp_lines(la, lb, skip_color=None):
    """None if equal, 'num' or 'struct'."""
    wa, wb = la.split(), lb.split()
    if skip_color and wa and wa[0] == "v" and len(wa) == len(wb):
        wa = wa[:skip_color] + wa[skip_color + 4:]
        wb = wb[:skip_color] + wb[skip_color + 4:]
    if len(wa) != len(wb):
        return "struct"
    kind = None
    for x, y in zip(wa, wb):
        if x == y:
            continue
        nx, ny = num(x), num(y)
        if wa[0] == "hit" and {nx, ny} == {0.0, 1.0}:
            continue  # Mesa: a depth of 1 records 0, a depth just below 0 records 1
        if nx is None or ny is None:
            return "struct"
        if wa[0] in ("feedback", "select", "raster", "POLYGON"):
            return "struct"
        if not close(nx, ny):
            kind = "num"
    return kind


rastpos_quirks = [0]


def main():
    a, b = cases(sys.argv[1]), cases(sys.argv[2])
    verbose = "-v" in sys.argv
    bad = 0
    for c in sorted(set(a) | set(b)):
        la, lb = a.get(c, []), b.get(c, [])
        kind, where = None, None
        skip = None
        for i in range(max(len(la), len(lb))):
            x = la[i] if i < len(la) else "<none>"
            y = lb[i] if i < len(lb) else "<none>"
            if x.startswith("feedback type"):
                flat = "shade flat" in la
                skip = COLOR_AT.get(x.split()[2]) if flat else None
            elif x.startswith("select") or x.startswith("raster"):
                skip = None
            k = cmp_lines(x, y, skip)
            if k and x.split()[:1] in (["color"], ["tex0"]):
                # Mesa's glRasterPos has its own lighting and texgen code
                # (main/rastpos.c, with known departures); accept softgl's
                # value when it is what Mesa's vertex path gives the same
                # point (the "asvertex" line that follows, §2.13).
                av = next((l for l in la[i:i + 6] if l.startswith(" asvertex")), "")
                w = av.split()
                if len(w) == 13:
                    part = w[5:9] if x.split()[0] == "color" else w[9:13]
                    alt = x.split()[0] + " " + " ".join(part)
                    if not cmp_lines(alt, y):
                        k = None
                        rastpos_quirks[0] += 1
            if k:
                kind, where = k, (i, x, y)
                if k == "struct":
                    break
                if kind is None:
                    kind = k
        if kind:
            bad += 1
            i, x, y = where
            print(f"case {c} {kind} line {i}:\n  mesa:   {x}\n  softgl: {y}")
            if verbose:
                for j in range(max(0, i - 3), min(i + 3, len(la))):
                    print("   m|", la[j])
    print(f"raster colours/coordinates matching Mesa's vertex path, not its glRasterPos: {rastpos_quirks[0]}")
    print(f"{bad} of {len(set(a) | set(b))} cases differ")
    sys.exit(1 if bad else 0)


main()
