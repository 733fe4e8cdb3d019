#!/usr/bin/env python3
"""Bad-input table of denseBed (issue #10 "Reliability", part 1): runs every row of cases.tsv and prints
a markdown table of the outcomes, then PASS or FAIL.

A row passes when the tool exits with a non-zero status that is neither a signal (a crash, e.g. 139) nor
the timeout, and its output (stdout + stderr) matches the row's regex. "xfail:" rows are known defects:
they count as such while the tool accepts the input (exit 0), and fail the table once the tool rejects it
(XPASS: make the row a normal one) or if it crashes. Rows whose tool is not built are listed as skipped.

Usage: run_bad_input.py <build/bin> [--only id,id,...] [--skip-tools t,t] [--markdown out.md]
                        [--update-doc docs/stability.md]
"""
import argparse
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TESTS = os.path.dirname(HERE)
TIMEOUT = {"denseDemFoam": 120, "denseTfmFoam": 120, "denseMfmFoam": 120, "denseLiggghts": 30, "denseBed": 30}
BEGIN, END = "<!-- badInput table: begin (tests/badInput/run_bad_input.py) -->", "<!-- badInput table: end -->"


class Row:
    def __init__(self, fields, line):
        if len(fields) != 6:
            raise SystemExit(f"cases.tsv:{line}: expected 6 tab-separated columns, got {len(fields)}")
        self.id, self.tool, self.base, self.prepare, self.args, self.expect = [None if f == "-" else f for f in fields]
        self.line = line
        self.xfail = False
        self.command = None  # solvers: run in the case; others: [tool] + args
        self.described = self.base or "-"
        self.ref = bool(self.base and self.base.startswith("ref:"))
        self.extra = None  # ref rows: a regex of this table that must match too


def dem_script_cases():
    """name -> (file, sed expression, regex) from the heredoc of tests/denseDemFoam/run_bad_inputs.sh."""
    path = os.path.join(TESTS, "denseDemFoam", "run_bad_inputs.sh")
    text = open(path).read()
    body = text.split("<<'CASES'\n", 1)[1].split("\nCASES\n", 1)[0]
    out = {}
    for l in body.splitlines():
        if l.strip():
            name, file, edit, expect = l.split("|", 3)
            out[name] = (file, edit, expect)
    return out


def cmake_unescape(s):
    return re.sub(r'\\(.)', lambda m: {"n": "\n", "t": "\t"}.get(m.group(1), m.group(1)), s)


def cli_cmake_cases(cmake_file):
    """test name -> (regex, args) of the add_cli_fail_test calls of a tests/cli/*.cmake file."""
    text = open(os.path.join(TESTS, "cli", cmake_file)).read()
    data = os.path.join(TESTS, "analysis", "data")
    out = {}
    for m in re.finditer(r'add_cli_fail_test\(\s*(\S+)\s+"((?:[^"\\]|\\.)*)"\s+([^)]*)\)', text):
        args = shlex.split(m.group(3).replace("${ana_data}", data))
        out[m.group(1)] = (cmake_unescape(m.group(2)), args)
    return out


def resolve(row, dem_cases, cli_cache):
    """Fills in the referenced case's input and regex."""
    base = row.base or ""
    if base.startswith("ref:denseDemFoam/run_bad_inputs.sh#"):
        name = base.split("#", 1)[1]
        if name not in dem_cases:
            raise SystemExit(f"cases.tsv:{row.line}: no case '{name}' in tests/denseDemFoam/run_bad_inputs.sh")
        file, edit, expect = dem_cases[name]
        row.base = "denseDemFoam/packedBedErgun"
        row.prepare = f"sed -i {shlex.quote(edit)} {shlex.quote(file)}"
        row.extra, row.expect = row.expect, expect
        row.described = f"run_bad_inputs.sh `{name}`: packedBedErgun, {file}"
    elif base.startswith("ref:liggghts/badInput/"):
        path = os.path.join(TESTS, base[4:])
        first = open(path).readline().rstrip("\n")
        if not first.startswith("# expect: "):
            raise SystemExit(f"{path}:1: expected '# expect: <regex>'")
        row.extra, row.expect = row.expect, first[len("# expect: "):]
        row.base = None
        row.args = f"-in {shlex.quote(path)} -log none"
        row.described = f"tests/{base[4:]}"
    elif base.startswith("ref:cli/"):
        file, name = base[len("ref:cli/"):].split("#", 1)
        cases = cli_cache.setdefault(file, cli_cmake_cases(file))
        if name not in cases:
            raise SystemExit(f"cases.tsv:{row.line}: no add_cli_fail_test '{name}' in tests/cli/{file}")
        regex, args = cases[name]
        row.extra, row.expect = row.expect, regex
        row.base = None
        row.args = " ".join(shlex.quote(a) for a in args)
        row.described = f"tests/cli/{file} `cli.{name}`"
    if row.expect is None:
        raise SystemExit(f"cases.tsv:{row.line}: no regex for {row.id}")
    if row.expect.startswith("xfail:"):
        row.xfail = True
        row.expect = row.expect[len("xfail:"):]


def run_row(row, bin_dir, scratch):
    """Returns (outcome, exit code, excerpt, seconds)."""
    work = os.path.join(scratch, row.id)
    os.makedirs(work)
    env = dict(os.environ, BIN=bin_dir, TESTS=TESTS)
    cwd = work
    t0 = time.time()
    if row.base:
        src = os.path.join(TESTS, row.base)
        dst = os.path.join(work, os.path.basename(row.base.rstrip("/")))
        (shutil.copytree if os.path.isdir(src) else shutil.copy)(src, dst)
        if row.tool in ("denseDemFoam", "denseTfmFoam", "denseMfmFoam"):
            cwd = dst
            r = subprocess.run(["blockMesh"], cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
            if r.returncode != 0:
                return "FAIL", r.returncode, "blockMesh failed on the base case", time.time() - t0
    if row.prepare:
        r = subprocess.run(["bash", "-c", row.prepare], cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        if r.returncode != 0:
            return "FAIL", r.returncode, "prepare failed: " + r.stdout.decode(errors="replace")[-300:], time.time() - t0
    cmd = [os.path.join(bin_dir, row.tool)] + (shlex.split(row.args) if row.args else [])
    try:
        r = subprocess.run(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           stdin=subprocess.DEVNULL, timeout=TIMEOUT[row.tool])
        rc, out = r.returncode, r.stdout.decode(errors="replace")
    except subprocess.TimeoutExpired as e:
        out = (e.stdout or b"").decode(errors="replace")
        open(os.path.join(work, "output"), "w").write(out)
        return "FAIL", "timeout", f"no exit within {TIMEOUT[row.tool]} s", time.time() - t0
    open(os.path.join(work, "output"), "w").write(out)
    secs = time.time() - t0
    m = re.search(row.expect, out)
    excerpt = " ".join((m.group(0) if m else out.strip()[-200:]).split())
    excerpt = shorten(excerpt, work)
    if rc < 0 or rc >= 128:
        return "FAIL", rc if rc >= 0 else f"signal {-rc}", "crashed: " + excerpt, secs
    if row.xfail:
        if rc == 0:
            tail = excerpt[-140:]
            return "known defect", rc, "accepted (exit 0): ..." + tail[tail.find(" "):], secs
        return "XPASS", rc, "now rejected: " + excerpt, secs
    if rc == 0:
        return "FAIL", rc, "accepted the input (exit 0): " + excerpt[-160:], secs
    if not m:
        return "FAIL", rc, f"message does not match /{row.expect}/: " + excerpt, secs
    if row.extra:
        m = re.search(row.extra, out)
        if not m:
            return "FAIL", rc, f"message does not match /{row.extra}/: " + excerpt, secs
        more = shorten(" ".join(m.group(0).split()), work)
        if more not in excerpt:
            excerpt += " ... " + more
    if re.search(r"\bnan\b", m.group(0), re.IGNORECASE) and "nan" not in row.expect.lower():
        return "FAIL", rc, "message shows nan: " + excerpt, secs
    return "ok", rc, excerpt, secs


def shorten(text, work):
    """Paths in a message relative to the case's scratch directory, the tests and the repository."""
    return text.replace(work + "/", "").replace(TESTS + "/", "tests/").replace(os.path.dirname(TESTS) + "/", "")


def cell(s, width=180):
    s = s if len(s) <= width else s[:width - 3] + "..."
    return s.replace("|", "\\|").replace("`", "'")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bin")
    ap.add_argument("--only", default="")
    ap.add_argument("--skip-tools", default="")
    ap.add_argument("--markdown")
    ap.add_argument("--update-doc")
    a = ap.parse_args()
    bin_dir = os.path.abspath(a.bin)
    rows = []
    for n, l in enumerate(open(os.path.join(HERE, "cases.tsv")), 1):
        l = l.rstrip("\n")
        if l.strip() and not l.startswith("#"):
            rows.append(Row(l.split("\t"), n))
    ids = [r.id for r in rows]
    dup = {i for i in ids if ids.count(i) > 1}
    if dup:
        raise SystemExit(f"cases.tsv: duplicate ids {sorted(dup)}")
    dem_cases, cli_cache = dem_script_cases(), {}
    for r in rows:
        resolve(r, dem_cases, cli_cache)
    only = set(filter(None, a.only.split(",")))
    skip_tools = set(filter(None, a.skip_tools.split(",")))
    os.environ["LD_LIBRARY_PATH"] = os.path.join(bin_dir, "..", "lib") + (
        ":" + os.environ["LD_LIBRARY_PATH"] if os.environ.get("LD_LIBRARY_PATH") else "")
    os.environ.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    scratch = tempfile.mkdtemp(prefix="badInput.")
    lines = ["| # | case | tool | input | exit | outcome | message (excerpt) |", "|---|---|---|---|---|---|---|"]
    counts = {}
    try:
        k = 0
        for r in rows:
            if only and r.id not in only:
                continue
            k += 1
            if r.tool in skip_tools or not os.access(os.path.join(bin_dir, r.tool), os.X_OK):
                outcome, rc, excerpt, secs = "skipped", "-", f"{r.tool} not built or skipped", 0.0
            else:
                outcome, rc, excerpt, secs = run_row(r, bin_dir, scratch)
            counts[outcome] = counts.get(outcome, 0) + 1
            if r.ref:
                inp = r.described + (f": `{r.args.replace(TESTS + '/', '')}`" if r.described.startswith("tests/cli") else "")
            else:
                inp = " ".join(filter(None, [r.base and f"tests/{r.base}:", r.prepare and f"`{r.prepare}`",
                                             r.args and f"then `{r.tool} {r.args}`"]))
            lines.append(f"| {k} | {r.id} | {r.tool} | {cell(inp, 140)} | {rc} | {outcome} | {cell(excerpt, 300)} |")
            print(f"{outcome:12s} {r.id} (exit {rc}, {secs:.1f} s): {excerpt[:200]}", flush=True)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    failed = counts.get("FAIL", 0) + counts.get("XPASS", 0)
    summary = ", ".join(f"{v} {k}" for k, v in sorted(counts.items()))
    table = "\n".join(lines) + f"\n\n{sum(counts.values())} cases: {summary}.\n"
    print()
    print(table)
    if a.markdown:
        open(a.markdown, "w").write(table)
    if a.update_doc:
        update_doc(a.update_doc, table)
    print("PASS" if failed == 0 else f"FAIL: {failed} case(s)")
    return 1 if failed else 0


def update_doc(path, table):
    """Replaces the generated table between the markers in `path` (the markers must be there)."""
    text = open(path).read()
    if BEGIN not in text or END not in text:
        raise SystemExit(f"{path}: no '{BEGIN}' ... '{END}' markers for the table")
    head, rest = text.split(BEGIN, 1)
    tail = rest.split(END, 1)[1]
    open(path, "w").write(head + BEGIN + "\n" + table + END + tail)


if __name__ == "__main__":
    sys.exit(main())
