#!/usr/bin/env python3
"""Pack the fuzz_closures corpus into few files.

fuzz_closures reads its input as independent records (one closure call
each, no state between them; layout in fuzz_closures.c), so the records of
many small corpus files can be concatenated into one file without changing
what they exercise. Each record is first normalised so that it consumes a
fixed number of bytes (a truncated argument becomes tag 3, "nominal", which
is what the target does with it), then records are deduplicated and written
64 per file (the target reads at most 64 records per input).

    pack_closures.py CORPUS_DIR      rewrites the hash-named files of
                                     CORPUS_DIR as packed-NNN files; the
                                     hand-named seeds are left alone
"""
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
CALLS = os.path.join(HERE, "..", "c", "ktc_calls.h")
MAX_RECORDS = 64


def case_nargs():
    text = open(CALLS).read()
    table = text[text.index("kc_cases[] = {"):]
    return [int(n) for n in re.findall(r'^\s*\{"[A-Za-z_0-9]+", (\d+),', table, re.M)]


def records(data, nargs):
    ncases = len(nargs)
    out, p, n = [], 0, len(data)
    while len(out) < MAX_RECORDS and p + 2 <= n:
        fb, mb = data[p], data[p + 1]
        p += 2
        rec = bytearray([fb, mb])
        for _ in range(nargs[fb % ncases]):
            if p >= n:
                rec.append(3)
                continue
            t = data[p]
            p += 1
            if t % 4 == 0:
                if n - p >= 8:
                    rec.append(t)
                    rec += data[p:p + 8]
                    p += 8
                else:
                    rec.append(3)
            elif t % 4 == 2:
                if p < n:
                    rec += bytes([t, data[p]])
                    p += 1
                else:
                    rec.append(3)
            else:
                rec.append(t)
        out.append(bytes(rec))
    return out


def main():
    d = sys.argv[1]
    nargs = case_nargs()
    hashed = sorted(f for f in os.listdir(d) if re.fullmatch(r"[0-9a-f]{40}|packed-\d+", f))
    seen, recs = set(), []
    for f in hashed:
        for r in records(open(os.path.join(d, f), "rb").read(), nargs):
            if r not in seen:
                seen.add(r)
                recs.append(r)
    for f in hashed:
        os.remove(os.path.join(d, f))
    for i in range(0, len(recs), MAX_RECORDS):
        with open(os.path.join(d, "packed-%03d" % (i // MAX_RECORDS)), "wb") as fh:
            fh.write(b"".join(recs[i:i + MAX_RECORDS]))
    print("pack_closures: %d files, %d distinct records -> %d packed files"
          % (len(hashed), len(recs), (len(recs) + MAX_RECORDS - 1) // MAX_RECORDS))


if __name__ == "__main__":
    main()
