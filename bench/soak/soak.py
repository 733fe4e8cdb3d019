#!/usr/bin/env python3
"""Soak test (issue #10 item 5): one solver run of N flow steps on a tutorial bed, with its resident
memory sampled from /proc every 0.2 s and its per-step time read from the log. Not part of CI.

  soak.py <solver> <case dir> <steps> <dt> <out.csv> [start time]

The case must be ready to run (mesh, fields); its controlDict is set to a fixed step dt, endTime =
start + steps * dt and a single write at the end (with a start time, the run resumes from that time
directory: startFrom latestTime). Prints RSS after 1000 and after `steps` flow steps, the mean
per-step time over steps 500-1500 and over the last 1000, and their ratios, with the linear-solver
iterations per step over the same windows (a flow state that needs more iterations costs more per step
without anything growing); writes the samples to out.csv.
"""
import os
import re
import subprocess
import sys
import time

solver, case, steps, dt, out = sys.argv[1], sys.argv[2], int(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
# Optional 6th argument: resume from the case's time directory <start> (e.g. a settled bed) instead of 0.
start = float(sys.argv[6]) if len(sys.argv) > 6 else 0.0
cd = os.path.join(case, "system", "controlDict")
text = open(cd).read()
for key, value in (("adjustTimeStep", "no"), ("deltaT", "%g" % dt), ("endTime", "%.10g" % (start + steps * dt)),
                   ("writeControl", "timeStep"), ("writeInterval", str(steps)),
                   ("startFrom", "latestTime" if start > 0 else "startTime")):
    text, n = re.subn(r"^%s\s+[^;]*;" % key, "%s %s;" % (key, value), text, flags=re.M)
    if n == 0:
        text += "%s %s;\n" % (key, value)
open(cd, "w").write(text)

log_path = os.path.join(case, "log.soak")
log = open(log_path, "w")
proc = subprocess.Popen([solver], cwd=case, stdout=log, stderr=subprocess.STDOUT)
samples = []  # (wall s, steps done, rss kB)
t0 = time.time()


reader = open(log_path, "rb")
counted, partial = 0, b""


def steps_done():
    # "Time = " lines (one per flow step) added to the log since the last sample; a line still
    # being written is kept for the next call.
    global counted, partial
    lines = (partial + reader.read()).split(b"\n")
    partial = lines.pop()
    counted += sum(1 for line in lines if line.startswith(b"Time = "))
    return counted


while proc.poll() is None:
    try:
        rss = int(re.search(r"VmRSS:\s+(\d+) kB", open("/proc/%d/status" % proc.pid).read()).group(1))
        samples.append((time.time() - t0, steps_done(), rss))
    except (FileNotFoundError, AttributeError, ProcessLookupError):
        pass
    time.sleep(0.2)
log.close()
if proc.returncode != 0:
    print("soak.py: %s failed (exit %d), see %s" % (solver, proc.returncode, log_path))
    sys.exit(1)
with open(out, "w") as f:
    f.write("wall[s],steps,rss[kB]\n")
    for s in samples:
        f.write("%.2f,%d,%d\n" % s)

# Per-step CPU time from ExecutionTime, printed once per step after the step's work.
exe = [float(x) for x in re.findall(r"^ExecutionTime = ([0-9.e+-]+) s", open(log_path).read(), re.M)]


def rss_at(k):
    after = [s for s in samples if s[1] >= k]
    return (after[0] if after else samples[-1])[2]


def mean_step(a, b):
    b = min(b, len(exe) - 1)
    return (exe[b] - exe[a]) / (b - a)


# Linear-solver iterations per step (all equations), to tell a costlier flow state from a slowdown.
iters, current = [], 0
for line in open(log_path):
    if line.startswith("Time = "):
        iters.append(current)
        current = 0
    m = re.search(r"No Iterations (\d+)", line)
    if m:
        current += int(m.group(1))
iters = iters[1:] + [current]


def mean_iters(a, b):
    window = iters[a:b]
    return sum(window) / max(len(window), 1)


r1, rN = rss_at(1000), rss_at(steps)
early, late = mean_step(500, 1500), mean_step(len(exe) - 1001, len(exe) - 1)
print("%s %s: %d steps, %d ExecutionTime lines" % (os.path.basename(solver), case, steps, len(exe)))
print("  RSS after 1000 steps %d kB, after %d steps %d kB: change %+.2f%%" % (r1, steps, rN, 100.0 * (rN - r1) / r1))
print("  CPU per step, steps 500-1500: %.4g s; last 1000: %.4g s; ratio %.3f" % (early, late, late / early))
i_early, i_late = mean_iters(500, 1500), mean_iters(len(iters) - 1000, len(iters))
print("  linear-solver iterations per step, steps 500-1500: %.1f; last 1000: %.1f; ratio %.3f" % (i_early, i_late, i_late / max(i_early, 1e-300)))
# CPU per step in windows of steps/10 steps, to tell a trend (growth) from the fluctuation of the flow state.
w = max(len(exe) // 10, 1)
windows = [mean_step(a, a + w) for a in range(0, len(exe) - w, w)]
print("  CPU per step in windows of %d steps [ms]: %s" % (w, " ".join("%.2f" % (1e3 * x) for x in windows)))
print("RESULT,%s,%d,%d,%d,%.3f,%.6g,%.6g,%.4f,%.1f,%.1f" % (os.path.basename(solver), steps, r1, rN, 100.0 * (rN - r1) / r1, early, late,
                                                     late / early, i_early, i_late))
