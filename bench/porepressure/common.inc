# Shared by pack.in and bench.in: materials, contact model, walls of the box.
# Box [0,L]x[0,L]x[0,H], frictional Hertz walls on all six faces.
fix m1 all property/global youngsModulus peratomtype 1e7
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.3
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hertz tangential history
pair_coeff * *
neighbor 1e-4 bin
neigh_modify delay 0
fix wxlo all wall/gran model hertz tangential history primitive type 1 xplane 0.0
fix wxhi all wall/gran model hertz tangential history primitive type 1 xplane ${L}
fix wylo all wall/gran model hertz tangential history primitive type 1 yplane 0.0
fix wyhi all wall/gran model hertz tangential history primitive type 1 yplane ${L}
fix wzlo all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix wzhi all wall/gran model hertz tangential history primitive type 1 zplane ${H}
fix integr all nve/sphere
