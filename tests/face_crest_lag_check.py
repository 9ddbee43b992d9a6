#!/usr/bin/env python3
"""Checks scripts/face_crest_lag.py against a run whose answer is built in: a face whose wetted height
h(t) is a random walk, and a crest at xi = 4 T whose elevation is 0.6 T - 0.5 h(t - 1.0 s) (and a
lower bump at 8 T); the tool must find the crest at 4 T, the lag 1.0 s (to half a sample, 0.025 s), the
slope -0.5 and the dry face's crest 0.6 T (to 1e-9: the relation is exact), a correlation of -1, and
refuse a folder that is not a finished run."""
import os
import random
import shutil
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "scripts"))
import face_crest_lag  # noqa: E402

failures = []


def expect(condition, what):
    if not condition:
        failures.append(what)
    print(("ok: " if condition else "FAIL: ") + what)


run = tempfile.mkdtemp(prefix="face_crest_lag_")
dt, lag_steps, n = 0.05, 20, 400
rng = random.Random(1)
h = [0.2]
for _ in range(n - 1):
    h.append(min(0.5, max(0.0, h[-1] + rng.uniform(-0.05, 0.05))))
stations = [0.5 * k for k in range(0, 25)]
with open(os.path.join(run, "eta.csv"), "w") as f:
    f.write("t_s,wetted_height_m," + ",".join("eta_xi%gT" % xi for xi in stations) + "\n")
    for i in range(n):
        crest = 0.6 - 0.5 * h[i - lag_steps] if i >= lag_steps else 0.6 - 0.5 * h[0]
        row = [0.2 if xi == 8.0 else (crest if xi == 4.0 else 0.0) for xi in stations]
        f.write("%g,%.12g," % (i * dt, h[i]) + ",".join("%.12g" % v for v in row) + "\n")
with open(os.path.join(run, "metrics.csv"), "w") as f:
    f.write("metric,value\ndraft_m,1\nwindow_start_s,%g\n" % (lag_steps * dt))

crest, r, lag, slope, dry = face_crest_lag.analyse(run, 3.0)
expect(crest == 4.0, "the crest's station is 4 T (%r)" % crest)
expect(abs(lag - lag_steps * dt) < 0.5 * dt, "the lag is 1.0 s (%r)" % lag)
expect(abs(slope + 0.5) < 1e-9, "the slope is -0.5 (%r)" % slope)
expect(abs(dry - 0.6) < 1e-9, "the dry face's crest is 0.6 T (%r)" % dry)
expect(r < -0.999999, "the correlation is -1 (%r)" % r)

empty = tempfile.mkdtemp(prefix="face_crest_lag_empty_")
refused = subprocess.run([sys.executable, os.path.join(here, "..", "scripts", "face_crest_lag.py"), empty],
                         capture_output=True, text=True)
expect(refused.returncode != 0 and "not a finished transom run" in refused.stderr,
       "a folder without eta.csv is refused with one line (%r)" % refused.stderr.strip())

shutil.rmtree(run)
shutil.rmtree(empty)
if failures:
    sys.exit("%d check(s) failed" % len(failures))
