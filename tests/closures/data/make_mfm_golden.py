#!/usr/bin/env python3
"""Copy the MFM/TFM golden numbers of the shared reference into tests/closures/data/mfm_golden.csv.

Source: /work/shared/reference/mfm/golden_values.json, written by mfm/mfm_extra.py (the Python reference
implementation of mfm-closures.md). CI has no ../shared, so the CSV is committed; rerun this script
(`/usr/bin/python3 tests/closures/data/make_mfm_golden.py [path/to/golden_values.json]`) only when the
reference changes, and review the diff.

Columns: case,quantity,i,j,value,source. i, j are 0-based species indices; -1 where not applicable
(scalars have i = j = -1, vectors j = -1). Values are written with repr() (17 significant digits).
"""
import csv
import json
import os
import sys

DEFAULT = "/work/shared/reference/mfm/golden_values.json"
CASES = {
    "binary_1.5_2.5mm_50_50_eps0.4_emax0.60": "binary",
    "ternary_1.5_2.5_3.5mm_equal_eps0.45_emax0.60": "ternary",
    "mono_1.5mm_eps0.4_emax0.60": "mono",
    "tfm_1.5mm_eps0.4_emax0.60": "tfm",
}
SKIP = {"cc"}  # Chapman-Cowling-normalised Sonine coefficients: not part of the C++ API


def rows_of(case, key, value, source):
    if isinstance(value, list) and value and isinstance(value[0], list):
        for i, row in enumerate(value):
            for j, v in enumerate(row):
                yield [case, key, i, j, repr(float(v)), source]
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield [case, key, i, -1, repr(float(v)), source]
    else:
        yield [case, key, -1, -1, repr(float(value)), source]


def main():
    src = sys.argv[1] if len(sys.argv) > 1 else DEFAULT
    with open(src) as f:
        golden = json.load(f)
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "mfm_golden.csv")
    with open(out, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["case", "quantity", "i", "j", "value", "source"])
        for long_name, case in CASES.items():
            source = "shared/reference/mfm/golden_values.json[%s] (mfm_extra.py)" % long_name
            for key, value in golden[long_name].items():
                if key in SKIP:
                    continue
                for r in rows_of(case, key, value, source):
                    w.writerow(r)
    print("wrote", out)


if __name__ == "__main__":
    main()
