"""The Python package installed with pip, as a user installs it (README.md).

Creates a virtual environment (python3 -m venv --system-site-packages, so
that Debian's numpy is seen), installs the repository into it offline
(pip install --no-build-isolation --no-index, with Debian's python3-pip,
python3-setuptools and python3-wheel; no pip configuration of this machine),
then solves a case from outside the repository without PYTHONPATH: the
module and its libktcriser must be the installed copies, and the result the
in-tree module's. Prints PASS/FAIL lines (python/<name>); exits non-zero on
a failure. Run: tests/python/Alltest.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import traceback

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
WORK = tempfile.mkdtemp(prefix="ktc-pyinstall-")
VENV = os.path.join(WORK, "venv")
failures = 0
state = {}


def check(name):
    def deco(fn):
        global failures
        try:
            detail = fn()
            print("PASS python/%s%s" % (name, (": " + detail) if detail else ""))
        except Exception as e:  # noqa: BLE001
            failures += 1
            tb = traceback.format_exc().strip().splitlines()
            print("FAIL python/%s: %s (%s)" % (name, e, tb[-3].strip() if len(tb) > 2 else ""))
        return fn
    return deco


def clean_env():
    """The environment of a user's shell: no PYTHONPATH, no pip settings of
    this machine (configuration file, extra wheel folders, index)."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("PIP_") and k not in ("PYTHONPATH", "PYTHONHOME")}
    env["PIP_CONFIG_FILE"] = os.devnull
    env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    return env


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, env=clean_env(), cwd=WORK, **kw)


@check("pip_install_offline_into_a_venv")
def _install():
    p = run([sys.executable, "-m", "venv", "--system-site-packages", VENV])
    assert p.returncode == 0, "python3 -m venv failed (Debian: python3-venv, scripts/install-deps): %s" % (
        p.stderr.strip()[-400:])
    pip = os.path.join(VENV, "bin", "pip")
    p = run([pip, "install", "--no-build-isolation", "--no-index", TOP], timeout=600)
    assert p.returncode == 0, "pip install failed:\n%s" % (p.stdout[-1500:] + p.stderr[-1500:])
    state["installed"] = True
    wheel = [ln for ln in p.stdout.splitlines() if "Created wheel for ktc" in ln]
    assert wheel and "linux" in wheel[0], "no platform wheel built: %s" % wheel
    return wheel[0].split("filename=")[1].split()[0]


@check("installed_module_solves_outside_the_repository")
def _solve():
    assert state.get("installed"), "not installed (see pip_install_offline_into_a_venv)"
    code = ("import json, ktc\nr = ktc.solve(R=0.027, Vs=10, Gs=300)\n"
            "print(json.dumps({'file': ktc.__file__, 'lib': ktc.library_path(), 'dpdz': r.dpdz,"
            " 'eps0': float(r.eps[0]), 'model': r.model, 'version': ktc.__version__}))")
    p = run([os.path.join(VENV, "bin", "python"), "-c", code])
    assert p.returncode == 0, p.stderr.strip()[-800:]
    got = json.loads(p.stdout)
    venv = os.path.realpath(VENV)
    pkg = os.path.dirname(os.path.realpath(got["file"]))
    assert pkg.startswith(venv + os.sep), "imported %s, not the venv's copy" % got["file"]
    assert os.path.realpath(got["lib"]) == os.path.join(pkg, "libktcriser.so"), \
        "library %s, not the one installed next to the module (%s)" % (got["lib"], pkg)
    # libktcriser finds libktc next to itself, not in the checkout's build/lib
    ldd = subprocess.run(["ldd", got["lib"]], capture_output=True, text=True).stdout
    line = [ln for ln in ldd.splitlines() if "libktc.so" in ln]
    assert line and os.path.join(pkg, "libktc.so") in line[0], "libktc.so resolved as %s" % line
    sys.path.insert(0, os.path.join(TOP, "python"))
    import ktc  # the in-tree module, for the reference numbers
    ref = ktc.solve(R=0.027, Vs=10, Gs=300)
    assert got["dpdz"] == ref.dpdz and got["eps0"] == float(ref.eps[0]), (got["dpdz"], ref.dpdz)
    assert got["model"] == ref.model, "model blocks differ"
    assert got["version"] == ktc.__version__
    return "-dP/dz = %.10g Pa/m from %s (as the in-tree module)" % (got["dpdz"], os.path.relpath(got["file"], venv))


@check("pip_build_products_are_git_ignored")
def _ignored():
    assert state.get("installed"), "not installed (see pip_install_offline_into_a_venv)"
    if not os.path.isdir(os.path.join(TOP, ".git")) and not os.path.isfile(os.path.join(TOP, ".git")):
        return "not a git checkout: nothing to check"
    p = subprocess.run(["git", "-C", TOP, "status", "--porcelain", "--untracked-files=all", "--", "build", "python",
                        "dist"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    bad = [ln for ln in p.stdout.splitlines() if ln.startswith("??")]
    assert not bad, "pip left untracked files that .gitignore does not cover: %s" % bad[:5]
    made = [d for d in ("python/ktc.egg-info", "build/python") if os.path.exists(os.path.join(TOP, d))]
    return "%s ignored" % (", ".join(made) or "no build products")


shutil.rmtree(WORK, ignore_errors=True)
sys.exit(1 if failures else 0)
