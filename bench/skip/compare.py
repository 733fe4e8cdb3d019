#!/usr/bin/env python3
"""Compare two runs' written results for bench/skip/run_skip.sh.

  compare.py dirs <dirA> <dirB>     every file under the two time directories: bitwise (cmp), else for
                                    ASCII OpenFOAM fields and particles.dump the max relative difference
  compare.py dump <a.dump> <b.dump> particles.dump: max |a - b| / max(|a|) per column over matched ids
Prints one line: "bitwise" or "max rel diff <x> (<what>)"; files present in one directory only are
named. Binary OpenFOAM fields that differ are reported as "differ (binary)".
"""
import filecmp
import os
import re
import sys


def dump_rows(path):
    rows, cols, on = {}, None, False
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM: ATOMS"):
                cols = line.split()[2:]
                on = True
                continue
            if line.startswith("ITEM:"):
                on = False
                continue
            if on and line.strip():
                v = line.split()
                rows[int(v[0])] = [float(x) for x in v]
    return cols, rows


def dump_diff(a, b, only=None):
    cols, ra = dump_rows(a)
    _, rb = dump_rows(b)
    if set(ra) != set(rb):
        return float("inf"), "particle ids differ"
    worst, what = 0.0, ""
    for k in range(2, len(cols)):
        if only and cols[k] not in only:
            continue
        scale = max(abs(r[k]) for r in ra.values()) or 1.0
        d = max(abs(ra[i][k] - rb[i][k]) for i in ra) / scale
        if d > worst:
            worst, what = d, cols[k]
    return worst, what


NUM = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def field_diff(a, b):
    with open(a, "rb") as f:
        ta = f.read()
    with open(b, "rb") as f:
        tb = f.read()
    if b"\0" in ta or b"\0" in tb:
        return None
    na = [float(x) for x in NUM.findall(ta.decode(errors="replace"))]
    nb = [float(x) for x in NUM.findall(tb.decode(errors="replace"))]
    if len(na) != len(nb):
        return float("inf")
    scale = max((abs(x) for x in na), default=1.0) or 1.0
    return max((abs(x - y) for x, y in zip(na, nb)), default=0.0) / scale


def dirs(a, b):
    fa = sorted(os.path.relpath(os.path.join(r, n), a) for r, _, ns in os.walk(a) for n in ns)
    fb = sorted(os.path.relpath(os.path.join(r, n), b) for r, _, ns in os.walk(b) for n in ns)
    only = sorted(set(fa) ^ set(fb))
    field, fieldWhat, dump, dumpWhat, binary = 0.0, "", None, "", []
    skip = {"uniform/time", "uniform/functionObjects/functionObjectProperties", "liggghts.restart"}
    for rel in sorted(set(fa) & set(fb)):
        pa, pb = os.path.join(a, rel), os.path.join(b, rel)
        if filecmp.cmp(pa, pb, shallow=False):
            continue
        if rel in skip:
            binary.append(rel)
        elif rel.endswith("particles.dump"):
            dump, col = dump_diff(pa, pb)
            dumpWhat = col
        else:
            d = field_diff(pa, pb)
            if d is None:
                binary.append(rel)
            elif d >= field:
                field, fieldWhat = d, rel
    if field == 0.0 and dump is None and not binary and not only:
        print("bitwise")
        return
    parts = ["fields " + ("bitwise" if field == 0.0 else "max rel diff %.2e (%s)" % (field, fieldWhat))]
    parts.append("particles.dump " + ("bitwise" if dump is None else "max rel diff %.2e (%s)" % (dump, dumpWhat)))
    if binary:
        parts.append("differ (binary): " + " ".join(binary))
    if only:
        parts.append("only in one: " + " ".join(only))
    print("; ".join(parts))


if __name__ == "__main__":
    if sys.argv[1] == "dirs":
        dirs(sys.argv[2], sys.argv[3])
    else:
        # positions and velocities separately (a collisional bed amplifies a perturbation in time)
        dx, cx = dump_diff(sys.argv[2], sys.argv[3], ("x", "y", "z"))
        dv, cv = dump_diff(sys.argv[2], sys.argv[3], ("vx", "vy", "vz"))
        print("bitwise" if dx == 0 and dv == 0 else
              "max rel diff positions %.2e (%s) velocities %.2e (%s)" % (dx, cx, dv, cv))
