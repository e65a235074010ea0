"""Paths of the source tree (derived from this file's location)."""
import os

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = os.path.join(TOP, "build", "bin", "riser1d")
TUT = os.path.join(TOP, "tutorials", "standalone")
RISER_TUT = os.path.join(TOP, "tutorials", "riser")
WORK = os.path.join(TOP, "build", "validation")
DOCS = os.path.join(TOP, "docs")
