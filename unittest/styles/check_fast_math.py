"""PORE_SP refuses -ffast-math (src/PORE_SP/sp_ieee.h says why): every .cpp file of the
package includes sp_ieee.h, which is a compile error under -ffast-math and under
-ffinite-math-only, and compiles with -ffast-math -fno-fast-math (the fix for LIGGGHTS'
own CMake build, whose flags for gcc contain -ffast-math).
usage: check_fast_math.py REPO_ROOT CXX"""
import glob
import os
import subprocess
import sys

repo, cxx = sys.argv[1], sys.argv[2]
pkg = os.path.join(repo, "src", "PORE_SP")
cpps = sorted(glob.glob(f"{pkg}/*.cpp") + glob.glob(f"{pkg}/lammps/*.cpp"))
assert cpps
for f in cpps:
    assert '#include "sp_ieee.h"' in open(f).read(), f"{f} does not include sp_ieee.h"
print(f"{len(cpps)} .cpp files include sp_ieee.h")
hdr = os.path.join(pkg, "sp_ieee.h")
for flags, ok in (([], True), (["-ffast-math"], False), (["-ffinite-math-only"], False),
                  (["-ffast-math", "-fno-fast-math"], True), (["-O3", "-ffast-math"], False)):
    r = subprocess.run([cxx, "-x", "c++", "-fsyntax-only"] + flags + [hdr],
                       capture_output=True, text=True)
    print(" ".join(flags) or "(no flags)", "->", "compiles" if r.returncode == 0 else "refused")
    assert (r.returncode == 0) == ok, (flags, r.stderr)
    if not ok:
        assert "PORE_SP needs IEEE inf and NaN" in r.stderr, r.stderr
print("OK")
