#!/usr/bin/env python3
"""Does the water on the transom's face lower the first crest? One finished transom run's answer.

usage: scripts/face_crest_lag.py [--max-lag SECONDS] RUN_DIR ...

For each RUN_DIR (a finished `sph_omp --case transom...` run) it reads eta.csv and the window's start
from metrics.csv and, over the window's samples (window_start_s to window_end_s):
- finds the station xi of the first crest of the mean profile (the highest mean elevation 1-12 T
  behind the transom, the probe's 0.5 T stations);
- correlates the face's wetted height h(t) (the water standing on the face, wetted_height_m) with the
  elevation at that station a lag later, eta_c(t + lag), for lags from 0 to --max-lag (default 3 s) in
  steps of the sample interval; a disturbance leaves the transom and reaches the crest at about U/2
  in the body frame (the deep-water group velocity, U/2 in the tank frame), so a lag of about
  2 xi / U is expected;
- at the lag of the most negative correlation: the least-squares slope d eta_c / d h, and the crest
  the fit gives for a dry face, mean(eta_c) - slope * mean(h).
Prints one line a run. Lengths in T (draft_m of metrics.csv), times in s.
"""
import argparse
import csv
import math
import os
import statistics
import sys

from convergence import read_metrics


def read_window(run, start, end):
    """(times, wetted heights, {xi/T: elevations}) of the samples from start to end."""
    with open(os.path.join(run, "eta.csv")) as f:
        rows = [r for r in csv.DictReader(f) if start <= float(r["t_s"]) <= end]
    if len(rows) < 10:
        sys.exit("face_crest_lag: %s: fewer than 10 samples in the window" % run)
    stations = {float(c[len("eta_xi"):-1]): c for c in rows[0] if c.startswith("eta_xi")}
    times = [float(r["t_s"]) for r in rows]
    heights = [float(r["wetted_height_m"]) for r in rows]
    elevations = {}
    for xi, column in stations.items():
        values = [float(r[column]) if r[column] not in ("", "nan") else math.nan for r in rows]
        if not any(math.isnan(v) for v in values):
            elevations[xi] = values
    return times, heights, elevations


def fit(x, y):
    """(correlation, slope, intercept) of y against x."""
    mx, my = statistics.fmean(x), statistics.fmean(y)
    sxx = sum((a - mx) ** 2 for a in x)
    syy = sum((b - my) ** 2 for b in y)
    sxy = sum((a - mx) * (b - my) for a, b in zip(x, y))
    if sxx == 0 or syy == 0:
        return 0.0, 0.0, my
    return sxy / math.sqrt(sxx * syy), sxy / sxx, my - sxy / sxx * mx


def analyse(run, max_lag):
    m = read_metrics(run)
    draft = m["draft_m"]
    times, heights, elevations = read_window(run, m["window_start_s"], m.get("window_end_s", math.inf))
    behind = [xi for xi in elevations if 1.0 <= xi <= 12.0]
    if not behind:
        sys.exit("face_crest_lag: %s: no complete station 1-12 T behind the transom" % run)
    crest = max(behind, key=lambda xi: statistics.fmean(elevations[xi]))
    eta = elevations[crest]
    dt = (times[-1] - times[0]) / (len(times) - 1)
    n = len(times)
    best = None
    for lag in range(0, min(int(round(max_lag / dt)), n - 10) + 1):
        r, slope, intercept = fit(heights[: n - lag], eta[lag:])
        if best is None or r < best[1]:
            best = (lag, r, slope, intercept)
    lag, r, slope, intercept = best
    print("%s: crest at xi = %.1f T (mean %.3f T), %d samples every %.3f s; most negative correlation %.2f "
          "at a lag of %.2f s: d eta_c / d h = %.2f, the crest for a dry face %.3f T (the face's mean "
          "wetted height %.3f T)" % (run, crest, statistics.fmean(eta) / draft, n, dt, r, lag * dt, slope,
                                     intercept / draft, statistics.fmean(heights) / draft))
    return crest, r, lag * dt, slope, intercept / draft


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-lag", type=float, default=3.0, help="the longest lag, s (default 3)")
    parser.add_argument("runs", nargs="+", metavar="RUN_DIR")
    args = parser.parse_args()
    if args.max_lag < 0:
        sys.exit("face_crest_lag: --max-lag must be >= 0 s")
    for run in args.runs:
        for name in ("eta.csv", "metrics.csv"):
            if not os.path.isfile(os.path.join(run, name)):
                sys.exit("face_crest_lag: %s not found (not a finished transom run)" % os.path.join(run, name))
        analyse(run, args.max_lag)


if __name__ == "__main__":
    main()
