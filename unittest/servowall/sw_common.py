"""Helpers of the servowall checkers. LIGGGHTS prints thermo headers without the
v_ / f_ prefix (v_z1 -> z1, f_wall[2] -> wall[2]); col() accepts either."""
import poresp_io


def col(t, name):
    if name in t:
        return t[name]
    short = name[2:] if name[:2] in ("v_", "f_", "c_") else name
    if short in t:
        return t[short]
    raise AssertionError(f"thermo column {name} missing; have {sorted(t)}")


def thermo(path="log.lammps"):
    return poresp_io.thermo(path)
