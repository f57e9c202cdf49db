# Saturated and drained UCS or Brazilian test (include from ucs.in or brazilian.in: -var
# fluid examples/ucs/drained.inc): water at the back pressure p0 in the pores, leaving
# through porous platens and the free faces as fast as the sample deforms, so p = p0
# everywhere (mode drained). At p0 = 0 (atmospheric) the contacts and bonds carry the whole
# load and the strength is the dry one (Terzaghi); sealed.inc is the undrained case.
# Variables: p0 [Pa] (default 0), perm [m^2], n0, every. Thermo: mean, min, max p.
variable p0    index 0
variable perm  index 1e-12
variable n0    index 0.15
variable every index 2
fix pp all sp/porepressure mode drained n0 ${n0} Kf 2.2e9 permeability ${perm} p_init ${p0} every ${every} &
    drained_wall ${pp_lo} ${p0} drained_wall ${pp_hi} ${p0}
variable fcols string "f_pp[1] f_pp[2] f_pp[3]"
