#!/usr/bin/env python3
"""Compares two recordings of the same run sample by sample (issue 14): e.g. one made by the
build before a change of the recorder and one made by the build after it, of the same
`artss run --until SPAN --record FILE`. Through the documented view `sample` (one row per sample:
name, t_ns, valid, eng), every entry's samples must be the same times, validity and values, bit
for bit (a value is compared as the 8 bytes of its double; SQLite keeps an integral value as an
integer, so 0 and -0 read back alike in both), and the TM packets the same (seq, t_ns, bytes).
Entries that measure the wall clock (SIM.SPEED, SIM.LOAD: recorded when they change, so at
times of their own too) differ from run to run and are left out (`--skip`, the default).

usage: bench/rec_compare.py A.db B.db [--skip NAME,NAME]
Exit status 0 when the two are the same, 1 with the first differences printed, 2 when one cannot
be opened."""
import sqlite3
import struct
import sys


def samples(con, name):
    return con.execute("SELECT t_ns, valid, eng FROM sample WHERE name = ? ORDER BY t_ns",
                       (name,)).fetchall()


def bits(v):
    return None if v is None else struct.pack("<d", float(v))


def main():
    args = sys.argv[1:]
    skip = {"SIM.SPEED", "SIM.LOAD"}
    if "--skip" in args:
        k = args.index("--skip")
        skip = set(args[k + 1].split(",")) if args[k + 1] else set()
        del args[k:k + 2]
    if len(args) != 2:
        sys.exit(__doc__)
    try:
        a, b = (sqlite3.connect("file:%s?mode=ro" % p, uri=True) for p in args)
    except sqlite3.OperationalError as e:
        print("cannot open %s: %s" % (" or ".join(args), e))
        return 2
    bad = 0
    pa = a.execute("SELECT id, name, unit, rule FROM param ORDER BY id").fetchall()
    pb = b.execute("SELECT id, name, unit, rule FROM param ORDER BY id").fetchall()
    if pa != pb:
        print("param tables differ: %d against %d entries" % (len(pa), len(pb)))
        return 1
    n = 0
    for _, name, _, _ in pa:
        if name in skip:
            continue
        sa, sb = samples(a, name), samples(b, name)
        n += len(sa)
        if len(sa) != len(sb):
            print("%s: %d samples against %d" % (name, len(sa), len(sb)))
            bad += 1
        for x, y in zip(sa, sb):
            if x[:2] != y[:2] or bits(x[2]) != bits(y[2]):
                print("%s: first difference %r against %r" % (name, x, y))
                bad += 1
                break
    ta = a.execute("SELECT seq, t_ns, data FROM tm ORDER BY seq").fetchall()
    tb = b.execute("SELECT seq, t_ns, data FROM tm ORDER BY seq").fetchall()
    if ta != tb:
        print("tm packets differ: %d against %d" % (len(ta), len(tb)))
        bad += 1
    print("%s: %d entries, %d samples, %d TM packets%s" %
          ("same" if bad == 0 else "DIFFERENT", len(pa), n, len(ta),
           "" if not skip else " (%s left out)" % ", ".join(sorted(skip))))
    return 0 if bad == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
