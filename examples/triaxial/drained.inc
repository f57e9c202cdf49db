# Saturated and drained: water at the back pressure p0 in the pores, held on all six platens
# (porous platens: drained_wall). The platens keep servoing the TOTAL stresses (sig3, the
# axial platen its velocity); fix sp/porepressure adds the pore pressure on each wall it names,
# so contacts and bonds carry sigma - p. Use with triaxial.in: -var fluid drained.inc.
# Variables: mode (coupled, drained), perm [m^2] (high enough that the sample drains within
# the loading: H^2 mu n / (k K_f) << time to the peak), n0, every.
# p0: the back pressure [Pa], a variable of triaxial.in (-var p0 ...)
variable perm  index 1e-12
variable n0    index 0.15
variable every index 5
variable mode  index coupled
fix pp all sp/porepressure mode ${mode} n0 ${n0} Kf 2.2e9 viscosity 1e-3 permeability ${perm} p_init ${p0} every ${every} &
    drained_wall base ${p0} drained_wall top ${p0} drained_wall xlo ${p0} drained_wall xhi ${p0} &
    drained_wall ylo ${p0} drained_wall yhi ${p0}
# thermo: mean, min, max pore pressure [Pa]
variable fcols string "f_pp[1] f_pp[2] f_pp[3]"
# from here the walls servo the total sigma3 (triaxial.in: conf = sigma3 - pdry)
variable pdry equal 0
