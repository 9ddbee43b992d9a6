#!/usr/bin/env python3
"""The transom's metrics against the travel before the window, over several realisations.

usage: scripts/developed_wake.py RUN_DIR ... [--develop D ...] [--csv OUT.csv] [--window-tool PATH]
(the run folders first: --develop takes every number after it)

Each RUN_DIR is a finished transom run of one Froude number and tank; the runs are realisations of the
same flow (e.g. c0 x (1 + 1e-7), or the pair arithmetic in double and float). For every D (lambda0 of
travel after the ramp before the window opens; default 1 2 3 4 5 6, at most the runs' own), the window
tool (build/sph_transom_window) recomputes each run's statistics over a window of the run's own length
that opens there. Prints a markdown table, one column per D and one row per metric, each cell the
realisations' range "min-max": at one D that range is the chance of one run, and a change from D to D
beyond it is the travel's. With --csv, every run's rows (the tool's columns, the run's folder first).
cases/transom/README.md, "The developed wake", shows what the tables read.
"""
import argparse
import csv
import io
import os
import subprocess
import sys

# (the window tool's column, label, scale, format)
METRICS = [
    ("a1_over_T", "a1/T", 1, "%.2f"),
    ("a2_over_T", "a2/T", 1, "%.2f"),
    ("trough_over_T", "trough/T", 1, "%.2f"),
    ("lambda_over_lambda0", "lambda/lambda0", 1, "%.2f"),
    ("max_rms_over_T", "max RMS/T", 1, "%.2f"),
    ("dry_fraction", "transom dry [%]", 100, "%.0f"),
    ("mean_wetted_height_over_T", "wetted height/T", 1, "%.2f"),
    ("bottom_wetted_fraction", "bottom wetted [%]", 100, "%.1f"),
    ("bottom_mean_gap_over_T", "bottom gap/T", 1, "%.3f"),
    ("upstream_level_over_T", "level ahead/T", 1, "%.2f"),
    ("effective_froude", "Fn_T met", 1, "%.2f"),
    ("drag_over_rho_g_T2", "drag/(rho g T^2)", 1, "%.2f"),
]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+", metavar="RUN_DIR")
    ap.add_argument("--window-tool", default=os.path.join(here, "..", "build", "sph_transom_window"))
    ap.add_argument("--develop", nargs="+", type=float, default=[1, 2, 3, 4, 5, 6])
    ap.add_argument("--csv", help="write every run's rows here")
    a = ap.parse_args()
    if not os.access(a.window_tool, os.X_OK):
        sys.exit("developed_wake: %s not found (build it: bash scripts/build.sh)" % a.window_tool)
    table = {}
    for run in a.runs:
        if not os.path.isfile(os.path.join(run, "eta.csv")):
            sys.exit("developed_wake: %s/eta.csv not found (not a finished transom run)" % run)
        args = [a.window_tool, run, "--develop"] + ["%g" % d for d in a.develop]
        done = subprocess.run(args, capture_output=True, text=True)
        if done.returncode != 0:
            sys.exit("developed_wake: %s: %s" % (run, done.stderr.strip()))
        table[run] = list(csv.DictReader(io.StringIO(done.stdout)))
    develops = [float(r["develop_over_lambda0"]) for r in table[a.runs[0]]]
    if any([float(r["develop_over_lambda0"]) for r in rows] != develops for rows in table.values()):
        sys.exit("developed_wake: the runs give different travels (not realisations of one layout?)")
    print("| %d realisations | " % len(a.runs) + " | ".join("D = %g" % d for d in develops) + " |")
    print("| --- " * (len(develops) + 1) + "|")
    for col, label, scale, fmt in METRICS:
        cells = []
        for i in range(len(develops)):
            v = [scale * float(table[run][i][col]) for run in a.runs]
            lo, hi = fmt % min(v), fmt % max(v)
            cells.append(lo if lo == hi else lo + " to " + hi)
        print("| %s | %s |" % (label, " | ".join(cells)))
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            keys = ["run"] + list(table[a.runs[0]][0].keys())
            w = csv.DictWriter(f, fieldnames=keys)
            w.writeheader()
            for run in a.runs:
                for row in table[run]:
                    w.writerow(dict(row, run=run))


if __name__ == "__main__":
    main()
