# Saturated and sealed UCS or Brazilian test (include from ucs.in or brazilian.in: -var
# fluid examples/ucs/sealed.inc): water at the back pressure p0 in the pores, zero total
# confinement, no flux through the platens or the free faces (a jacket at zero
# confinement). The water's pressure follows the pore volume, and the free faces carry it
# out onto the skeleton (sigma' = -p there): a sample that compacts weakens, one that
# dilates sucks its pressure down towards pcav and gains a little. The deck names its two
# platens in pp_lo and pp_hi (the fix carries the fluid's push on them).
# Variables: p0 [Pa] (default 0: atmospheric), perm [m^2], n0, every, pcav [Pa], ppextra
# (more keywords of fix sp/porepressure; default force adjoint, stable in a fracturing,
# undrained skeleton). Thermo: mean, min, max p, cavity volume. drained.inc: the drained case.
variable p0    index 0
variable perm  index 1e-19
variable n0    index 0.15
variable every index 2
variable pcav  index -9.8e4
variable ppextra index "force adjoint"
fix pp all sp/porepressure n0 ${n0} Kf 2.2e9 permeability ${perm} p_init ${p0} every ${every} &
    cavitation ${pcav} wall ${pp_lo} wall ${pp_hi} ${ppextra}
variable fcols string "f_pp[1] f_pp[2] f_pp[3] f_pp[11]"
