# Saturated and sealed: water at p0 in the pores, no flux through any platen or side wall
# (all six walls given to the fix as 'wall'): the sample is undrained as a whole, and with
# a high permeability (perm, default 1e-12) the pressure evens out inside it during the
# test (drained at the grain scale, undrained at the sample's). A sample that dilates then
# sucks its pressure down, towards the cavitation pressure pcav, and gains strength
# (dilatancy hardening); one that compacts loses it. Use with triaxial.in: -var fluid
# sealed.inc -var p0 ...; drained.inc is its drained counterpart.
# Variables: mode (coupled, undrained), perm [m^2], n0, every, pcav [Pa], visc [Pa s], ppextra.
# p0: the back pressure [Pa], a variable of triaxial.in (-var p0 ...)
variable perm  index 1e-12
variable n0    index 0.15
variable every index 2
variable pcav  index -9.8e4
variable visc  index 1e-3
variable mode  index coupled
variable ppextra index " "
fix pp all sp/porepressure mode ${mode} n0 ${n0} Kf 2.2e9 viscosity ${visc} permeability ${perm} p_init ${p0} &
    every ${every} cavitation ${pcav} wall base wall top wall xlo wall xhi wall ylo wall yhi ${ppextra}
# thermo: mean, min, max pore pressure [Pa], cavity volume [m^3], mean DEM strain, V_body [m^3]
variable fcols string "f_pp[1] f_pp[2] f_pp[3] f_pp[11] f_pp[12] f_pp[14]"
# from here the walls servo the total sigma3 (triaxial.in: conf = sigma3 - pdry)
variable pdry equal 0
