"""riserlib: the one Python package of the project's scripts and tests.

Standard library only. The scripts in scripts/ import it as ``import riserlib``
(their own directory is on sys.path when they run); the tests get it through
PYTHONPATH=<top>/scripts, which ./Alltest and tests/standalone/Alltest set.

Modules (everything below is also available as riserlib.<name>):
  paths     TOP, BIN (build/bin/riser1d), TUT (tutorials/standalone),
            RISER_TUT (tutorials/riser), WORK (build/validation), DOCS
  runner    case_dir, run (riser1d on a copy of a tutorial), solve_copy (riser1d
            on a copy of any riserDict), sh (a command that must succeed)
  io        profiles, sweep_rows, read_csv_rows, read_data, table
  curves    interp, rel_l2, rel_l2_on_samples, rel_l2_weighted
  plot      gnuplot
  foam      readers of ASCII OpenFOAM output (dictionaries, fields, time series)
  stability the stability map's points (scripts/stability-map)
  inproc    module, tutorial_case, solve (in-process solves through python/ktc)
"""
from .paths import TOP, BIN, TUT, RISER_TUT, WORK, DOCS
from .runner import case_dir, run, solve_copy, sh
from .io import profiles, sweep_rows, read_csv_rows, read_data, table
from .curves import interp, rel_l2, rel_l2_on_samples, rel_l2_weighted
from .plot import gnuplot
from .inproc import module, tutorial_case, solve

__all__ = ["TOP", "BIN", "TUT", "RISER_TUT", "WORK", "DOCS", "case_dir", "run", "solve_copy", "sh",
           "profiles", "sweep_rows", "read_csv_rows", "read_data", "table", "interp", "rel_l2",
           "rel_l2_on_samples", "rel_l2_weighted", "gnuplot", "module", "tutorial_case", "solve"]
