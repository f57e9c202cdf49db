# fix sp/porepressure tests
poresp_unit_test(sp_kernel test_kernel.cpp)
poresp_unit_test(sp_operators test_operators.cpp)
poresp_unit_test(sp_update test_update.cpp ${PROJECT_SOURCE_DIR}/src/PORE_SP/sp_update.cpp)
poresp_unit_test(sp_mode test_mode.cpp ${PROJECT_SOURCE_DIR}/src/PORE_SP/sp_update.cpp)
poresp_unit_test(sp_adjoint test_adjoint.cpp ${PROJECT_SOURCE_DIR}/src/PORE_SP/sp_update.cpp)
poresp_unit_test(sp_implicit test_implicit.cpp ${PROJECT_SOURCE_DIR}/src/PORE_SP/sp_update.cpp)
poresp_unit_test(sp_deck test_deck.cpp ${PROJECT_SOURCE_DIR}/src/PORE_SP/sp_deck.cpp)
target_compile_definitions(sp_update PRIVATE PORESP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

set(CASES ${CMAKE_BINARY_DIR}/unittest/cases)
set(EX ${PROJECT_SOURCE_DIR}/examples)

# pp_compare(NAME CASE REF TOL col ...): the named dump columns of deck test CASE equal
# those of deck test REF to TOL relative (compare_fields.py: the largest difference over
# the largest value of the column); each deck test is the fixture of its own name.
function(pp_compare name case ref tol)
  add_test(NAME ${name}
           COMMAND ${PORESP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_fields.py
                   ${CASES}/${ref} dump.400.txt ${tol} ${ARGN}
           WORKING_DIRECTORY ${CASES}/${case})
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED "${ref};${case}"
                       ENVIRONMENT PYTHONPATH=${PROJECT_SOURCE_DIR}/unittest)
endfunction()
set(PP_FIELDS f_pp[1] f_pp[2] f_pp[3])   # p, n, Omega
set(PP_FORCE f_pp[5],f_pp[6],f_pp[7])    # the fluid force, one scale for its components

# PHYSICS 6.3, 1D diffusion through a fixed pack, on 1, 2 and 4 ranks; the fields and
# the fluid forces of 2 and 4 ranks must equal the serial ones to 1e-10 relative.
# Variants on the same deck:
#  - simd_off: the baseline sweeps instead of their AVX2 + FMA twins (sp_simd.h), to
#    round-off;
#  - cubic: the cubic B-spline kernel instead of Wendland C2, the same 2%;
#  - frozen (geometry_tol 0.05), 1 and 2 ranks: the pack is fixed, so after the first
#    update every update runs the frozen sweeps. The pressures must be those of the
#    full sweeps to round-off; the forces come from the float coefficients, to 1e-6.
foreach(v np1 np2 np4 simd_off frozen frozen_np2 cubic)
  set(vars "")
  set(np 1)
  if(v MATCHES "^np([0-9])$")
    set(np ${CMAKE_MATCH_1})
  elseif(v STREQUAL simd_off)
    set(vars simd=off)
  elseif(v STREQUAL cubic)
    set(vars kern=cubic)
  else()
    set(vars gtol=0.05)
    if(v STREQUAL frozen_np2)
      set(np 2)
    endif()
  endif()
  poresp_deck_test(NAME pp_diffusion_${v} DECK ${EX}/diffusion/diffusion.in NP ${np} VARS ${vars}
                   FILES ${EX}/diffusion/pack_lattice.inc CHECK check_diffusion.py)
  set_tests_properties(pp_diffusion_${v} PROPERTIES FIXTURES_SETUP pp_diffusion_${v})
endforeach()
foreach(np 2 4)
  pp_compare(pp_diffusion_mpi_np${np} pp_diffusion_np${np} pp_diffusion_np1 1e-10 ${PP_FIELDS} ${PP_FORCE})
endforeach()
pp_compare(pp_diffusion_simd_off_same pp_diffusion_simd_off pp_diffusion_np1 1e-10 ${PP_FIELDS} ${PP_FORCE})
pp_compare(pp_diffusion_frozen_same pp_diffusion_frozen pp_diffusion_np1 1e-10 ${PP_FIELDS})
pp_compare(pp_diffusion_frozen_force pp_diffusion_frozen pp_diffusion_np1 1e-6 ${PP_FORCE})
pp_compare(pp_diffusion_frozen_mpi_np2 pp_diffusion_frozen_np2 pp_diffusion_frozen 1e-10 ${PP_FIELDS})
pp_compare(pp_diffusion_frozen_mpi_np2_force pp_diffusion_frozen_np2 pp_diffusion_frozen 1e-6 ${PP_FORCE})
# diffusion implicit on the same deck (every 1: well below the explicit limit, so backward
# Euler's first-order error stays small): the same 2%; the LAMMPS run of it equals this one
# to 1e-8 (lmp_diffusion_implicit_vs_liggghts; CG sums over another atom order, not bit-equal)
poresp_deck_test(NAME pp_diffusion_implicit DECK ${EX}/diffusion/diffusion.in VARS "ppextra=diffusion implicit"
                 FILES ${EX}/diffusion/pack_lattice.inc CHECK check_diffusion.py)
set_tests_properties(pp_diffusion_implicit PROPERTIES FIXTURES_SETUP pp_diffusion_implicit)
# and on the frozen geometry (geometry_tol 0.05): the same pressures to 1e-8 (round-off
# through the CG)
poresp_deck_test(NAME pp_diffusion_implicit_frozen DECK ${EX}/diffusion/diffusion.in
                 VARS gtol=0.05 "ppextra=diffusion implicit" FILES ${EX}/diffusion/pack_lattice.inc CHECK check_diffusion.py)
set_tests_properties(pp_diffusion_implicit_frozen PROPERTIES FIXTURES_SETUP pp_diffusion_implicit_frozen)
pp_compare(pp_diffusion_implicit_frozen_same pp_diffusion_implicit_frozen pp_diffusion_implicit 1e-8 ${PP_FIELDS})

# The same diffusion in a 'dimension 2' deck (2D kernels, disc areas), 1 and 2 ranks,
# and frozen (the 2D frozen sweeps) on 1 rank.
foreach(v np1 np2 frozen)
  set(vars "")
  set(np 1)
  if(v STREQUAL np2)
    set(np 2)
  elseif(v STREQUAL frozen)
    set(vars gtol=0.05)
  endif()
  poresp_deck_test(NAME pp_diffusion2d_${v} DECK ${EX}/diffusion/diffusion2d.in NP ${np} VARS ${vars}
                   CHECK check_diffusion.py)
  set_tests_properties(pp_diffusion2d_${v} PROPERTIES FIXTURES_SETUP pp_diffusion2d_${v})
endforeach()
pp_compare(pp_diffusion2d_mpi_np2 pp_diffusion2d_np2 pp_diffusion2d_np1 1e-10 ${PP_FIELDS} ${PP_FORCE})
pp_compare(pp_diffusion2d_frozen_same pp_diffusion2d_frozen pp_diffusion2d_np1 1e-10 ${PP_FIELDS})
pp_compare(pp_diffusion2d_frozen_force pp_diffusion2d_frozen pp_diffusion2d_np1 1e-6 ${PP_FORCE})


# Confined pack (six sp/wall/servo walls): prepared once, then drained reference runs
# and coupled runs that read its restart file.
poresp_deck_test(NAME pp_box_prep DECK box_prep.in FILES ${EX}/terzaghi/materials.inc box_walls.inc)
set_tests_properties(pp_box_prep PROPERTIES FIXTURES_SETUP box_pack)
foreach(c iso unload unload_walls)
  set(v unload=0)
  if(c MATCHES "unload")
    set(v unload=1)
  endif()
  if(c STREQUAL "unload_walls")
    list(APPEND v "walls=wall wxlo wall wxhi wall wylo wall wyhi wall wzlo wall wzhi")
  endif()
  poresp_deck_test(NAME pp_box_drained_${c} DECK box_drained.in VARS ${v}
                   FILES ${EX}/terzaghi/materials.inc box_walls.inc ${CASES}/pp_box_prep/box.restart)
  set_tests_properties(pp_box_drained_${c} PROPERTIES FIXTURES_REQUIRED box_pack
                       FIXTURES_SETUP box_${c})
endforeach()
# PHYSICS 6.2: drained swelling at constant total stress. The walls are not given to the
# fix: the fluid's push reaches them through the traction on the boundary grains (free
# surfaces): the skeleton (particle cloud) swells as the drained unloading. _walls: the
# six walls given to the fix, which carry it themselves: so does the volume between them.
# _ks: compressible grains (Ks with Kd: alpha = 0.7): the DEM strain stays dp / K_d, the
# bulk strain is alpha dp / K_d.
set(BOXWALLS "wall wxlo wall wxhi wall wylo wall wyhi wall wzlo wall wzhi")
foreach(v plain walls ks)
  set(vars "")
  set(cargs swelling ${CASES}/pp_box_drained_unload)
  if(v STREQUAL plain)
    list(APPEND cargs measure=cloud)
  elseif(v STREQUAL walls)
    set(vars "walls=${BOXWALLS}")
    set(cargs swelling ${CASES}/pp_box_drained_unload_walls bulk=1)
  elseif(v STREQUAL ks)
    set(vars "walls=${BOXWALLS}" "grains=Ks 5e6 Kd 1.5e6")
    set(cargs swelling ${CASES}/pp_box_drained_unload_walls Ks=5e6 alpha=0.7 bulk=1)
  endif()
  set(name pp_swelling)
  if(NOT v STREQUAL plain)
    set(name pp_swelling_${v})
  endif()
  poresp_deck_test(NAME ${name} DECK box_swelling.in VARS ${vars}
                   FILES ${EX}/terzaghi/materials.inc box_walls.inc box_strain.py ${CASES}/pp_box_prep/box.restart
                   CHECK check_box.py CHECK_ARGS ${cargs})
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED "box_pack;box_unload;box_unload_walls")
endforeach()

# PHYSICS 6.4, Skempton B on the same wall box (sealed, internally drained), with the six
# walls given to the fix ('wall'): their images count the pore space at the walls, and
# they carry the fluid's push. _ks07: Ks 5e6 with Kd 1.5e6 (alpha = 0.7); _ks_a1: Ks 5e6
# with biot 1 (the storage n (1/Kf - 1/Ks) alone): the DEM form of B (check_box.py).
foreach(v plain ks07 ks_a1)
  set(vars "")
  set(cargs skempton ${CASES}/pp_box_drained_iso)
  if(v STREQUAL ks07)
    set(vars "grains=Ks 5e6 Kd 1.5e6")
    list(APPEND cargs Ks=5e6 alpha=0.7)
  elseif(v STREQUAL ks_a1)
    set(vars "grains=Ks 5e6 biot 1")
    list(APPEND cargs Ks=5e6 alpha=1)
  endif()
  set(name pp_skempton)
  if(NOT v STREQUAL plain)
    set(name pp_skempton_${v})
  endif()
  poresp_deck_test(NAME ${name} DECK box_skempton.in VARS ${vars}
                   FILES ${EX}/terzaghi/materials.inc box_walls.inc box_strain.py ${CASES}/pp_box_prep/box.restart
                   CHECK check_box.py CHECK_ARGS ${cargs})
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED "box_pack;box_iso")
endforeach()

# One wall convention (coupling issue, item 3): a drained sample at p0 under total s3
# ends at the strain of the dry sample at s3 - p0 (3%): with the six walls given to the
# fix (they carry p0 A: the volume between them), and with walls the fix does not know
# (the boundary grains' traction: the skeleton, the particle cloud).
poresp_deck_test(NAME pp_convention_dry DECK box_convention.in VARS dry=1
                 FILES ${EX}/terzaghi/materials.inc box_walls.inc ${CASES}/pp_box_prep/box.restart)
set_tests_properties(pp_convention_dry PROPERTIES FIXTURES_REQUIRED box_pack FIXTURES_SETUP conv_dry)
poresp_deck_test(NAME pp_convention_walls DECK box_convention.in VARS dry=0 "walls=${BOXWALLS}"
                 FILES ${EX}/terzaghi/materials.inc box_walls.inc box_strain.py ${CASES}/pp_box_prep/box.restart
                 CHECK check_convention.py CHECK_ARGS ${CASES}/pp_convention_dry box)
poresp_deck_test(NAME pp_convention_grains DECK box_convention.in VARS dry=0
                 FILES ${EX}/terzaghi/materials.inc box_walls.inc box_strain.py ${CASES}/pp_box_prep/box.restart
                 CHECK check_convention.py CHECK_ARGS ${CASES}/pp_convention_dry cloud)
set_tests_properties(pp_convention_walls pp_convention_grains PROPERTIES FIXTURES_REQUIRED "box_pack;conv_dry")

# Coupling issue, item 1, in LIGGGHTS on 1 and 2 ranks: no force from a uniform excess
# pressure on the grains fully inside the 2744-sphere pack, for +-1 and +-10 MPa, with and
# without geometry_tol (the last of three updates frozen), and 2 ranks equal to 1.
poresp_deck_test(NAME pp_bigbox_prep DECK data/box_pack.in FILES ${EX}/terzaghi/materials.inc box_walls.inc
                 TIMEOUT 900)
set_tests_properties(pp_bigbox_prep PROPERTIES FIXTURES_SETUP bigbox)
foreach(v p1 m1 p10 m10 p1_frozen p1_np2 m10_frozen_np2)
  set(np 1)
  set(gtol 0)
  if(v MATCHES "np2")
    set(np 2)
  endif()
  if(v MATCHES "frozen")
    set(gtol 0.05)
  endif()
  if(v MATCHES "^p10")
    set(dp 1e7)
  elseif(v MATCHES "^m10")
    set(dp -1e7)
  elseif(v MATCHES "^m1")
    set(dp -1e6)
  else()
    set(dp 1e6)
  endif()
  poresp_deck_test(NAME pp_uniform_${v} DECK box_uniform.in NP ${np} VARS dp=${dp} gtol=${gtol}
                   FILES ${EX}/terzaghi/materials.inc ${CASES}/pp_bigbox_prep/bigbox.restart
                   CHECK check_uniform.py CHECK_ARGS ${dp} 1.2e-3)
  set_tests_properties(pp_uniform_${v} PROPERTIES FIXTURES_REQUIRED bigbox FIXTURES_SETUP pp_uniform_${v})
endforeach()
# surface_scale: a fixed traction scale (twice the automatic one) doubles every fluid force
# of a uniform excess pressure (check_surface_scale.py; 1e-9)
poresp_deck_test(NAME pp_surface_scale DECK box_surface_scale.in
                 FILES ${EX}/terzaghi/materials.inc ${CASES}/pp_bigbox_prep/bigbox.restart
                 CHECK check_surface_scale.py)
set_tests_properties(pp_surface_scale PROPERTIES FIXTURES_REQUIRED bigbox)
function(pp_compare_uniform name case ref)
  add_test(NAME ${name}
           COMMAND ${PORESP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_fields.py
                   ${CASES}/${ref} force.txt 1e-10 f_pp[5],f_pp[6],f_pp[7] f_pp[13]
           WORKING_DIRECTORY ${CASES}/${case})
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED "${ref};${case}"
                       ENVIRONMENT PYTHONPATH=${PROJECT_SOURCE_DIR}/unittest)
endfunction()
pp_compare_uniform(pp_uniform_mpi_np2 pp_uniform_p1_np2 pp_uniform_p1)

# Oedometer (periodic sides): PHYSICS 6.5 Terzaghi, with M from the drained run.
poresp_deck_test(NAME pp_oedo_prep DECK ${EX}/terzaghi/prep.in FILES ${EX}/terzaghi/materials.inc)
set_tests_properties(pp_oedo_prep PROPERTIES FIXTURES_SETUP oedo_pack)
poresp_deck_test(NAME pp_oedo_drained DECK ${EX}/terzaghi/load.in VARS coupled=0 nrun=10000
                 FILES ${EX}/terzaghi/materials.inc ${CASES}/pp_oedo_prep/oedo.restart)
set_tests_properties(pp_oedo_drained PROPERTIES FIXTURES_REQUIRED oedo_pack FIXTURES_SETUP oedo_M)
poresp_deck_test(NAME pp_terzaghi DECK ${EX}/terzaghi/load.in VARS coupled=1 nrun=32000
                 FILES ${EX}/terzaghi/materials.inc ${CASES}/pp_oedo_prep/oedo.restart
                 CHECK check_terzaghi.py CHECK_ARGS ${CASES}/pp_oedo_drained 0.05 0.05)
# Porous top platen (drained_wall), preloaded pack, ramped load with the Duhamel answer.
# The specification asks 3% for both; measured 4.4/3.1/2.9% of p0 (profile) and
# 4.0/3.5/2.5% of the final settlement at T = 0.05/0.2/0.5. 5% guards the current
# accuracy of this coarse column; the fine column below meets the specification.
set_tests_properties(pp_terzaghi PROPERTIES FIXTURES_REQUIRED "oedo_pack;oedo_M")
# The same column at twice the resolution (H/d about 37 instead of 18; permeability x4 so
# that the same steps span the same T): the specification's 3% for profile and settlement.
# Measured 2.2/1.6/1.5% of p0 and 1.7/0.8/0.1% of the final settlement: the errors of the
# coarse column halve, i.e. they are the grain-sized boundary layers at platen and base.
poresp_deck_test(NAME pp_oedo_prep_fine DECK ${EX}/terzaghi/prep.in VARS nz=50 FILES ${EX}/terzaghi/materials.inc)
set_tests_properties(pp_oedo_prep_fine PROPERTIES FIXTURES_SETUP oedo_pack_fine)
poresp_deck_test(NAME pp_oedo_drained_fine DECK ${EX}/terzaghi/load.in VARS coupled=0 nrun=12000
                 FILES ${EX}/terzaghi/materials.inc ${CASES}/pp_oedo_prep_fine/oedo.restart)
set_tests_properties(pp_oedo_drained_fine PROPERTIES FIXTURES_REQUIRED oedo_pack_fine FIXTURES_SETUP oedo_M_fine)
poresp_deck_test(NAME pp_terzaghi_fine DECK ${EX}/terzaghi/load.in VARS coupled=1 nrun=32000 perm=1.2e-11
                 FILES ${EX}/terzaghi/materials.inc ${CASES}/pp_oedo_prep_fine/oedo.restart
                 CHECK check_terzaghi.py CHECK_ARGS ${CASES}/pp_oedo_drained_fine 0.03 0.03)
set_tests_properties(pp_terzaghi_fine PROPERTIES FIXTURES_REQUIRED "oedo_pack_fine;oedo_M_fine")

# Coupling issue, item 7: buoyancy of a settled column in hydrostatic water (gravity from
# a fix gravity, atom-style hydrostatic p_init) against the same column dry (the base reported; 1e-4 with the grains held).
foreach(w 0 1)
  poresp_deck_test(NAME pp_gravity_column_${w} DECK gravity_column.in VARS wet=${w}
                   FILES ${EX}/terzaghi/materials.inc ${CASES}/pp_oedo_prep/oedo.restart)
  set_tests_properties(pp_gravity_column_${w} PROPERTIES FIXTURES_REQUIRED oedo_pack)
endforeach()
set_tests_properties(pp_gravity_column_0 PROPERTIES FIXTURES_SETUP gravity_dry)
add_test(NAME pp_buoyancy COMMAND ${PORESP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_buoyancy.py
         ${CASES}/pp_gravity_column_0 WORKING_DIRECTORY ${CASES}/pp_gravity_column_1)
set_tests_properties(pp_buoyancy PROPERTIES FIXTURES_REQUIRED "gravity_dry;oedo_pack" DEPENDS pp_gravity_column_1
                     ENVIRONMENT PYTHONPATH=${PROJECT_SOURCE_DIR}/unittest)
set_tests_properties(pp_gravity_column_1 PROPERTIES FIXTURES_SETUP gravity_wet)
set_tests_properties(pp_buoyancy PROPERTIES FIXTURES_REQUIRED "gravity_dry;gravity_wet")

# Coupling issue, stability: a saturated bonded prism pulled apart splits and the run
# ends with every field finite (no unstable-coupling ERROR for separating fragments).
set(BG ${PROJECT_SOURCE_DIR}/unittest/bondgran)
poresp_deck_test(NAME pp_fragment DECK fragment.in FILES ${BG}/ucs.data ${BG}/ucs_spec.in
                 CHECK check_fragment.py CHECK_ARGS 4e-3)
# ... and with force adjoint (the transposed strain): the split runs through as well; and
# before it splits (2000 steps, 5 MPa, free faces, every grain loaded by the transposed
# strain of its neighbours and of the ghost rows) 2 ranks give the fields and forces of 1
# to 1e-9
poresp_deck_test(NAME pp_fragment_adjoint DECK fragment.in FILES ${BG}/ucs.data ${BG}/ucs_spec.in
                 VARS "ppextra=force adjoint" CHECK check_fragment.py CHECK_ARGS 4e-3)
foreach(np 1 2)
  poresp_deck_test(NAME pp_adjoint_np${np} DECK fragment.in NP ${np} FILES ${BG}/ucs.data ${BG}/ucs_spec.in
                   VARS "ppextra=force adjoint" nrun=2000)
  set_tests_properties(pp_adjoint_np${np} PROPERTIES FIXTURES_SETUP pp_adjoint_np${np})
endforeach()
add_test(NAME pp_adjoint_mpi
         COMMAND ${PORESP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_fields.py
                 ${CASES}/pp_adjoint_np1 final.txt 1e-9 f_pp[1] f_pp[5],f_pp[6],f_pp[7]
         WORKING_DIRECTORY ${CASES}/pp_adjoint_np2)
set_tests_properties(pp_adjoint_mpi PROPERTIES FIXTURES_REQUIRED "pp_adjoint_np1;pp_adjoint_np2"
                     ENVIRONMENT PYTHONPATH=${PROJECT_SOURCE_DIR}/unittest)

# Restart in the middle of the diffusion run, on 1 and 2 ranks
foreach(np 1 2)
  poresp_deck_test(NAME pp_restart_np${np} DECK diffusion_restart.in NP ${np}
                   FILES ${EX}/diffusion/pack_lattice.inc CHECK check_restart.py)
endforeach()
# ... and with a moving wall in the strain measure, restarted between two updates
foreach(np 1 2)
  poresp_deck_test(NAME pp_restart_wall_np${np} DECK wall_restart.in NP ${np}
                   FILES ${EX}/diffusion/pack_lattice.inc CHECK check_restart.py)
endforeach()

# ... and on the frozen geometry (geometry_tol): the continued run refreshes at its first
# update, the uninterrupted one does not; with the skeleton at rest both geometries agree
foreach(np 1 2)
  poresp_deck_test(NAME pp_restart_wall_frozen_np${np} DECK wall_restart.in NP ${np} VARS gtol=0.05
                   FILES ${EX}/diffusion/pack_lattice.inc CHECK check_restart.py)
endforeach()

# a servo target that reads the fix's pressure (sigma - p) with a wall the fix carries the
# fluid for: a WARNING (the deck runs); a total-stress target: none
poresp_deck_test(NAME pp_warn_convention_mixed DECK warn_convention.in NP 1 VARS mixed=1
                 FILES ${EX}/diffusion/pack_lattice.inc
                 CHECK check_warning.py CHECK_ARGS "sp/wall/servo targets are total stresses")
poresp_deck_test(NAME pp_warn_convention_total DECK warn_convention.in NP 1 VARS mixed=0
                 FILES ${EX}/diffusion/pack_lattice.inc
                 CHECK check_warning.py CHECK_ARGS --absent "sp/wall/servo targets are total stresses")

# the undrained step limit re-evaluated with the porosity a run left: a bar compacted at its
# wall from 0.95 of the init limit warns after the run; not moved, it does not
poresp_deck_test(NAME pp_warn_porosity DECK warn_porosity.in NP 1 FILES ${EX}/diffusion/pack_lattice.inc
                 CHECK check_warning.py CHECK_ARGS "the porosity fell during the run")
poresp_deck_test(NAME pp_warn_porosity_none DECK warn_porosity.in NP 1 VARS travel=0
                 FILES ${EX}/diffusion/pack_lattice.inc
                 CHECK check_warning.py CHECK_ARGS --absent "the porosity fell during the run")

# the cost line after each run: once per run on any number of ranks, the right update count
foreach(np 1 2)
  poresp_deck_test(NAME pp_cost_line_np${np} DECK cost_line.in NP ${np}
                   FILES ${EX}/diffusion/pack_lattice.inc CHECK check_cost_line.py CHECK_ARGS 3 2)
endforeach()

# Bad input: each deck stops with an ERROR containing the expected text.
set(ERRCHECK ${PROJECT_SOURCE_DIR}/unittest/servowall/check_error.py)
function(pp_error name args expected)
  poresp_deck_test(NAME pp_error_${name} DECK bad_input.in NP 1 VARS "args=${args}"
                   CHECK ${ERRCHECK} CHECK_ARGS --expect-error "${expected}" TIMEOUT 60)
endfunction()
pp_error(unknown_kw "n0 0.1 permeability 1e-15 foo 1" "unknown keyword 'foo'")
pp_error(missing_value "n0 0.1 permeability" "keyword 'permeability' needs 1 value")
pp_error(not_number "n0 abc permeability 1e-15" "keyword 'n0' expects a number, got 'abc'")
pp_error(n0_range "n0 1.2 permeability 1e-15" "n0 = 1.2 must lie in (0,1)")
pp_error(no_n0 "permeability 1e-15" "n0 (initial porosity) is required")
pp_error(no_perm "n0 0.1" "keyword permeability is required")
pp_error(perm_neg "n0 0.1 permeability -1" "permeability must be > 0")
pp_error(visc_zero "n0 0.1 permeability 1e-15 viscosity 0" "viscosity must be > 0")
pp_error(kf_neg "n0 0.1 permeability 1e-15 Kf -2" "Kf must be > 0")
pp_error(h_zero "n0 0.1 permeability 1e-15 h 0" "h must be > 0")
pp_error(h_both "n0 0.1 permeability 1e-15 h 0.001 h_over_d 1" "either h or h_over_d")
pp_error(kernel "n0 0.1 permeability 1e-15 kernel gauss" "kernel 'gauss' unknown")
pp_error(group "n0 0.1 permeability 1e-15 drained nosuch 0" "group 'nosuch' does not exist")
pp_error(every "n0 0.1 permeability 1e-15 every 0" "keyword 'every' expects a positive integer")
pp_error(biot "n0 0.1 permeability 1e-15 biot 1.5" "biot coefficient must lie in")
pp_error(cav "n0 0.1 permeability 1e-15 cavitation 1e5" "cavitation pressure must not exceed p_ref")
pp_error(pinit_var "n0 0.1 permeability 1e-15 p_init v_nosuch" "p_init v_nosuch is not")
pp_error(drained_var "n0 0.1 permeability 1e-15 drained all v_vx" "drained pressure v_vx is not an equal-style")
pp_error(strain "n0 0.1 permeability 1e-15 strain divergence" "keyword 'strain' was removed")
pp_error(gradient "n0 0.1 permeability 1e-15 gradient symmetric" "keyword 'gradient' was removed")
pp_error(biot_no_ks "n0 0.1 permeability 1e-15 biot 0.7" "biot < 1 needs a finite grain modulus Ks")
pp_error(ks_below_kf "n0 0.1 permeability 1e-15 Ks 1e9" "Ks must exceed Kf")
pp_error(ks_alone "n0 0.1 permeability 1e-15 Ks 3.7e10" "a finite Ks needs Kd")
pp_error(kd_above_ks "n0 0.1 permeability 1e-15 Ks 3.7e10 Kd 4e10" "Kd must be below Ks")
pp_error(biot_kd "n0 0.1 permeability 1e-15 Ks 3.7e10 Kd 1e10 biot 0.5" "biot and Kd/Ks disagree")
pp_error(traction "n0 0.1 permeability 1e-15 traction maybe" "traction must be yes or no")
pp_error(kmax "n0 0.1 permeability 1e-15 k_max 1e-16" "k_max must not be below the permeability")
pp_error(gravity_fix "n0 0.1 permeability 1e-15 gravity 1000 nosuch" "gravity 'nosuch' is not a fix gravity")
pp_error(gravity_rho "n0 0.1 permeability 1e-15 gravity -1 0 0 -9.81" "the fluid density must be >= 0")
pp_error(substeps "n0 0.1 permeability 1e3" "sub-cycles per update")
pp_error(diffusion "n0 0.1 permeability 1e-15 diffusion crank" "diffusion must be explicit or implicit")
pp_error(cg_tol "n0 0.1 permeability 1e-15 diffusion implicit cg_tol 2" "cg_tol must lie in (0,1), got '2'")
pp_error(cg_maxiter "n0 0.1 permeability 1e-15 diffusion implicit cg_maxiter -3"
         "keyword 'cg_maxiter' expects a positive integer, got '-3'")
pp_error(cg_explicit "n0 0.1 permeability 1e-15 cg_tol 1e-8" "cg_tol and cg_maxiter need diffusion implicit")
pp_error(gtol_neg "n0 0.1 permeability 1e-15 geometry_tol -0.1" "geometry_tol must be >= 0")
pp_error(simd_bad "n0 0.1 permeability 1e-15 simd on" "simd must be auto or off")
pp_error(wall "n0 0.1 permeability 1e-15 wall m1" "wall 'm1' is not a fix sp/wall/servo")
pp_error(drained_wall "n0 0.1 permeability 1e-15 drained_wall m1 0" "drained_wall 'm1' is not a fix sp/wall/servo")
pp_error(drained_wall_value "n0 0.1 permeability 1e-15 drained_wall m1" "keyword 'drained_wall' needs 2 value")
poresp_deck_test(NAME pp_error_atom_style DECK bad_input.in NP 1
                 VARS astyle=atomic "args=n0 0.1 permeability 1e-15"
                 CHECK ${ERRCHECK} CHECK_ARGS --expect-error "requires an atom style with per-particle" TIMEOUT 60)
# Terzaghi on 2 ranks against the serial run (within 1%)
set_tests_properties(pp_terzaghi PROPERTIES FIXTURES_SETUP terzaghi_np1)
poresp_deck_test(NAME pp_terzaghi_np2 DECK ${EX}/terzaghi/load.in NP 2 VARS coupled=1 nrun=12000
                 FILES ${EX}/terzaghi/materials.inc ${CASES}/pp_oedo_prep/oedo.restart
                 CHECK compare_terzaghi.py CHECK_ARGS ${CASES}/pp_terzaghi)
set_tests_properties(pp_terzaghi_np2 PROPERTIES FIXTURES_REQUIRED "oedo_pack;terzaghi_np1")

# Frozen geometry (geometry_tol 0.05): the Terzaghi column within 1% of the run with a new
# geometry at every update (pp_terzaghi), the same on 2 ranks within 1% of 1 rank, the
# fine column within the specification's 3% (profile and settlement), and Skempton's B
# in the six-wall box (wall images on the frozen geometry) within 3%.
poresp_deck_test(NAME pp_terzaghi_frozen DECK ${EX}/terzaghi/load.in VARS coupled=1 nrun=12000 gtol=0.05
                 FILES ${EX}/terzaghi/materials.inc ${CASES}/pp_oedo_prep/oedo.restart
                 CHECK compare_terzaghi.py CHECK_ARGS ${CASES}/pp_terzaghi)
set_tests_properties(pp_terzaghi_frozen PROPERTIES FIXTURES_REQUIRED "oedo_pack;terzaghi_np1"
                     FIXTURES_SETUP terzaghi_frozen_np1)
poresp_deck_test(NAME pp_terzaghi_frozen_np2 DECK ${EX}/terzaghi/load.in NP 2 VARS coupled=1 nrun=12000 gtol=0.05
                 FILES ${EX}/terzaghi/materials.inc ${CASES}/pp_oedo_prep/oedo.restart
                 CHECK compare_terzaghi.py CHECK_ARGS ${CASES}/pp_terzaghi_frozen)
set_tests_properties(pp_terzaghi_frozen_np2 PROPERTIES FIXTURES_REQUIRED "oedo_pack;terzaghi_frozen_np1")
poresp_deck_test(NAME pp_terzaghi_fine_frozen DECK ${EX}/terzaghi/load.in
                 VARS coupled=1 nrun=32000 perm=1.2e-11 gtol=0.05
                 FILES ${EX}/terzaghi/materials.inc ${CASES}/pp_oedo_prep_fine/oedo.restart
                 CHECK check_terzaghi.py CHECK_ARGS ${CASES}/pp_oedo_drained_fine 0.03 0.03)
set_tests_properties(pp_terzaghi_fine_frozen PROPERTIES FIXTURES_REQUIRED "oedo_pack_fine;oedo_M_fine")
poresp_deck_test(NAME pp_skempton_frozen DECK box_skempton.in VARS gtol=0.05
                 FILES ${EX}/terzaghi/materials.inc box_walls.inc box_strain.py ${CASES}/pp_box_prep/box.restart
                 CHECK check_box.py CHECK_ARGS skempton ${CASES}/pp_box_drained_iso)
set_tests_properties(pp_skempton_frozen PROPERTIES FIXTURES_REQUIRED "box_pack;box_iso")

# Stability (PHYSICS 5): water (K_f/n = 22 GPa) on the soft test pack with a DEM step
# 24x above the undrained estimate. The run must warn with a suggested step and then stop
# with an ERROR instead of blowing the pack apart.
poresp_deck_test(NAME pp_unstable DECK box_skempton.in VARS Kf=2.2e9 perm=1e-17 every=5 nrun=3000
                 FILES ${EX}/terzaghi/materials.inc box_walls.inc ${CASES}/pp_box_prep/box.restart
                 CHECK ${ERRCHECK} CHECK_ARGS --expect-error "unstable coupling" TIMEOUT 120)
set_tests_properties(pp_unstable PROPERTIES FIXTURES_REQUIRED box_pack)
