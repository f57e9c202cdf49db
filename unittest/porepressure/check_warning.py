"""A deck that must run to the end (exit 0) and whose screen/log has (or, with --absent,
has not) a WARNING line containing the given text.
usage: check_warning.py [--absent] TEXT..."""
import sys

absent = "--absent" in sys.argv[1:]
expected = " ".join(a for a in sys.argv[1:] if a != "--absent")
rc = int(open("returncode").read().strip())
assert rc == 0, f"deck exited with {rc}"
text = ""
for f in ("screen.txt", "log.lammps"):
    try:
        text += open(f, errors="replace").read()
    except FileNotFoundError:
        pass
hits = [l for l in text.splitlines() if "WARNING" in l and expected in l]
if absent:
    assert not hits, f"unexpected warning: {hits[0]}"
else:
    assert hits, f"no WARNING containing {expected!r}"
print("OK:", hits[0] if hits else f"no warning {expected!r}")
