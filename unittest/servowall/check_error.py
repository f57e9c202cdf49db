"""Bad-input decks: the deck must have failed, with an ERROR line containing the
expected text (argv after --expect-error)."""
import os
import sys

args = [a for a in sys.argv[1:] if a != "--expect-error"]
assert "--expect-error" in sys.argv[1:], "run with --expect-error"
expected = " ".join(args)
rc = int(open("returncode").read().strip())
assert rc != 0, f"deck exited with 0, expected an error containing {expected!r}"
text = ""
for f in ("screen.txt", "log.lammps"):
    if os.path.exists(f):
        text += open(f, errors="replace").read()
errors = [l for l in text.splitlines() if "ERROR" in l]
assert errors, "no ERROR line in screen/log"
assert any(expected in l for l in errors), f"expected {expected!r} in ERROR lines, got {errors}"
print("OK:", [l for l in errors if expected in l][0])
