"""The design-space map (scripts/design-space-map): a low-discrepancy sample
of riser cases over the whole design space, each solved in-process and
classified.

The sample is GSL's Sobol sequence (gsl_qrng_sobol, through ctypes on the
libgsl the project already links; no other package). Each Sobol point u in
[0, 1)^10 maps to one case of the paper's case file (tutorials/standalone/
paper_Vs10_Gs300) with these keys changed:

  u0  R            10 - 300 mm, logarithmic
  u1  particles.d  50 - 1000 um, logarithmic
  u2  particles.rho 1000 - 4000 kg/m3, linear
  u3  operating.Vs 3 - 25 m/s, logarithmic
  u4  loading G_s / (rho_g V_s) 0.1 - 30, logarithmic (G_s follows)
  u5  particles.e  0.8 - 1, linear
  u6  wall.e_w     0.7 - 1, linear (both wall models use it)
  u7  wall.specularity 0 - 0.5, linear (only Johnson-Jackson uses it:
      sampled only with model.preset asWritten)
  u8  geometry     pipe (u8 < 0.5) or channel
  u9  model.gasSource on (u9 < 0.5) or off

Every other key keeps the preset's default (the recommended set:
Jenkins-Louge wall with its friction 0.092, Hrenya-Sinclair free path, the
finite-core mixing length, the paper's source form)."""
import ctypes
import ctypes.util
import math

DIM = 10
RHO_G, MU, G = 1.2, 1.8e-5, 9.81
LIMIT = 10.0   # time limit of each solve, s

# classes of the outcome of one point
CONVERGED = "converged"
CHOKED = "choked (fold found)"
NO_SOLUTION = "no fully developed solution (T vanishes without the source)"
PACKED = "packed (the solids reach eps_max on the path)"
NUMERICAL = "numerical failure"
VIOLATED = "converged but an invariant fails"
REJECTED = "input rejected"
PHYSICAL = (CHOKED, NO_SOLUTION, PACKED)


def sobol(n, skip=0):
    """n points of GSL's Sobol sequence in [0, 1)^DIM after skipping the
    first `skip` (the seed of the map)."""
    lib = ctypes.CDLL(ctypes.util.find_library("gsl") or "libgsl.so", mode=ctypes.RTLD_GLOBAL)
    lib.gsl_qrng_alloc.restype = ctypes.c_void_p
    lib.gsl_qrng_alloc.argtypes = [ctypes.c_void_p, ctypes.c_uint]
    lib.gsl_qrng_get.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_double)]
    lib.gsl_qrng_free.argtypes = [ctypes.c_void_p]
    q = lib.gsl_qrng_alloc(ctypes.c_void_p.in_dll(lib, "gsl_qrng_sobol").value, DIM)
    buf = (ctypes.c_double * DIM)()
    out = []
    for i in range(n + skip):
        lib.gsl_qrng_get(q, buf)
        if i >= skip:
            out.append(list(buf))
    lib.gsl_qrng_free(q)
    return out


def _log(u, a, b):
    return a * (b / a) ** u


def case_of(u, preset="recommended"):
    """The case of Sobol point u: (dict of physical values, [key=value overrides])."""
    p = {"R": _log(u[0], 0.010, 0.300), "d": _log(u[1], 50e-6, 1000e-6), "rho_s": 1000 + 3000 * u[2],
         "Vs": _log(u[3], 3.0, 25.0), "loading": _log(u[4], 0.1, 30.0), "e": 0.8 + 0.2 * u[5],
         "e_w": 0.7 + 0.3 * u[6], "geometry": "pipe" if u[8] < 0.5 else "channel",
         "source": "on" if u[9] < 0.5 else "off", "preset": preset}
    p["Gs"] = p["loading"] * RHO_G * p["Vs"]
    ov = ["model.preset=%s" % preset, "geometry=%s" % p["geometry"], "R=%.6g" % p["R"], "particles.d=%.6g" % p["d"],
          "particles.rho=%.6g" % p["rho_s"], "operating.Vs=%.6g" % p["Vs"], "operating.Gs=%.6g" % p["Gs"],
          "particles.e=%.6g" % p["e"], "wall.e_w=%.6g" % p["e_w"], "model.gasSource=%s" % p["source"],
          "solver.timeLimit=%g" % LIMIT]
    if preset == "asWritten":
        p["specularity"] = 0.5 * u[7]
        ov.append("wall.specularity=%.6g" % p["specularity"])
    return p, ov


def groups(p):
    """Dimensionless groups of a case: Froude V_s / sqrt(g D) (D = 2R, the
    diameter or the channel width), loading G_s / (rho_g V_s), Stokes
    rho_s d^2 V_s / (18 mu D), R/d."""
    D = 2.0 * p["R"]
    return {"Fr": p["Vs"] / math.sqrt(G * D), "loading": p["loading"],
            "St": p["rho_s"] * p["d"] ** 2 * p["Vs"] / (18.0 * MU * D), "R_over_d": p["R"] / p["d"]}


def classify(message):
    """The class of a failed solve from the solver's message (its diagnosis
    comes first: 'choked: ...', 'no fully developed solution: ...',
    'packed: ...', 'numerical failure ...')."""
    m = message.split(": ", 1)[1] if message.startswith("no converged solution for") else message
    if m.startswith("choked:"):
        return CHOKED
    if m.startswith("no fully developed solution"):
        return NO_SOLUTION
    if m.startswith("packed:"):
        return PACKED
    return NUMERICAL


def invariants(case, s):
    """True if a converged result keeps every invariant: flux errors below
    1e-8, 0 < eps < eps_max, T > 0, finite profiles, the energy balance within
    the bound the residual tolerance implies."""
    p, q = s.profiles, s.summary
    eps_max = float(case.get("particles.eps_max"))
    finite = all(math.isfinite(v) for col in p.values() for v in col)
    return (finite and q["flux_error_solids_rel"] < 1e-8 and q["flux_error_gas_rel"] < 1e-8
            and all(0 < e < eps_max for e in p["eps"]) and all(t > 0 for t in p["T_m2_per_s2"])
            and q["energy_balance_W_per_m.relative_imbalance"]
            <= q["energy_balance_W_per_m.imbalance_bound_from_tolerance"])


def solve_point(args):
    """Solve point (index, u, preset) in-process; returns a dict with the
    case values, groups, class, time, strategy, message."""
    import time
    from .inproc import module, tutorial_case, solve
    index, u, preset = args
    p, ov = case_of(u, preset)
    res = {"index": index, "p": p, "g": groups(p)}
    t1 = time.time()
    try:
        case = tutorial_case("paper_Vs10_Gs300", ov)
        rc, s, err = solve(case)
    except module().CaseError as e:
        case, rc, s, err = None, 1, None, str(e)
    res["wall"] = time.time() - t1
    if rc == 0 and s is not None and s.converged:
        res["cls"] = CONVERGED if invariants(case, s) else VIOLATED
        res["strategy"] = s.strategy
        res["its"] = s.summary["newton_iterations"]
        res["dpdz"] = s.summary["dpdz_Pa_per_m"]
        res["mean_eps"] = s.summary["mean_solids_fraction"]
        res["message"] = ""
    else:
        res["cls"] = REJECTED if rc == 1 else classify(err)
        res["strategy"] = s.strategy if s is not None else ""
        res["message"] = err
        res["profiles_left"] = bool(s is not None and s.profiles)
    return res
