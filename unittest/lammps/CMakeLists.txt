# Tests of the LAMMPS host (lmp-poresp): the LIGGGHTS cases in LAMMPS form (atom_style
# sphere, pair_style granular, fix nve/sphere, E/nu on the walls), checked by the same
# checkers at the same tolerances, on 1 and 2 ranks. The packs are prepared with LAMMPS
# itself. About 2.5 minutes of ctest -j2 on 2 cores.
# src/PORE_SP as a LAMMPS source-tree package, on a skeleton tree (no LAMMPS compile;
# check_package_install.py says what it checks). Needs no LAMMPS, so it runs always.
if(NOT LAMMPS_INCLUDE_DIR)
  set(LAMMPS_INCLUDE_DIR /usr/include/lammps)
endif()
add_test(NAME lmp_package_install
         COMMAND ${PORESP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_package_install.py
                 ${PROJECT_SOURCE_DIR} ${LAMMPS_INCLUDE_DIR}
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(lmp_package_install PROPERTIES TIMEOUT 60)

if(NOT TARGET lmp-poresp)
  # LAMMPS not found (or PORESP_LAMMPS=OFF): one test that reports itself skipped
  add_test(NAME lmp_skipped COMMAND ${CMAKE_COMMAND} -E echo "lmp-poresp not built: LAMMPS tests skipped")
  set_tests_properties(lmp_skipped PROPERTIES SKIP_REGULAR_EXPRESSION "LAMMPS tests skipped")
  return()
endif()

set(CASES ${CMAKE_BINARY_DIR}/unittest/cases)
set(PP ${PROJECT_SOURCE_DIR}/unittest/porepressure)
set(ERRCHECK ${PROJECT_SOURCE_DIR}/unittest/servowall/check_error.py)

# lmp_ranks(name np): a test on np ranks takes np of ctest's -j slots, and its ranks
# yield the core while they wait in MPI (Open MPI otherwise spins: on this shared
# 2-core machine the 2-rank diffusion deck took 23-36 s spinning, 15 s yielding)
function(lmp_ranks name np)
  if(np GREATER 1)
    set_tests_properties(${name} PROPERTIES PROCESSORS ${np} ENVIRONMENT OMPI_MCA_mpi_yield_when_idle=1)
  endif()
endfunction()

# lmp_compare(NAME CASE REF DUMP TOL col ...): compare_fields.py between two case folders
function(lmp_compare name case ref dump tol)
  add_test(NAME ${name} COMMAND ${PORESP_PYTHON} ${PP}/compare_fields.py ${CASES}/${ref} ${dump} ${tol} ${ARGN}
           WORKING_DIRECTORY ${CASES}/${case})
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED "${ref};${case}"
                       ENVIRONMENT PYTHONPATH=${PROJECT_SOURCE_DIR}/unittest)
endfunction()
set(PP_FIELDS f_pp[1] f_pp[2] f_pp[3])   # p, n, Omega
set(PP_FORCE f_pp[5],f_pp[6],f_pp[7])    # the fluid force, one scale for its components

# PHYSICS 6.3 diffusion (check_diffusion.py: <= 2% of the step at three times) on 1 and
# 2 ranks; 2 ranks equal 1 to 1e-10 (fields and forces), and the LAMMPS run equals the
# LIGGGHTS one (pp_diffusion_np1: same lattice, same core) to 1e-10.
foreach(np 1 2)
  poresp_deck_test(NAME lmp_diffusion_np${np} EXE lmp-poresp DECK diffusion.in NP ${np}
                   FILES pack_lattice.inc CHECK ${PP}/check_diffusion.py TIMEOUT 300)
  set_tests_properties(lmp_diffusion_np${np} PROPERTIES FIXTURES_SETUP lmp_diffusion_np${np})
  lmp_ranks(lmp_diffusion_np${np} ${np})
endforeach()
lmp_compare(lmp_diffusion_mpi_np2 lmp_diffusion_np2 lmp_diffusion_np1 dump.400.txt 1e-10 ${PP_FIELDS} ${PP_FORCE})
lmp_compare(lmp_diffusion_vs_liggghts lmp_diffusion_np1 pp_diffusion_np1 dump.400.txt 1e-10 ${PP_FIELDS} ${PP_FORCE})
# the same with diffusion implicit (keywords parsed host-free: the LAMMPS adapter has no code
# of its own for it), against the LIGGGHTS run to 1e-8
poresp_deck_test(NAME lmp_diffusion_implicit EXE lmp-poresp DECK diffusion.in NP 1 VARS "ppextra=diffusion implicit"
                 FILES pack_lattice.inc CHECK ${PP}/check_diffusion.py TIMEOUT 300)
set_tests_properties(lmp_diffusion_implicit PROPERTIES FIXTURES_SETUP lmp_diffusion_implicit)
lmp_compare(lmp_diffusion_implicit_vs_liggghts lmp_diffusion_implicit pp_diffusion_implicit dump.400.txt 1e-8
            ${PP_FIELDS} ${PP_FORCE})

# Restart with a moving wall, restarted between two updates, after 'clear' (the styles
# registered again): the continued run equals the uninterrupted one to 1e-12.
foreach(np 1 2)
  poresp_deck_test(NAME lmp_restart_wall_np${np} EXE lmp-poresp DECK wall_restart.in NP ${np}
                   FILES pack_lattice.inc CHECK ${PP}/check_restart.py TIMEOUT 300)
  lmp_ranks(lmp_restart_wall_np${np} ${np})
endforeach()
# The deck re-issues pair_style/pair_coeff after read_restart: LAMMPS 29Sep2021's
# PairGranular leaves its history flags uninitialised when read_restart re-creates it
# (garbage history sizes: SIGSEGV in FixNeighHistory on 1 rank, deadlock on 2).

# Gravity from fix gravity (Fix::extract): a sealed bar stays hydrostatic (1e-9).
poresp_deck_test(NAME lmp_hydrostatic EXE lmp-poresp DECK hydrostatic.in FILES pack_lattice.inc
                 CHECK check_hydrostatic.py TIMEOUT 60)

# PHYSICS 6.4 Skempton B in the six-wall box (pack prepared by LAMMPS), K_d measured
# drained on the same pack: within 3% (check_box.py), on 1 and 2 ranks.
set(BOXFILES box_materials.inc ${PP}/box_walls.inc ${PP}/box_strain.py)
poresp_deck_test(NAME lmp_box_prep EXE lmp-poresp DECK box_prep.in FILES ${BOXFILES} TIMEOUT 300)
set_tests_properties(lmp_box_prep PROPERTIES FIXTURES_SETUP lmp_box_pack)
poresp_deck_test(NAME lmp_box_drained EXE lmp-poresp DECK box_drained.in
                 FILES ${BOXFILES} ${CASES}/lmp_box_prep/box.restart TIMEOUT 300)
set_tests_properties(lmp_box_drained PROPERTIES FIXTURES_REQUIRED lmp_box_pack FIXTURES_SETUP lmp_box_iso)
foreach(np 1 2)
  poresp_deck_test(NAME lmp_skempton_np${np} EXE lmp-poresp DECK box_skempton.in NP ${np}
                   FILES ${BOXFILES} ${CASES}/lmp_box_prep/box.restart
                   CHECK ${PP}/check_box.py CHECK_ARGS skempton ${CASES}/lmp_box_drained TIMEOUT 900)
  set_tests_properties(lmp_skempton_np${np} PROPERTIES FIXTURES_REQUIRED "lmp_box_pack;lmp_box_iso")
  lmp_ranks(lmp_skempton_np${np} ${np})
endforeach()

# PHYSICS 6.5 coarse Terzaghi (pack prepared by LAMMPS), M measured drained on the same
# pack: profile and settlement within 5%, as pp_terzaghi (check_terzaghi.py).
set(OEDOFILES box_materials.inc)
poresp_deck_test(NAME lmp_oedo_prep EXE lmp-poresp DECK oedo_prep.in FILES ${OEDOFILES} TIMEOUT 300)
set_tests_properties(lmp_oedo_prep PROPERTIES FIXTURES_SETUP lmp_oedo_pack)
poresp_deck_test(NAME lmp_oedo_drained EXE lmp-poresp DECK oedo_load.in VARS coupled=0 nrun=10000
                 FILES ${OEDOFILES} ${CASES}/lmp_oedo_prep/oedo.restart TIMEOUT 300)
set_tests_properties(lmp_oedo_drained PROPERTIES FIXTURES_REQUIRED lmp_oedo_pack FIXTURES_SETUP lmp_oedo_M)
poresp_deck_test(NAME lmp_terzaghi EXE lmp-poresp DECK oedo_load.in VARS coupled=1 nrun=32000
                 FILES ${OEDOFILES} ${CASES}/lmp_oedo_prep/oedo.restart
                 CHECK ${PP}/check_terzaghi.py CHECK_ARGS ${CASES}/lmp_oedo_drained 0.05 0.05 TIMEOUT 900)
set_tests_properties(lmp_terzaghi PROPERTIES FIXTURES_REQUIRED "lmp_oedo_pack;lmp_oedo_M")

# Bad input of the LAMMPS-specific paths: each deck stops with an ERROR naming it.
function(lmp_error name args expected)
  poresp_deck_test(NAME lmp_error_${name} EXE lmp-poresp DECK bad_input.in VARS "args=${args}" ${ARGN}
                   CHECK ${ERRCHECK} CHECK_ARGS --expect-error "${expected}" TIMEOUT 60)
endfunction()
set(WALL "sp/wall/servo face zhi position 0.01")
set(PPF "sp/porepressure n0 0.1 permeability 1e-15")
lmp_error(wall_no_material "${WALL}" "on LAMMPS the keywords 'E' and 'nu' are required")
lmp_error(wall_no_nu "${WALL} E 1e8" "missing: nu")
lmp_error(wall_no_E "${WALL} nu 0.2" "missing: E")
lmp_error(wall_bad_E "${WALL} E -1 nu 0.2" "E = -1 must be > 0")
lmp_error(wall_bad_nu "${WALL} E 1e8 nu 0.5" "nu = 0.5 must lie in")
lmp_error(wall_atom_style "${WALL} E 1e8 nu 0.2" "requires an atom style with per-particle radius" astyle=atomic)
lmp_error(pp_gravity_not_gravity "${PPF} gravity 1000 wz" "gravity 'wz' is not a fix gravity")
lmp_error(pp_gravity_missing "${PPF} gravity 1000 nosuch" "gravity 'nosuch' is not a fix gravity")
lmp_error(pp_wall_not_wall "${PPF} wall grav" "wall 'grav' is not a fix sp/wall/servo")
lmp_error(pp_unknown_kw "${PPF} foo 1" "unknown keyword 'foo'")
lmp_error(pp_diffusion "${PPF} diffusion crank" "diffusion must be explicit or implicit")
lmp_error(pp_atom_style "${PPF}" "requires an atom style with per-particle radius" astyle=atomic)

# ---------------- pair_style bond/gran on LAMMPS (issue 14)
# The two-particle closed forms of unittest/bondgran (pair.in, check_pair.py, same
# tolerances) in LAMMPS form (bond_pair.in): the case_<case>.in files are the LIGGGHTS
# ones, with LAMMPS' 'dump_modify ... format line' written into copies here (the only
# difference of syntax), re-made when a case file changes. 1 and 2 ranks (processors 2 1 1
# splits between the two atoms: the bond straddles the boundary).
set(BG ${PROJECT_SOURCE_DIR}/unittest/bondgran)
set(LMP_BG_CASES ${CMAKE_CURRENT_BINARY_DIR}/bondgran_cases)
set(LMP_PAIR_FILES "")
foreach(c axial shear bend twist tbreak sbreak osc rigid decay)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${BG}/case_${c}.in)
  file(READ ${BG}/case_${c}.in txt)
  string(REPLACE "dump_modify d format \"" "dump_modify d format line \"" txt "${txt}")
  file(WRITE ${LMP_BG_CASES}/case_${c}.in.tmp "${txt}")
  configure_file(${LMP_BG_CASES}/case_${c}.in.tmp ${LMP_BG_CASES}/case_${c}.in COPYONLY)
  list(APPEND LMP_PAIR_FILES ${LMP_BG_CASES}/case_${c}.in)
endforeach()
# lmp_bond_pair(name np check-args... VARS ...): bond_pair.in on np ranks, check_pair.py
function(lmp_bond_pair name np)
  cmake_parse_arguments(B "" "" "VARS;ARGS" ${ARGN})
  poresp_deck_test(NAME lmp_bondgran_${name} EXE lmp-poresp DECK bond_pair.in NP ${np} CHECK ${BG}/check_pair.py
                   VARS ${B_VARS} FILES ${LMP_PAIR_FILES} CHECK_ARGS ${B_ARGS} TIMEOUT 120)
  lmp_ranks(lmp_bondgran_${name} ${np})
endfunction()
foreach(c axial shear bend twist tbreak sbreak)
  lmp_bond_pair(pair_${c} 1 VARS case=${c} ARGS ${c})
  lmp_bond_pair(pair_${c}_np2 2 VARS case=${c} ARGS ${c})
endforeach()
lmp_bond_pair(pair_sbreak_preload 1 VARS case=sbreak preload=5e-7 ARGS sbreak 5e-7)
lmp_bond_pair(pair_sbreak_preload_np2 2 VARS case=sbreak preload=5e-7 ARGS sbreak 5e-7)
# undamped pair, 10^4 periods of 500 steps: period 1e-3, energy drift < 1e-4
lmp_bond_pair(pair_osc 1 VARS case=osc periods=10000 ARGS osc 10000)
# objectivity under a rigid quarter turn (1e-6), the pair crossing the boundary on 2 ranks
lmp_bond_pair(pair_rigid_x 1 VARS case=rigid ax=1 az=0 ARGS rigid x)
lmp_bond_pair(pair_rigid_z 1 VARS case=rigid ax=0 az=1 ARGS rigid z)
lmp_bond_pair(pair_rigid_x_np2 2 VARS case=rigid ax=1 az=0 ARGS rigid x)
lmp_bond_pair(pair_rigid_z_np2 2 VARS case=rigid ax=0 az=1 ARGS rigid z)
# damping: free decay of the axial, bending and twisting modes at damp_b 0.1 (5%)
foreach(m 1 2 3)
  lmp_bond_pair(pair_decay${m} 1 VARS case=decay mode=${m} damp=0.1 ARGS decay ${m} 0.1)
endforeach()
lmp_bond_pair(pair_decay2_np2 2 VARS case=decay mode=2 damp=0.1 ARGS decay 2 0.1)

# bad input of pair_style bond/gran on LAMMPS: the LAMMPS requirements, and a few of the
# keyword errors of the shared parsers (bond_gran_deck.h; all of them: bondgran_error_*)
set(BG_COEFF "model hertz E 1e9 nu 0.25 e 0.5 mu 0.5 bond parallel kn_b 5e12 ks_b 2e12 sigma_t 1e7 coh 2e7 phi 30")
function(lmp_bond_error name expected)
  poresp_deck_test(NAME lmp_bondgran_error_${name} EXE lmp-poresp DECK bond_bad_input.in VARS ${ARGN}
                   FILES ${BG}/bad_tag.bonds
                   CHECK ${ERRCHECK} CHECK_ARGS --expect-error "${expected}" TIMEOUT 60)
endfunction()
lmp_bond_error(newton_on "requires 'newton off'" nwt=on)
lmp_bond_error(no_ghost_vel "use 'comm_modify vel yes'" cvel=no)
lmp_bond_error(atom_style "requires atom_style sphere" astyle=atomic)
lmp_bond_error(unknown_keyword "unknown keyword 'bogus'" "pstyle=bogus 1")
lmp_bond_error(coeff_unknown "unknown pair_coeff keyword 'stiff'" "pcoeff=${BG_COEFF} stiff 3")
lmp_bond_error(no_sigma_t "needs 'sigma_t'"
               "pcoeff=model hertz E 1e9 nu 0.25 e 0.5 mu 0.5 bond parallel kn_b 5e12 ks_b 2e12 coh 2e7 phi 30")
lmp_bond_error(file_bad_tag "bond 1-7 names an atom that does not exist" "pstyle=bond_create file bad_tag.bonds")

# UCS of the 770-grain bonded prism (bond_ucs.in: unittest/bondgran/ucs.in in LAMMPS form,
# the platens' E chosen for the same contact modulus E*): a peak, post-peak softening below
# 80%, tension and shear breaks (check_ucs.py fail); the LAMMPS run against the LIGGGHTS one
# of the same specimen and deck (bondgran_ucs_np1), and 2 ranks against 1: peak within 1%,
# breaks at the peak within 2%, every pre-peak thermo row's stress within 1e-4
# (check_ucs.py restart: the comparison of a run with another, whatever made them differ).
set(LMP_UCS_FILES ${BG}/ucs.data ${BG}/ucs_spec.in)
poresp_deck_test(NAME lmp_bondgran_ucs_np1 EXE lmp-poresp DECK bond_ucs.in NP 1 CHECK ${BG}/check_ucs.py
                 FILES ${LMP_UCS_FILES} CHECK_ARGS fail TIMEOUT 300)
set_tests_properties(lmp_bondgran_ucs_np1 PROPERTIES FIXTURES_SETUP lmp_bondgran_ucs_np1)
add_test(NAME lmp_bondgran_ucs_vs_liggghts
         COMMAND ${PORESP_PYTHON} ${BG}/check_ucs.py restart ${CASES}/bondgran_ucs_np1
         WORKING_DIRECTORY ${CASES}/lmp_bondgran_ucs_np1)
set_tests_properties(lmp_bondgran_ucs_vs_liggghts PROPERTIES
                     FIXTURES_REQUIRED "lmp_bondgran_ucs_np1;bondgran_ucs_np1"
                     ENVIRONMENT PYTHONPATH=${PROJECT_SOURCE_DIR}/unittest)
poresp_deck_test(NAME lmp_bondgran_ucs_np2 EXE lmp-poresp DECK bond_ucs.in NP 2 CHECK ${BG}/check_ucs.py
                 FILES ${LMP_UCS_FILES} CHECK_ARGS restart ${CASES}/lmp_bondgran_ucs_np1 TIMEOUT 300)
set_tests_properties(lmp_bondgran_ucs_np2 PROPERTIES FIXTURES_REQUIRED lmp_bondgran_ucs_np1)
lmp_ranks(lmp_bondgran_ucs_np2 2)
# restart: write one at step 7000 (before the peak) and go on in the same process; then
# continue from the file in a fresh process on 2 ranks (the store's bonds, springs and
# 'bonds formed' flag, the walls' state from the file; pair_style/pair_coeff re-issued):
# the continuation against the run that wrote it, as bondgran_ucs_restart on LIGGGHTS
poresp_deck_test(NAME lmp_bondgran_ucs_half EXE lmp-poresp DECK bond_ucs.in NP 1 CHECK ${BG}/check_ucs.py
                 FILES ${LMP_UCS_FILES} VARS nhalf=7000 CHECK_ARGS same ${CASES}/lmp_bondgran_ucs_np1 TIMEOUT 300)
set_tests_properties(lmp_bondgran_ucs_half PROPERTIES FIXTURES_REQUIRED lmp_bondgran_ucs_np1
                     FIXTURES_SETUP lmp_bondgran_ucs_half)
poresp_deck_test(NAME lmp_bondgran_ucs_restart EXE lmp-poresp DECK bond_ucs.in NP 2 CHECK ${BG}/check_ucs.py
                 FILES ${LMP_UCS_FILES} VARS cont=1 rin=${CASES}/lmp_bondgran_ucs_half/ucs.restart
                 CHECK_ARGS restart ${CASES}/lmp_bondgran_ucs_half TIMEOUT 300)
set_tests_properties(lmp_bondgran_ucs_restart PROPERTIES FIXTURES_REQUIRED lmp_bondgran_ucs_half)
lmp_ranks(lmp_bondgran_ucs_restart 2)
# bond_write / bond_create file: bonds written after bonding (run 0), read in a fresh deck
# on 2 ranks: the same bond count and response as the run that bonded (check_ucs.py
# reload); also from a list of tags only, and from the file LIGGGHTS wrote (the same format)
poresp_deck_test(NAME lmp_bondgran_bonds_save EXE lmp-poresp DECK bond_ucs.in NP 1 CHECK ${BG}/check_ucs.py
                 FILES ${LMP_UCS_FILES} VARS nsteps=0 bwrite=ucs.bonds CHECK_ARGS bondfile TIMEOUT 120)
set_tests_properties(lmp_bondgran_bonds_save PROPERTIES FIXTURES_SETUP lmp_bondgran_bonds_save)
foreach(f ucs ucs_tags)
  poresp_deck_test(NAME lmp_bondgran_bonds_load_${f} EXE lmp-poresp DECK bond_ucs.in NP 2 CHECK ${BG}/check_ucs.py
                   FILES ${LMP_UCS_FILES} VARS "bcreate=file ${CASES}/lmp_bondgran_bonds_save/${f}.bonds"
                   CHECK_ARGS reload ${CASES}/lmp_bondgran_ucs_np1 TIMEOUT 300)
  set_tests_properties(lmp_bondgran_bonds_load_${f} PROPERTIES
                       FIXTURES_REQUIRED "lmp_bondgran_bonds_save;lmp_bondgran_ucs_np1")
  lmp_ranks(lmp_bondgran_bonds_load_${f} 2)
endforeach()
poresp_deck_test(NAME lmp_bondgran_bonds_from_liggghts EXE lmp-poresp DECK bond_ucs.in NP 2 CHECK ${BG}/check_ucs.py
                 FILES ${LMP_UCS_FILES} VARS "bcreate=file ${CASES}/bondgran_bonds_save/ucs.bonds"
                 CHECK_ARGS reload ${CASES}/lmp_bondgran_ucs_np1 TIMEOUT 300)
set_tests_properties(lmp_bondgran_bonds_from_liggghts PROPERTIES
                     FIXTURES_REQUIRED "bondgran_bonds_save;lmp_bondgran_ucs_np1")
lmp_ranks(lmp_bondgran_bonds_from_liggghts 2)

# strength scatter (bond_stretch.in: unittest/bondgran/stretch.in in LAMMPS form): the drawn
# sigma_t and coh of all 3808 bonds have the distribution's mean and sd (5 standard errors,
# check_stretch.py dist); 2 ranks break the same bonds at the same steps with the same
# strengths as 1, and so does LIGGGHTS (check_stretch.py same: the lists equal exactly)
foreach(d normal weibull)
  if(d STREQUAL normal)
    set(sv "strength=strength normal sigma_t_sd 5e6 coh_sd 1e7")
    set(sc 2e7 5e6 4e7 1e7)
  else()
    set(sv "strength=strength weibull weibull_m 3")
    set(sc 2e7 3 4e7 3)
  endif()
  poresp_deck_test(NAME lmp_bondgran_strength_${d} EXE lmp-poresp DECK bond_stretch.in NP 1
                   CHECK ${BG}/check_stretch.py VARS ${sv} FILES ${BG}/ucs.data CHECK_ARGS dist ${d} ${sc} TIMEOUT 120)
  set_tests_properties(lmp_bondgran_strength_${d} PROPERTIES FIXTURES_SETUP lmp_bondgran_strength_${d})
  poresp_deck_test(NAME lmp_bondgran_strength_${d}_np2 EXE lmp-poresp DECK bond_stretch.in NP 2
                   CHECK ${BG}/check_stretch.py VARS ${sv} FILES ${BG}/ucs.data
                   CHECK_ARGS same ${CASES}/lmp_bondgran_strength_${d} TIMEOUT 120)
  set_tests_properties(lmp_bondgran_strength_${d}_np2 PROPERTIES FIXTURES_REQUIRED lmp_bondgran_strength_${d})
  lmp_ranks(lmp_bondgran_strength_${d}_np2 2)
  add_test(NAME lmp_bondgran_strength_${d}_vs_liggghts
           COMMAND ${PORESP_PYTHON} ${BG}/check_stretch.py same ${CASES}/bondgran_strength_${d}
           WORKING_DIRECTORY ${CASES}/lmp_bondgran_strength_${d})
  set_tests_properties(lmp_bondgran_strength_${d}_vs_liggghts PROPERTIES
                       FIXTURES_REQUIRED "lmp_bondgran_strength_${d};bondgran_strength_${d}"
                       ENVIRONMENT PYTHONPATH=${PROJECT_SOURCE_DIR}/unittest)
endforeach()

# rolling resistance (pair_coeff mu_r) of an unbonded contact: couple mu_r R* F_n, none by
# default (bond_rolling.in: unittest/bondgran/rolling.in in LAMMPS form, check_rolling.py)
poresp_deck_test(NAME lmp_bondgran_rolling EXE lmp-poresp DECK bond_rolling.in CHECK ${BG}/check_rolling.py
                 VARS mu_r=0.1 CHECK_ARGS 0.1 TIMEOUT 120)
poresp_deck_test(NAME lmp_bondgran_rolling_off EXE lmp-poresp DECK bond_rolling.in CHECK ${BG}/check_rolling.py
                 VARS mu_r=0 CHECK_ARGS 0 TIMEOUT 120)

# crack records across a restart (bond_cracks_restart.in: unittest/bondgran/cracks_restart.in
# on bond_ucs.in, 'clear' between): the CSV continued, never wiped, the VTK files cumulative
poresp_deck_test(NAME lmp_bondgran_cracks_restart EXE lmp-poresp DECK bond_cracks_restart.in
                 CHECK ${BG}/check_cracks.py FILES bond_ucs.in ${LMP_UCS_FILES} TIMEOUT 300)

# The UCS rig as users run it: examples/ucs/ucs_lammps.in (the LAMMPS form of ucs.in) on the
# random rig prism of unittest/specimen (specimen_make_rigprism, ~460 grains, boundary m m m,
# stop at the post-peak drop) against ucs.in on LIGGGHTS on the same specimen: peak within 2%
# (check_ucs_peak.py; ucs.in has the cluster gauges of fix bond/gran/cluster, which LAMMPS
# lacks, so ucs_lammps.in keeps the band means: the peak does not depend on them).
set(RP ${CASES}/specimen_make_rigprism)
set(RIGVARS data=${RP}/prism.data spec=${RP}/prism_spec.in)
poresp_deck_test(NAME lmp_rig_ucs_liggghts DECK ${PROJECT_SOURCE_DIR}/examples/ucs/ucs.in VARS ${RIGVARS} TIMEOUT 300)
set_tests_properties(lmp_rig_ucs_liggghts PROPERTIES FIXTURES_REQUIRED rig_prism FIXTURES_SETUP lmp_rig_ucs_liggghts)
poresp_deck_test(NAME lmp_rig_ucs EXE lmp-poresp DECK ${PROJECT_SOURCE_DIR}/examples/ucs/ucs_lammps.in VARS ${RIGVARS}
                 CHECK check_ucs_peak.py CHECK_ARGS ${CASES}/lmp_rig_ucs_liggghts 0.02 TIMEOUT 300)
set_tests_properties(lmp_rig_ucs PROPERTIES FIXTURES_REQUIRED "rig_prism;lmp_rig_ucs_liggghts")
poresp_deck_test(NAME lmp_rig_ucs_np2 EXE lmp-poresp DECK ${PROJECT_SOURCE_DIR}/examples/ucs/ucs_lammps.in NP 2
                 VARS ${RIGVARS} CHECK check_ucs_peak.py CHECK_ARGS ${CASES}/lmp_rig_ucs_liggghts 0.02 TIMEOUT 300)
set_tests_properties(lmp_rig_ucs_np2 PROPERTIES FIXTURES_REQUIRED "rig_prism;lmp_rig_ucs_liggghts")
lmp_ranks(lmp_rig_ucs_np2 2)
