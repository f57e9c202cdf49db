# The water/rock regime (coupling issue 11, item 5): water (K_f = 2.2e9 Pa) with stiff
# Hertz grains (E = 10 GPa, materials_stiff.inc) at 20 MPa. The packs are those of
# unittest/porepressure (fixtures box_pack, oedo_pack, oedo_pack_fine: prepared at
# 100 kPa with E = 5e7), read at 200 x their stresses, where a Hertz pack with 200 x E is
# in equilibrium with the same overlaps (materials_stiff.inc); so no pack is prepared
# here. Every exact answer uses moduli measured drained on the same pack at the same load.
set(CASES ${CMAKE_BINARY_DIR}/unittest/cases)
set(EX ${PROJECT_SOURCE_DIR}/examples)
set(PP ${PROJECT_SOURCE_DIR}/unittest/porepressure)
set(WKF 2.2e9)    # water
set(WN0 0.39)     # the packs' porosity (0.385 box, 0.387 oedometer column), rounded

# PHYSICS 6.4, Skempton B of the six-wall box with water: K_d measured drained by the
# volume between the walls (20 MPa -> 20 MPa + ds), then the same step sealed with the
# walls given to the fix. B = 1 / (1 + K_d n / K_f) = 0.95: the fluid's compressibility
# is 5% of the answer, so a B of 1 fails the 3%. Three (ds, permeability) pairs. The
# permeability is high (D = k / (mu S_s) = 17-56 m^2/s, 57-188 diffusion sub-cycles per
# update) because a box undrained at the grain scale is unstable with water at this step:
# k = 3e-15 and 5e-14 (D = 0.017, 0.28 m^2/s) stop with the fix's unstable-coupling
# ERROR within 1200 steps at every 5, 3e-15 also at every 2 and 1; bench/stability.
# The first pair also on 2 ranks. 4000 steps: the box volume settles within 1e-6 in 2000
# (checked over 10000, where p drifts by 0.05%).
foreach(cs 2e6,3e-12 4e6,1e-11 8e6,3e-12)
  string(REPLACE "," ";" c ${cs})
  list(GET c 0 ds)
  list(GET c 1 kk)
  string(REGEX REPLACE "e.*" "" tag ${ds})
  poresp_deck_test(NAME water_box_drained_ds${tag} DECK box_drained.in VARS ds=${ds} nrun=4000
                   FILES materials_stiff.inc ${PP}/box_walls.inc ${CASES}/pp_box_prep/box.restart)
  set_tests_properties(water_box_drained_ds${tag} PROPERTIES FIXTURES_REQUIRED box_pack
                       FIXTURES_SETUP water_box_Kd_ds${tag})
  set(nps 1)
  if(tag STREQUAL 2)
    set(nps 1 2)
  endif()
  foreach(np ${nps})
    set(name water_skempton_ds${tag})
    if(np EQUAL 2)
      set(name water_skempton_ds${tag}_np2)
    endif()
    poresp_deck_test(NAME ${name} DECK box_skempton.in NP ${np}
                     VARS ds=${ds} perm=${kk} Kf=${WKF} n0=${WN0} nrun=4000
                     FILES materials_stiff.inc ${PP}/box_walls.inc ${PP}/box_strain.py ${CASES}/pp_box_prep/box.restart
                     CHECK ${PP}/check_box.py
                     CHECK_ARGS skempton ${CASES}/water_box_drained_ds${tag} Kf=${WKF} n=${WN0} ds=${ds} s1=16000)
    set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED "box_pack;water_box_Kd_ds${tag}")
  endforeach()
endforeach()

# PHYSICS 6.5, Terzaghi consolidation with water: the oedometer columns of
# examples/terzaghi (coarse: H/d about 18, ~1600 spheres; fine: H/d about 37, ~3200),
# sigma0 = 20 MPa, porous top platen, impermeable base, a load step q (below the 26 MPa
# preload) with its own permeability, every 5. For each (q, k): M measured drained on the
# same column at the same q, then profile (1 mm layer means, % of p0) and settlement (% of
# the final one) at T = 0.05, 0.2, 0.5 against the analytic solution: 5% (coarse) and 3%
# (fine), the specification's figures. Each run reaches T = 0.53 (dumps every 250 steps);
# the drained runs settle within 2e-4 of the final travel in 4000 steps (checked on 12000).
# The coupled platens servo with `integral 0.003`: the proportional servo lags a
# consolidating column (4.4% of q 1000 steps after the load step, 1.7% after 3000, fine
# q 1 MPa), which lowered p everywhere at T = 0.05 (it had made fine q 2 MPa k 6.4e-13
# pass at 2.21%: with the platen holding its load that case reads 4.96%).
# The fine column is run at k where consolidation is slow against the column's wave
# period (about 7e-5 s; H^2/c_v = 0.011 s at k 2e-13, 40x the period at 8e-13): measured
# before the first-moment terms below, at
# T = 0.05, q 2 MPa: 4.96% at k 6.4e-13, 2.94% at 2e-13; q 4 MPa: 3.19% at 1.6e-13,
# 3.10% at 8e-14 (no longer k-dependent).
# With the drained wall's first-moment terms (doc/fix_sp_porepressure.md, Diffusion; the
# rigid-skeleton tests below) the early error of order h near the platen is gone: before
# them fine q 4 MPa read 3.19% at T = 0.05 (3.98% at h_over_d 1.5), the coarse column
# 4.3-4.4%.
# Measured (max layer error at T = 0.05 / 0.2 / 0.5 in % of p0; settlement within 1.4%),
# doc/validation_porepressure.md:
#   coarse q 2 MPa k 8e-14 2.41/2.83/2.35, 3 MPa 9e-14 2.24/2.44/2.06, 4 MPa 8.5e-14
#          2.14/2.51/2.09; 4 MPa 7e-14: unstable (the fix's ERROR after 14000 steps:
#          D = 0.40 m^2/s no longer damps the held fluid force, bench/stability/RESULTS.md),
#          so k >= 8e-14 at every 5;
#   fine   q 1 MPa k 2e-13 2.36/2.80/1.20, 2 MPa 2e-13 2.15/1.50/0.34, 3 MPa 2.5e-13
#          2.71/0.83/0.38, 4 MPa 1.6e-13 2.26/0.80/0.56.
# (column, q, k, coupled steps, DISABLED)
set(WCASES coarse,2e6,8e-14,27500,0 coarse,3e6,9e-14,24500,0 coarse,4e6,8.5e-14,26000,0
           fine,1e6,2e-13,42000,0 fine,2e6,2e-13,42000,0 fine,3e6,2.5e-13,34000,0
           fine,4e6,1.6e-13,52000,0)
foreach(cs ${WCASES})
  string(REPLACE "," ";" c ${cs})
  list(GET c 0 col)
  list(GET c 1 q)
  list(GET c 2 kk)
  list(GET c 3 nrun)
  list(GET c 4 skip)
  if(col STREQUAL coarse)
    set(pack oedo_pack)
    set(restart ${CASES}/pp_oedo_prep/oedo.restart)
    set(tol 0.05)
  else()
    set(pack oedo_pack_fine)
    set(restart ${CASES}/pp_oedo_prep_fine/oedo.restart)
    set(tol 0.03)
  endif()
  string(REGEX REPLACE "e.*" "" tag ${q})
  set(dname water_oedo_drained_${col}_q${tag})
  poresp_deck_test(NAME ${dname} DECK oedo_load.in VARS coupled=0 q=${q} nrun=4000
                   FILES materials_stiff.inc ${restart})
  set_tests_properties(${dname} PROPERTIES FIXTURES_REQUIRED ${pack} FIXTURES_SETUP ${dname})
  set(tname water_terzaghi_${col}_q${tag})
  poresp_deck_test(NAME ${tname} DECK oedo_load.in
                   VARS coupled=1 q=${q} perm=${kk} nrun=${nrun} Kf=${WKF} n0=${WN0} every=5 ndump=250 ki=0.003
                   FILES materials_stiff.inc ${restart}
                   CHECK check_water_terzaghi.py CHECK_ARGS ${CASES}/${dname} ${tol} ${tol} q=${q} Kf=${WKF})
  set_tests_properties(${tname} PROPERTIES FIXTURES_REQUIRED "${pack};${dname}")
  if(skip)
    set_tests_properties(${dname} ${tname} PROPERTIES DISABLED TRUE)
  endif()
endforeach()

# The drained wall on a rigid skeleton: diffusion out of the fine column (grains held
# still, layered at the platen) against the Terzaghi series with M -> infinity, 1 mm layer
# means within 1% of p0 at T = 0.05, 0.2, 0.5, for h_over_d 1.2 and 1.5, and on 2 ranks.
# Measured with the drained-wall rows' first-moment terms (doc/fix_sp_porepressure.md,
# Diffusion): 0.62/0.31/0.22% (1.2), 0.30/0.38/0.50% (1.5); without them 1.89/0.96/0.46%
# and 2.95/1.50/0.74%: the platen drained as if it lay a quarter of a grain lower.
foreach(hod 1.2 1.5)
  string(REPLACE "." "" tag ${hod})
  set(nps 1)
  if(tag STREQUAL 12)
    set(nps 1 2)
  endif()
  foreach(np ${nps})
    set(name water_rigid_drain_h${tag})
    if(np EQUAL 2)
      set(name water_rigid_drain_h${tag}_np2)
    endif()
    poresp_deck_test(NAME ${name} DECK rigid_drain.in NP ${np} VARS hod=${hod}
                     FILES materials_stiff.inc ${CASES}/pp_oedo_prep_fine/oedo.restart
                     CHECK check_rigid_drain.py CHECK_ARGS 0.01)
    set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED oedo_pack_fine)
  endforeach()
endforeach()
set_tests_properties(water_rigid_drain_h12 water_rigid_drain_h12_np2 PROPERTIES FIXTURES_SETUP water_rigid_drain)
# 2 ranks give the serial pressures to 1e-10 (relative to the largest)
add_test(NAME water_rigid_drain_mpi_np2
         COMMAND ${PORESP_PYTHON} ${PROJECT_SOURCE_DIR}/unittest/porepressure/compare_fields.py
                 ${CASES}/water_rigid_drain_h12 final.txt 1e-10 f_pp[1]
         WORKING_DIRECTORY ${CASES}/water_rigid_drain_h12_np2)
set_tests_properties(water_rigid_drain_mpi_np2 PROPERTIES FIXTURES_REQUIRED water_rigid_drain
                     ENVIRONMENT PYTHONPATH=${PROJECT_SOURCE_DIR}/unittest)

# diffusion implicit (issue 13): the same rigid column by backward Euler, updated every 20
# steps (an interval of 8.9 explicit limits: 31 CG iterations per update, where explicit
# sub-cycles 10 times), within the same 1%. Measured 0.40/0.30/0.29% (explicit at every 5:
# 0.62/0.31/0.22%). On 2 ranks the CG's sums run in another order, so the pressures are not
# bit-equal: each solve lands within cg_tol (1e-10) of the backward-Euler state in its
# W-norm, and 1e-8 of the largest pressure bounds that over the run's 450 contracting
# updates (measured 5.5e-15). Dumps every 100 steps: at an update.
foreach(np 1 2)
  set(name water_rigid_drain_implicit)
  if(np EQUAL 2)
    set(name water_rigid_drain_implicit_np2)
  endif()
  poresp_deck_test(NAME ${name} DECK rigid_drain.in NP ${np} VARS every=20 ndump=100 "ppextra=diffusion implicit"
                   FILES materials_stiff.inc ${CASES}/pp_oedo_prep_fine/oedo.restart
                   CHECK check_rigid_drain.py CHECK_ARGS 0.01)
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED oedo_pack_fine FIXTURES_SETUP ${name})
endforeach()
add_test(NAME water_rigid_drain_implicit_mpi_np2
         COMMAND ${PORESP_PYTHON} ${PROJECT_SOURCE_DIR}/unittest/porepressure/compare_fields.py
                 ${CASES}/water_rigid_drain_implicit final.txt 1e-8 f_pp[1]
         WORKING_DIRECTORY ${CASES}/water_rigid_drain_implicit_np2)
set_tests_properties(water_rigid_drain_implicit_mpi_np2 PROPERTIES
                     FIXTURES_REQUIRED "water_rigid_drain_implicit;water_rigid_drain_implicit_np2"
                     ENVIRONMENT PYTHONPATH=${PROJECT_SOURCE_DIR}/unittest)

# Kozeny-Carman (issue 11, item 8) through the fine column after a drained load step
# from sigma0 = 20 MPa, then held rigid: q = +4 MPa compacts it (n 0.05 -> 0.0448,
# k/k0 = 0.713): the diffusivity fitted to the inflow within 5% of the law's (measured
# +1.0%), profiles within 2% of p_w (0.83/0.48/0.33%); q = -4 MPa dilates it (n 0.0559, the
# law 1.44 k0) against k_max = 1.25 k0, which binds (fitted 0.995). A constant permeability
# would read +40% and -20%.
foreach(cs law,4e6,1e-12 cap,-4e6,1.25e-14)
  string(REPLACE "," ";" c ${cs})
  list(GET c 0 tag)
  list(GET c 1 q)
  list(GET c 2 kmax)
  poresp_deck_test(NAME water_kozeny_carman_${tag} DECK kc_drain.in VARS perm=1e-14 kmax=${kmax} q=${q}
                   FILES materials_stiff.inc ${CASES}/pp_oedo_prep_fine/oedo.restart
                   CHECK check_kc_drain.py CHECK_ARGS 1e-14 ${kmax} 0.05 0.02)
  set_tests_properties(water_kozeny_carman_${tag} PROPERTIES FIXTURES_REQUIRED oedo_pack_fine)
endforeach()

# Cavitation in a deck (issue 11, items 6 and 8): the sealed water box flooded at 1 MPa,
# unloaded by 3 MPa past p_cav = 0, held, reloaded to 1 MPa above the start; 1 and 2 ranks
# (check_cavitation.py). Measured: every grain with a cavity at p_cav (15994 grain-dumps),
# the stored fluid 0.987-0.994 of the strain source, dp/deps -K_f/n +0.15% before and +0.84%
# after the refill.
foreach(np 1 2)
  set(name water_cavitation)
  if(np EQUAL 2)
    set(name water_cavitation_np2)
  endif()
  poresp_deck_test(NAME ${name} DECK box_cavitation.in NP ${np}
                   FILES materials_stiff.inc ${PP}/box_walls.inc ${CASES}/pp_box_prep/box.restart
                   CHECK check_cavitation.py CHECK_ARGS 1e6 ${WKF} ${WN0})
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED box_pack)
endforeach()
