"""src/PORE_SP as a LAMMPS source-tree package (src/PORE_SP/lammps/install-into-lammps.sh),
checked on a skeleton tree (src/lammps.cpp, cmake/CMakeLists.txt with a 2021-style
STANDARD_PACKAGES list), without compiling LAMMPS:
- PORE_SP is added to STANDARD_PACKAGES once (the script run twice);
- src/PORE_SP holds the LAMMPS adapters, the core and Install.sh, no LIGGGHTS adapter;
- the styles are found the way LAMMPS' CMake and Make.sh find them (fix_*.h files
  containing FIX_CLASS, pair_*.h containing PAIR_CLASS), each file = style = class;
- every quoted include of the package resolves inside it or to a LAMMPS base header
  that Debian's liblammps-dev installs (the package needs nothing else of LAMMPS);
- the make build's Install.sh 1 copies the files into src/, Install.sh 0 removes them;
- the script run again on a tree with the make build's copies in src/ replaces them and
  removes the copies of files the new package no longer has.
usage: check_package_install.py REPO_ROOT LAMMPS_INCLUDE_DIR"""
import os
import re
import shutil
import subprocess
import sys

repo, lmpinc = sys.argv[1], sys.argv[2]
tree = os.path.abspath("lammps-skeleton")
shutil.rmtree(tree, ignore_errors=True)
os.makedirs(f"{tree}/src")
os.makedirs(f"{tree}/cmake")
open(f"{tree}/src/lammps.cpp", "w").close()
with open(f"{tree}/cmake/CMakeLists.txt", "w") as fh:
    fh.write("set(STANDARD_PACKAGES\n  ASPHERE\n  GRANULAR\n  YAFF)\n\nforeach(PKG ${STANDARD_PACKAGES})\nendforeach()\n")
script = f"{repo}/src/PORE_SP/lammps/install-into-lammps.sh"
for _ in range(2):
    subprocess.run(["sh", script, tree], check=True)

cml = open(f"{tree}/cmake/CMakeLists.txt").read()
block = cml[cml.index("set(STANDARD_PACKAGES"):]
block = block[:block.index(")") + 1]
names = block.replace("set(", "").replace(")", "").split()[1:]
assert names == ["ASPHERE", "GRANULAR", "YAFF", "PORE_SP"], names
print("STANDARD_PACKAGES:", " ".join(names))

pkg = f"{tree}/src/PORE_SP"
files = sorted(os.listdir(pkg))
core = sorted(f for f in os.listdir(f"{repo}/src/PORE_SP") if re.match(r"(sp_.*\.(h|cpp)|bond_gran_.*\.h)$", f))
adapters = sorted(f for f in os.listdir(f"{repo}/src/PORE_SP/lammps") if re.search(r"\.(h|cpp)$", f))
assert files == sorted(core + adapters + ["Install.sh"]), files
for f in adapters:  # the LAMMPS adapters, not the LIGGGHTS ones of the same names
    assert open(f"{pkg}/{f}").read() == open(f"{repo}/src/PORE_SP/lammps/{f}").read(), f

for kind, macro, base_cls, want in (("fix", "FIX_CLASS", "Fix", {"sp/porepressure", "sp/wall/servo", "bond/gran/store"}),
                                     ("pair", "PAIR_CLASS", "Pair", {"bond/gran"})):
    styles = {}
    for f in files:
        if f.startswith(kind + "_") and f.endswith(".h"):
            text = open(f"{pkg}/{f}").read()
            if macro not in text:
                continue
            for key, cls in re.findall(base_cls + r"Style\(\s*([^,\s]+)\s*,\s*(\w+)\s*\)", text):
                styles[key] = (f, cls)
    print(kind, "styles:", styles)
    assert set(styles) == want, styles
    for key, (f, cls) in styles.items():
        assert f == kind + "_" + key.replace("/", "_") + ".h", (key, f)
        assert re.search(r"class\s+" + cls + r"\s*:\s*public\s+" + base_cls + r"\b", open(f"{pkg}/{f}").read()), (key, cls)

base = set(os.listdir(lmpinc)) if os.path.isdir(lmpinc) else None
for f in files:
    for inc in re.findall(r'#include\s+"([^"]+)"', open(f"{pkg}/{f}").read()):
        if inc in files:
            continue
        assert base is None or inc in base, f"{f} includes {inc}: neither in the package nor a base header"
print("includes: package-internal or LAMMPS base headers" + ("" if base else " (not checked: no " + lmpinc + ")"))

subprocess.run(["sh", "Install.sh", "1"], cwd=pkg, check=True)
assert all(os.path.exists(f"{tree}/src/{f}") for f in files if f != "Install.sh")
subprocess.run(["sh", "Install.sh", "0"], cwd=pkg, check=True)
assert not any(os.path.exists(f"{tree}/src/{f}") for f in files if f != "Install.sh")
assert sorted(os.listdir(f"{tree}/src")) == ["PORE_SP", "lammps.cpp"]

# an older PORE_SP installed for the make build: a changed file and one since dropped
subprocess.run(["sh", "Install.sh", "1"], cwd=pkg, check=True)
for d in (pkg, f"{tree}/src"):
    open(f"{d}/sp_dropped.h", "w").write("// from an older PORE_SP\n")
open(f"{tree}/src/sp_deck.h", "w").write("// older\n")
subprocess.run(["sh", script, tree], check=True)
assert not os.path.exists(f"{tree}/src/sp_dropped.h"), "a dropped file's copy stayed in src/"
for f in files:
    if f != "Install.sh":
        assert open(f"{tree}/src/{f}").read() == open(f"{pkg}/{f}").read(), f"src/{f} not replaced"
assert sorted(os.listdir(pkg)) == files
print("re-install over the make build's copies: replaced, dropped file removed")
print("OK")
