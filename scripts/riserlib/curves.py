"""Profile arithmetic: linear interpolation and relative L2 differences.

All three differences are ||f - f_ref|| / ||f_ref|| with a weighted discrete
norm ||g||^2 = sum_i w_i g_i^2; they differ in where the sum is taken and in
the weight:

  rel_l2             on the reference's points, f interpolated there,
                     w_i = r_i (the r dr weight of a radial profile on a
                     uniform grid) or 1;
  rel_l2_on_samples  on f's own points (e.g. CFD cell centres), the
                     reference interpolated there, w_i = r_i;
  rel_l2_weighted    two profiles on the same points with given weights
                     (e.g. cell volumes, the exact r dr of each cell).

They are different measures and give different numbers for the same pair of
profiles; each script uses the one its documents describe.
"""
import math


def interp(x, xs, ys):
    """Linear interpolation of (xs, ys) (xs increasing) at x, constant beyond
    the ends."""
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


def rel_l2_weighted(ys, ys_ref, ws):
    """sqrt(sum w (y - y_ref)^2 / sum w y_ref^2) over common points; nan if
    the reference has zero norm."""
    num = den = 0.0
    for y, yr, w in zip(ys, ys_ref, ws):
        d = y - yr
        num += w * d * d
        den += w * yr ** 2
    return math.sqrt(num / den) if den > 0 else float("nan")


def rel_l2(xs_a, ys_a, xs_ref, ys_ref, weight_r=True):
    """Relative L2 difference of profile a against a reference profile on the
    reference's points (a interpolated linearly), weight r (weight_r) or 1."""
    ya = [interp(x, xs_a, ys_a) for x in xs_ref]
    return rel_l2_weighted(ya, ys_ref, xs_ref if weight_r else [1.0] * len(xs_ref))


def rel_l2_on_samples(xs, ys, xs_ref, ys_ref):
    """Relative L2 difference of sampled values (xs, ys), e.g. CFD cell
    centres, against a reference profile interpolated linearly at xs, weight
    r = xs (the r dr weight on the samples)."""
    yr = [interp(x, xs_ref, ys_ref) for x in xs]
    return rel_l2_weighted(ys, yr, xs)
