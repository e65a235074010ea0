"""Reading riser1d's and the measured data's files; markdown tables."""
import csv
import os


def read_csv_rows(path):
    """A CSV file with a header as a list of dicts (strings)."""
    with open(path) as f:
        return list(csv.DictReader(f))


def profiles(dirpath):
    """dirpath/profiles.csv as a dict of column name -> list of floats."""
    rows = read_csv_rows(os.path.join(dirpath, "profiles.csv"))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def sweep_rows(dirpath):
    """dirpath/sweep.csv (riser1d --sweep) as a list of dicts (strings)."""
    return read_csv_rows(os.path.join(dirpath, "sweep.csv"))


def read_data(path):
    """Two-column measured data (r/R, value); negative r/R folded onto r/R > 0."""
    pts = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            a, b = line.split(",")[:2]
            pts.append((abs(float(a)), float(b)))
    pts.sort()
    return [p[0] for p in pts], [p[1] for p in pts]


def table(header, rows):
    """A markdown table as a string."""
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        out.append("| " + " | ".join(str(c) for c in r) + " |")
    return "\n".join(out)
