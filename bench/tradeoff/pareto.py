"""Shared parts of the run-time-against-error sweeps in bench/tradeoff (issue 9 §1): the --only check, a shell
step that stops the sweep on failure, errors against the reference, the recommended setting (the cheapest
within the tolerance on every quantity), the CSV table and the Pareto plot."""
import csv
import os
import subprocess
import sys


def setting(ref, name, knob, value, **changes):
    """One setting of a sweep: the reference's knob values with `changes`, named and described."""
    s = dict(ref, name=name, knob=knob, value=value)
    s.update(changes)
    return s


def check_only(only, names):
    """Stops with the known names if --only names a setting that does not exist."""
    for n in only:
        if n not in names:
            sys.exit(f"--only: unknown setting '{n}' (known: {', '.join(names)})")


def sh(cmd, cwd=None):
    """bash -c cmd; stops the sweep with the command's output if it fails; returns its stdout."""
    r = subprocess.run(["bash", "-c", cmd], cwd=cwd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"failed ({cwd}): {cmd}\n{r.stdout[-1500:]}{r.stderr[-1500:]}")
    return r.stdout


def write_csv(path, keys, rows):
    """The rows (dicts) as a CSV table with the columns keys (other entries left out)."""
    with open(path, "w") as f:
        w = csv.DictWriter(f, keys, extrasaction="ignore", lineterminator="\n")
        w.writeheader()
        w.writerows(rows)


def relative_errors(rows, ref, quantities, cost="cpu[s]"):
    """Adds err_<q> = |q - q_ref| / |q_ref|, err_max and speedup (ref cost / cost) to every row."""
    for r in rows:
        for q in quantities:
            key = "err_" + q.split("[")[0]
            r[key] = abs(r[q] - ref[q]) / abs(ref[q]) if ref[q] == ref[q] and ref[q] != 0 else float("nan")
        errs = [r["err_" + q.split("[")[0]] for q in quantities]
        r["err_max"] = max(errs) if all(e == e for e in errs) else float("nan")
        r["speedup"] = ref[cost] / r[cost]


def recommended(rows, tolerance=0.05, cost="cpu[s]"):
    """The cheapest row within tolerance of the reference on every quantity, or None."""
    ok = [r for r in rows if r["err_max"] <= tolerance]
    return min(ok, key=lambda r: r[cost]) if ok else None


def plot(rows, ref, best, label, path, xlabel, ylabel, title, cost="cpu[s]", tolerance=0.05):
    """Cost (log x) against the largest error in % (y) of every row but the reference; None without matplotlib."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("no matplotlib: no Pareto plot")
        return None
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for r in rows:
        if r is ref:
            continue
        ax.plot(r[cost], 100 * r["err_max"], "o", color="C0")
        ax.annotate(label(r), (r[cost], 100 * r["err_max"]), fontsize=7, xytext=(4, 2), textcoords="offset points")
    if best:
        ax.plot(best[cost], 100 * best["err_max"], "*", ms=14, color="C3", label="recommended")
    ax.axhline(100 * tolerance, color="grey", ls="--", lw=0.8)
    ax.set_xscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    ax.grid(True, alpha=0.3)
    if best:
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return os.path.abspath(path)
