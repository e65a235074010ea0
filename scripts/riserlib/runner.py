"""Running riser1d and other commands."""
import json
import os
import shutil
import subprocess
import sys

from .paths import BIN, TUT, WORK


def case_dir(name, tag=None):
    """A fresh copy of tutorials/standalone/<name> under build/validation."""
    dst = os.path.join(WORK, tag or name)
    if os.path.isdir(dst):
        shutil.rmtree(dst)
    os.makedirs(dst)
    shutil.copy(os.path.join(TUT, name, "riserDict"), dst)
    return dst


def run(dirpath, overrides=(), sweep=False, binary=None):
    """Run riser1d (binary, default build/bin/riser1d) on dirpath; return
    (exit status, summary dict or None, stderr)."""
    cmd = [binary or BIN] + (["--sweep"] if sweep else []) + [dirpath] + list(overrides)
    p = subprocess.run(cmd, capture_output=True, text=True)
    summ = None
    path = os.path.join(dirpath, "summary.json")
    if not sweep and os.path.exists(path):
        with open(path) as f:
            summ = json.load(f)
    return p.returncode, summ, p.stderr.strip()


def solve_copy(riser_dict, dirpath, overrides=()):
    """Copy the file riser_dict to dirpath/riserDict (dirpath created if
    needed) and run riser1d there. Returns (exit status, combined stdout and
    stderr); the results are dirpath/summary.json and profiles.csv."""
    os.makedirs(dirpath, exist_ok=True)
    with open(riser_dict) as a, open(os.path.join(dirpath, "riserDict"), "w") as b:
        b.write(a.read())
    r = subprocess.run([BIN, dirpath] + list(overrides), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True)
    return r.returncode, r.stdout


def sh(cmd, prog, cwd=None, env=None):
    """Run cmd (a list); return its output (stdout and stderr). On a non-zero
    exit, stop the calling program prog with the last 2000 characters."""
    r = subprocess.run(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        sys.exit("%s: %s failed:\n%s" % (prog, " ".join(cmd), r.stdout[-2000:]))
    return r.stdout
