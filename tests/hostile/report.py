"""Prints the hostile suite's figures (one table per run of the suite) and fails when any test
recorded a crash or a test recorded nothing."""
import json
import os
import sys

fig = sys.argv[1]
rows = []
for name in sorted(os.listdir(fig)) if os.path.isdir(fig) else []:
    with open(os.path.join(fig, name)) as f:
        rows += [json.loads(line) for line in f if line.strip()]
if not rows:
    print("no figures recorded: did the hostile tests run?")
    sys.exit(1)


def fmt(v):
    return "-" if v is None else ("%.2f" % v if isinstance(v, float) else str(v))


print("%-10s %-42s %8s %7s %10s %10s %6s  %s" % ("interface", "test", "inputs", "crashes",
                                                "late/s q", "late/s h", "lost", "note"))
tot = {}
for r in rows:
    print("%-10s %-42s %8d %7d %10s %10s %6s  %s" % (r["interface"], r["test"][:42], r["inputs"],
                                                   r["crashes"], fmt(r["quiet_late"]),
                                                   fmt(r["hostile_late"]), fmt(r["lost"]),
                                                   r["note"]))
    t = tot.setdefault(r["interface"], [0, 0, 0])
    t[0] += r["inputs"]
    t[1] += r["crashes"]
    t[2] += r["lost"] or 0
print()
for k, (inputs, crashes, lost) in sorted(tot.items()):
    print("%-10s %8d inputs, %d crashes, %d lost" % (k, inputs, crashes, lost))
crashes = sum(t[1] for t in tot.values())
print("total: %d inputs, %d crashes" % (sum(t[0] for t in tot.values()), crashes))
sys.exit(1 if crashes else 0)
