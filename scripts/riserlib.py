"""Helpers shared by the standalone validation and benchmark scripts.

Runs build/bin/riser1d on copies of the tutorial cases (results never go into
the tutorials), reads summary.json / profiles.csv, interpolates profiles and
draws PNG plots with gnuplot; or solves in-process with the ktc Python module
(python/ktc over libktcriser: no case folders, no files). Standard library
only (ktc uses numpy where installed).
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(TOP, "build", "bin", "riser1d")
TUT = os.path.join(TOP, "tutorials", "standalone")
WORK = os.path.join(TOP, "build", "validation")
sys.path.insert(0, os.path.join(TOP, "python"))


def module():
    """The ktc Python module (imported on first use)."""
    import ktc
    return ktc


def tutorial_case(name, overrides=()):
    """A ktc.Case from tutorials/standalone/<name>/riserDict with "key=value"
    overrides (as riser1d's command line); raises ktc.CaseError."""
    ktc = module()
    case = ktc.Case.read(os.path.join(TUT, name, "riserDict"))
    for o in overrides:
        k, v = o.split("=", 1)
        case.set(**{k: v})
    return case


def solve(case):
    """Solve a ktc.Case in-process, like run(): (status as riser1d's exit
    status 0 / 1 / 3, ktc.Result or None, message)."""
    ktc = module()
    try:
        return 0, ktc.Solver(case).solve(), ""
    except ktc.CaseError as e:
        return 1, None, str(e)
    except ktc.SolveError as e:
        return 3, e.result, str(e)


def case_dir(name, tag=None):
    """A fresh copy of tutorials/standalone/<name> under build/validation."""
    dst = os.path.join(WORK, tag or name)
    if os.path.isdir(dst):
        shutil.rmtree(dst)
    os.makedirs(dst)
    shutil.copy(os.path.join(TUT, name, "riserDict"), dst)
    return dst


def run(dirpath, overrides=(), sweep=False):
    """Run riser1d; return (exit status, summary dict or None, stderr)."""
    cmd = [BIN] + (["--sweep"] if sweep else []) + [dirpath] + list(overrides)
    p = subprocess.run(cmd, capture_output=True, text=True)
    summ = None
    path = os.path.join(dirpath, "summary.json")
    if not sweep and os.path.exists(path):
        with open(path) as f:
            summ = json.load(f)
    return p.returncode, summ, p.stderr.strip()


def profiles(dirpath):
    """profiles.csv as a dict of column name -> list of floats."""
    with open(os.path.join(dirpath, "profiles.csv")) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def sweep_rows(dirpath):
    with open(os.path.join(dirpath, "sweep.csv")) as f:
        return list(csv.DictReader(f))


def interp(x, xs, ys):
    """Linear interpolation of (xs, ys) at x, constant beyond the ends."""
    if x <= xs[0]:
        return ys[0]
    if x >= xs[-1]:
        return ys[-1]
    lo, hi = 0, len(xs) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if xs[mid] <= x:
            lo = mid
        else:
            hi = mid
    t = (x - xs[lo]) / (xs[hi] - xs[lo])
    return ys[lo] + t * (ys[hi] - ys[lo])


def rel_l2(xs_a, ys_a, xs_ref, ys_ref, weight_r=True):
    """Relative L2 difference of profile a against a reference profile,
    area-weighted (r dr) on the reference points."""
    num = den = 0.0
    for i, x in enumerate(xs_ref):
        w = x if weight_r else 1.0
        d = interp(x, xs_a, ys_a) - ys_ref[i]
        num += w * d * d
        den += w * ys_ref[i] ** 2
    return math.sqrt(num / den) if den > 0 else float("nan")


def read_data(path):
    """Two-column measured data (r/R, value); negative r/R folded onto r/R > 0."""
    pts = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            a, b = line.split(",")[:2]
            pts.append((abs(float(a)), float(b)))
    pts.sort()
    return [p[0] for p in pts], [p[1] for p in pts]


def gnuplot(script, out_png):
    """Render a gnuplot script to out_png; returns True on success."""
    if shutil.which("gnuplot") is None:
        return False
    full = 'set terminal pngcairo size 900,600 font ",11"\nset output "%s"\n%s\n' % (out_png, script)
    p = subprocess.run(["gnuplot"], input=full, capture_output=True, text=True)
    return p.returncode == 0


def table(header, rows):
    """A markdown table as a string."""
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        out.append("| " + " | ".join(str(c) for c in r) + " |")
    return "\n".join(out)
