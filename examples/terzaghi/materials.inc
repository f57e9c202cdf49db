# Shared by the confined-pack tests: materials, pair style and the six walls of a
# box (sp/wall/servo), each wall's stress area taken from the other walls' positions.
# Needs: sx sy sz (wall target stresses or v_ names, set by the including deck),
# the wall fixes' initial positions come from the restart file after prep.
fix m1 all property/global youngsModulus peratomtype 5e7 5e7 5e7
fix m2 all property/global poissonsRatio peratomtype 0.25 0.25 0.25
fix m3 all property/global coefficientRestitution peratomtypepair 3 0.2 0.2 0.2 0.2 0.2 0.2 0.2 0.2 0.2
fix m4 all property/global coefficientFriction peratomtypepair 3 0.5 0.5 0.5 0.5 0.5 0.5 0.5 0.5 0.5
pair_style gran model hertz tangential history
pair_coeff * *
neighbor 0.0001 bin
neigh_modify delay 0
timestep 2e-6
