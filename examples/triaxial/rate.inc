# Saturated, loaded at a rate: water at the back pressure p0 in the pores, held on the two end
# platens (porous end caps: drained_wall base/top) and sealed by the four side walls (a
# jacket: wall, no flux). Drainage length L = H/2. Slow loading (Pi << 1) is drained; fast
# loading (Pi >> 1) is undrained, and a dilating sample then sucks its pore pressure down
# (dilatancy hardening) to the cavitation pressure pcav. Pi = erate L^2 S_s mu / perm is
# printed by the fix. Use with triaxial.in: -var fluid rate.inc.
# Variables: mode (coupled, undrained), perm [m^2], n0, every, pcav [Pa] (gauge vapour pressure: -9.8e4 at
# 1 atm exterior), visc [Pa s], ppextra (more keywords of fix sp/porepressure).
# p0: the back pressure [Pa], a variable of triaxial.in (-var p0 ...)
variable perm  index 1e-17
variable n0    index 0.15
variable every index 2
variable pcav  index -9.8e4
variable visc  index 1e-3
variable mode  index coupled
variable ppextra index " "
fix pp all sp/porepressure mode ${mode} n0 ${n0} Kf 2.2e9 viscosity ${visc} permeability ${perm} p_init ${p0} &
    every ${every} cavitation ${pcav} drained_wall base ${p0} drained_wall top ${p0} &
    wall xlo wall xhi wall ylo wall yhi ${ppextra}
# thermo: mean, min, max pore pressure [Pa], cavity volume [m^3], mean DEM strain, V_body [m^3]
variable fcols string "f_pp[1] f_pp[2] f_pp[3] f_pp[11] f_pp[12] f_pp[14]"
# from here the walls servo the total sigma3 (triaxial.in: conf = sigma3 - pdry)
variable pdry equal 0
