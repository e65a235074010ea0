"""Readers of the ASCII output of an OpenFOAM riser case (tutorials/riser).

Errors raise FoamError with a one-line message; the calling script prints it.
"""
import math
import os
import re


class FoamError(Exception):
    """A missing or unreadable file or field."""


def read_dict_scalars(path):
    """key value; pairs of a flat OpenFOAM dictionary (comments removed);
    {} if the file does not exist."""
    out = {}
    if not os.path.isfile(path):
        return out
    text = re.sub(r"/\*.*?\*/", "", open(path).read(), flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    for m in re.finditer(r"^\s*([A-Za-z_]\w*)\s+([^;{}\s]+)\s*;", text, flags=re.M):
        out[m.group(1)] = m.group(2)
    return out


def read_field(path, ncells=None):
    """internalField of an ASCII vol field: list of floats or of 3-tuples
    (a uniform field needs ncells). Non-finite values are an error."""
    if not os.path.isfile(path):
        raise FoamError("missing field " + path)
    text = open(path).read()
    m = re.search(r"internalField\s+(uniform|nonuniform)\s+", text)
    if not m:
        raise FoamError("no internalField in " + path)
    rest = text[m.end():]
    if m.group(1) == "uniform":
        v = re.match(r"\(([^)]*)\)|([^;\s]+)", rest)
        val = tuple(float(x) for x in v.group(1).split()) if v.group(1) else float(v.group(2))
        if ncells is None:
            raise FoamError("uniform field " + path + " needs the cell count")
        return [val] * ncells
    m2 = re.match(r"List<(\w+)>\s*(\d+)\s*\(", rest)
    if not m2:
        raise FoamError("cannot parse the internalField list of " + path)
    n = int(m2.group(2))
    body = rest[m2.end():]
    if m2.group(1) == "scalar":
        toks = body.split(None, n)[:n]
        vals = [float(t) for t in toks]
    else:
        vals = [tuple(float(x) for x in t.split())
                for t in re.findall(r"\(([^()]*)\)", body[: body.find("\n)")])][:n]
    if len(vals) != n:
        raise FoamError("%s: expected %d values, read %d" % (path, n, len(vals)))
    for v in vals:
        for x in (v if isinstance(v, tuple) else (v,)):
            if not math.isfinite(x):
                raise FoamError("non-finite value in " + path)
    return vals


def latest_time(case):
    """(time, folder name) of the latest time folder that has cell centres C."""
    best = None
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.isfile(os.path.join(case, d, "C")) and (best is None or t > best[0]):
            best = (t, d)
    if best is None:
        raise FoamError("no time folder with cell centres C in " + case +
                        " (run postProcess -func writeCellCentres)")
    return best


def read_series(case, name):
    """Concatenated time series postProcessing/<name>/*/*.dat: list of rows
    (lists of floats), sorted by time, later restarts replacing earlier rows."""
    base = os.path.join(case, "postProcessing", name)
    if not os.path.isdir(base):
        return []
    rows = {}
    for d in sorted(os.listdir(base), key=lambda s: float(s) if re.match(r"^[\d.eE+-]+$", s) else 0):
        for f in os.listdir(os.path.join(base, d)):
            if not f.endswith(".dat"):
                continue
            for line in open(os.path.join(base, d, f)):
                if line.startswith("#") or not line.strip():
                    continue
                vals = [float(x) for x in line.split()]
                rows[vals[0]] = vals
    return [rows[t] for t in sorted(rows)]


def window_mean(rows, col, t0):
    """Mean of column col over the rows with time >= t0; nan if none."""
    vals = [r[col] for r in rows if r[0] >= t0]
    return sum(vals) / len(vals) if vals else float("nan")


def twin_grid(nr, wall_grading, R):
    """The 1D twin's radial grid for a CFD riser mesh: (grid.cells,
    grid.clustering) that put riser1d's wall cell at the CFD's wall-cell
    distance. The CFD radial grid is geometric with last/first cell size
    wall_grading over nr cells (blockMesh's simpleGrading); the 1D grid
    (faces at R tanh(B xi)/tanh(B)) gets the same number of cells and the
    clustering B in [0, 8] with the same wall-cell size (bisection; B = 0,
    uniform, if the CFD's wall cell is not smaller than R/nr). Raises
    FoamError if nr < 4 or the wall cell is finer than B = 8 gives."""
    n, g = int(nr), float(wall_grading)
    if n < 4:
        raise FoamError("nr = %d < 4 (riser1d's least grid.cells)" % n)
    # CFD: geometric sizes s0 q^i, q^(n-1) = g, sum R
    q = g ** (1.0 / (n - 1))
    s0 = R / n if abs(q - 1.0) < 1e-12 else R * (1.0 - q) / (1.0 - q ** n)
    target = s0 * q ** (n - 1) / R  # wall-cell size / R

    def wall_size(b):
        return 1.0 / n if b < 1e-6 else 1.0 - math.tanh(b * (1.0 - 1.0 / n)) / math.tanh(b)

    if target >= wall_size(0.0):
        return n, 0.0
    lo, hi = 0.0, 8.0
    if wall_size(hi) > target:
        raise FoamError("the CFD wall cell (%.3g R) is finer than riser1d's clustering 8 gives" % target)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if wall_size(mid) > target:
            lo = mid
        else:
            hi = mid
    return n, 0.5 * (lo + hi)
