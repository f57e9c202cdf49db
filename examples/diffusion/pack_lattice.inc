# Shared set-up: a bar of touching spheres on a simple-cubic lattice (spacing a = d),
# periodic across y and z, so the pressure field is one-dimensional along x.
# Variables: nx ny nz (lattice counts), d (diameter)
atom_style granular
atom_modify map array
boundary f p p
newton off
communicate single vel yes
units si
processors * 1 1
lattice sc ${d}
region box block -0.5 $(v_nx-0.5) 0 ${ny} 0 ${nz} units lattice
create_box 1 box
create_atoms 1 box
set atom * diameter ${d} density 2600
neighbor $(0.1*v_d) bin
fix m1 all property/global youngsModulus peratomtype 1e9
fix m2 all property/global poissonsRatio peratomtype 0.25
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hertz tangential history
pair_coeff * *
