"""In-process solves through the ktc Python module (python/ktc over
libktcriser): no case folders, no files. ktc uses numpy where installed."""
import os
import sys

from .paths import TOP, TUT

_PY = os.path.join(TOP, "python")
if _PY not in sys.path:
    sys.path.insert(0, _PY)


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
    status 0 / 1 / 3, ktc.Result or None, message). A failed solve's message
    is the library's (its diagnosis first, which design.classify reads), not
    the exception's text (the one-line reason, then the library's message)."""
    ktc = module()
    try:
        return 0, ktc.Solver(case).solve(), ""
    except ktc.CaseError as e:
        return 1, None, str(e)
    except ktc.SolveError as e:
        return 3, e.result, e.details
