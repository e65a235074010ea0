"""The points of the stability map (scripts/stability-map) around the seed
paper's case (tutorials/standalone/paper_Vs10_Gs300): every parameter varied
on its own, the gas wall function, each energy-equation term off, and three
pairs. The same list, in the same order, is what tests/standalone/compare-outputs
slices."""

LIMIT = "solver.timeLimit=10"   # time limit of each solve of the map

E = [1.0, 0.999, 0.99, 0.98, 0.95, 0.9, 0.8, 0.7]
GS = [5, 20, 50, 100, 200, 300, 500, 1000]
VS = [3, 4, 6, 8, 10, 15, 20, 25]
D = [50e-6, 100e-6, 129e-6, 200e-6, 300e-6, 500e-6]
PHI = [0.0, 0.001, 0.01, 0.1, 0.3, 1.0]
EW = [0.5, 0.7, 0.9, 1.0]
GRID = [20, 50, 200, 1000, 2000]
TERMS = ["gasSource", "psi", "collisionalStresses", "collisionalDissipation", "dragDissipation",
         "shearProduction", "conduction", "dragFluctuations", "sourceFluctuations"]


def points(quick=False):
    """[(label, [key=value overrides])] of the map; quick: the test slice (all
    e values at the paper's point, the dilute and dense extremes of G_s)."""
    singles = [("e", "particles.e", E), ("G_s", "operating.Gs", GS), ("V_s", "operating.Vs", VS),
               ("d", "particles.d", D), ("specularity", "wall.specularity", PHI), ("e_w", "wall.e_w", EW),
               ("cells", "grid.cells", GRID)]
    if quick:
        singles = [("e", "particles.e", E), ("G_s", "operating.Gs", [5, 1000])]
    out = []
    for name, key, vals in singles:
        for v in vals:
            out.append(("%s = %g" % (name, v), ["%s=%g" % (key, v)]))
    if not quick:
        out.append(("gas wall = wallFunction", ["wall.gas=wallFunction", "grid.clustering=0", "grid.cells=50"]))
        for t in TERMS:
            out.append(("%s off" % t, ["model.%s=off" % t]))
        pairs = [("e", "particles.e", E, "G_s", "operating.Gs", GS),
                 ("e", "particles.e", E, "specularity", "wall.specularity", PHI),
                 ("V_s", "operating.Vs", VS, "G_s", "operating.Gs", GS)]
        for n1, k1, v1s, n2, k2, v2s in pairs:
            for a in v1s:
                for b in v2s:
                    out.append(("%s = %g, %s = %g" % (n1, a, n2, b), ["%s=%g" % (k1, a), "%s=%g" % (k2, b)]))
    return out


def slice_points(n=20):
    """n points of the full map at evenly spaced indices i * len // n (a fixed
    slice, not chosen by hand)."""
    pts = points()
    return [pts[i * len(pts) // n] for i in range(n)]
