"""Counts the calls whose errors or return values differ between Mesa and
softgl in errfuzz outputs (OUT/m<seed>.txt, OUT/s<seed>.txt), grouped by
function and (Mesa's, softgl's) result, with the first example of each.
State lines (indented) are left out: after the first difference in state
the two runs may diverge, so look at each seed's first difference too."""
import collections
import sys

out, seeds = sys.argv[1], sys.argv[2:]
count, first = collections.Counter(), {}
for s in seeds:
    calls = lambda f: [l for l in open(f"{out}/{f}{s}.txt") if l[:1].isdigit()]
    for a, b in zip(calls("m"), calls("s")):
        if a == b or "->" not in a or "->" not in b:
            continue
        da, ra = a.rsplit("->", 1)
        db, rb = b.rsplit("->", 1)
        fn = da.split()[1]
        key = (fn, ra.strip(), rb.strip()) if da == db else (fn, "value", "")
        count[key] += 1
        first.setdefault(key, (s, a.strip()[:200], b.strip()[:200]))
for k, v in count.most_common():
    s, a, b = first[k]
    print(f"{v:4} {k[0]} mesa {k[1]} softgl {k[2]} (seed {s})\n     M {a}\n     S {b}")
