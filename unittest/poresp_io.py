"""Readers shared by the deck checkers: thermo blocks of a LIGGGHTS log and
`dump custom` text files. Only the standard library and numpy."""
import numpy as np


def thermo(logfile="log.lammps"):
    """All thermo blocks of a log, concatenated: dict column -> numpy array.
    LIGGGHTS names the columns of f_ID[n], c_ID and v_name without the prefix, LAMMPS
    with it; a prefixed column is also found under the LIGGGHTS name, so one checker
    reads both hosts' logs. A later block whose header extends the first one's (columns
    appended, e.g. a fluid's columns from stage 2 on) is kept; its new columns are NaN
    before it. Blocks with another header are skipped."""
    cols, rows = None, []
    with open(logfile, errors="replace") as fh:
        lines = fh.read().splitlines()
    i = 0
    while i < len(lines):
        ln = lines[i].split()
        if ln and ln[0] == "Step":
            hdr = ln
            if cols is None:
                cols = hdr
            elif len(hdr) > len(cols) and hdr[:len(cols)] == cols:
                rows = [r + [float("nan")] * (len(hdr) - len(cols)) for r in rows]
                cols = hdr
            i += 1
            while i < len(lines):
                parts = lines[i].split()
                if not parts or parts[0].startswith("Loop") or parts[0] == "WARNING:":
                    break
                try:
                    vals = [float(v) for v in parts]
                except ValueError:
                    break
                if len(vals) == len(hdr) and hdr == cols:
                    rows.append(vals)
                i += 1
        i += 1
    if cols is None:
        raise AssertionError(f"no thermo output in {logfile}")
    arr = np.array(rows)
    out = {c: arr[:, k] for k, c in enumerate(cols)}
    for k, c in enumerate(cols):
        if c[:2] in ("f_", "c_", "v_") and c[2:] not in out:
            out[c[2:]] = arr[:, k]
    return out


def dump(path):
    """One-snapshot `dump custom` text file: dict column -> array, sorted by id."""
    with open(path) as fh:
        lines = fh.read().splitlines()
    k = [i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")][-1]
    names = lines[k].split()[2:]
    data = np.array([[float(v) for v in l.split()] for l in lines[k + 1:] if l.strip()])
    d = {n: data[:, c] for c, n in enumerate(names)}
    if "id" in d:
        order = np.argsort(d["id"])
        d = {n: v[order] for n, v in d.items()}
    return d


def log_text(path="log.lammps"):
    with open(path, errors="replace") as fh:
        return fh.read()
