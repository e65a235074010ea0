"""Build step of the Python package ktc (metadata: pyproject.toml).

`pip install --no-build-isolation .` runs this: it builds libktc and
libktcriser with the project's Makefiles (make -C closures-c, make -C
standalone, into build/ as ./Allwmake does; KTC_JOBS sets make's -j, 2 by
default) and copies the two shared libraries into the package, next to
ktc/__init__.py, where the module looks for them first when installed.
libktcriser.so finds libktc.so next to itself (its run path is $ORIGIN);
GSL comes from the system (Debian: libgsl27, installed with libgsl-dev).
"""
import os
import shutil
import subprocess

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.dist import Distribution

TOP = os.path.dirname(os.path.abspath(__file__))
LIBS = ("libktcriser.so", "libktc.so")


def build_c():
    """Build the C libraries; returns their paths."""
    jobs = os.environ.get("KTC_JOBS", "2")
    for sub in ("closures-c", "standalone"):
        cmd = ["make", "-s", "-j", jobs, "-C", os.path.join(TOP, sub)]
        print("ktc: " + " ".join(cmd), flush=True)
        try:
            subprocess.check_call(cmd)
        except (OSError, subprocess.CalledProcessError) as e:
            raise SystemExit("ktc: building the C libraries failed (%s): %s; scripts/install-deps installs "
                             "the Debian packages the build needs (build-essential, pkg-config, libgsl-dev)"
                             % (" ".join(cmd), e))
    paths = [os.path.join(TOP, "build", "lib", n) for n in LIBS]
    for p in paths:
        if not os.path.exists(p):
            raise SystemExit("ktc: the C build did not produce %s" % p)
    return paths


class BuildPyWithLibrary(build_py):
    """build_py, then the C libraries into the built package."""

    def run(self):
        super().run()
        dest = os.path.join(self.build_lib, "ktc")
        os.makedirs(dest, exist_ok=True)
        for p in build_c():
            shutil.copy2(p, os.path.join(dest, os.path.basename(p)))


class BinaryDistribution(Distribution):
    """The package carries a shared library: a platform wheel, not 'any'."""

    def has_ext_modules(self):
        return True


# setuptools' own build tree under build/python, apart from the C build's build/lib
setup(cmdclass={"build_py": BuildPyWithLibrary}, distclass=BinaryDistribution,
      options={"build": {"build_base": os.path.join("build", "python")}})
