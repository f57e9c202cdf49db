"""The fix's cost line (post_run): printed once per run (rank 0 only, whatever the rank
count), with the number of pressure updates of that run, and times that make sense
(0 <= time in the fix <= run time, the share matching them).
usage: check_cost_line.py N1 N2 ...   (the expected update counts, one per run)"""
import re
import sys

expected = [int(a) for a in sys.argv[1:]]
rc = int(open("returncode").read().strip())
assert rc == 0, f"deck exited with {rc}"
pat = re.compile(r"^Fix sp/porepressure: (\d+) pressure updates, ([0-9.eE+-]+) s in the fix of "
                 r"([0-9.eE+-]+) s run time \(([0-9.]+)%")
lines = [l for l in open("log.lammps", errors="replace").read().splitlines() if pat.match(l)]
assert len(lines) == len(expected), f"{len(lines)} cost lines, expected {len(expected)}: {lines}"
for line, n in zip(lines, expected):
    m = pat.match(line)
    nupd, tfix, trun, share = int(m.group(1)), float(m.group(2)), float(m.group(3)), float(m.group(4))
    assert nupd == n, f"{nupd} updates reported, expected {n}: {line}"
    assert 0.0 <= tfix <= trun, f"time in the fix {tfix} s outside [0, run time {trun} s]"
    assert abs(share - 100.0 * tfix / trun) <= 0.1 + 1e-3 * share, f"share {share}% does not match {line}"
print("OK:", lines)
