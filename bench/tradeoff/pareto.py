"""Shared output of the run-time-against-error sweeps in bench/tradeoff (issue 9 §1): errors against the
reference, the recommended setting (the cheapest within the tolerance on every quantity) and the Pareto plot."""
import os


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
