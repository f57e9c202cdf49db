# Random-packing specimens (examples/specimen/make_specimen.py --packing random) and the rigs
# on them (issue 12). Each make_* test writes a specimen into build/unittest/cases/<name>/ that
# the deck tests after it read (DEPENDS).
set(CASES ${CMAKE_BINARY_DIR}/unittest/cases)
set(SPEC_DIR ${PROJECT_SOURCE_DIR}/examples/specimen)
set(MAKE_SPECIMEN ${SPEC_DIR}/make_specimen.py)

# specimen_make_cube: a random cube of 8 mm, r in [0.30, 0.50] mm (r_max/r_min = 1.66, uniform
# in r), compacted to 0.1 MPa by frictionless servo walls, floaters removed: ~1100 grains
add_test(NAME specimen_make_cube
         COMMAND ${CMAKE_COMMAND} -E env LIGGGHTS=$<TARGET_FILE:liggghts-poresp>
                 ${PORESP_PYTHON} ${MAKE_SPECIMEN} ${CASES}/specimen_make_cube/cube.data
                 --packing random --shape prism --width 0.008 --height 0.008 --rmax 0.0005 --seed 1)
set_tests_properties(specimen_make_cube PROPERTIES TIMEOUT 300
                     FIXTURES_SETUP spec_cube)
# quasi-static E and nu of the bonded cube along x, y and z (examples/specimen/elastic.in)
set(CUBE ${CASES}/specimen_make_cube)
foreach(ax 1 2 3)
  poresp_deck_test(NAME specimen_E_axis${ax} DECK ${SPEC_DIR}/elastic.in NP 1
                   CHECK check_elastic.py
                   VARS data=${CUBE}/cube.data spec=${CUBE}/cube_spec.in axis=${ax}
                   CHECK_ARGS one axis${ax} TIMEOUT 300)
  set_tests_properties(specimen_E_axis${ax} PROPERTIES FIXTURES_REQUIRED spec_cube
                       FIXTURES_SETUP spec_cube_E)
endforeach()
# isotropy: E along x, y, z within 5% of each other; the interior porosity of a dense random
# packing of these spheres (0.33-0.40; fcc would be 0.26-0.36, a loose random packing 0.40-0.45)
add_test(NAME specimen_isotropy
         COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR}/unittest
                 ${PORESP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_elastic.py iso 0.05
                 ${CASES}/specimen_E_axis1 ${CASES}/specimen_E_axis2 ${CASES}/specimen_E_axis3
                 --spec ${CUBE}/cube_spec.in --porosity 0.33 0.40)
set_tests_properties(specimen_isotropy PROPERTIES FIXTURES_REQUIRED "spec_cube;spec_cube_E"
                     DEPENDS "specimen_E_axis1;specimen_E_axis2;specimen_E_axis3")

# ---------------- rigs on small random specimens (default, quasi-static strain rate)
# specimen_make_rigprism: prism 5 x 5 x 10 mm, r in [0.30, 0.50] mm (~460 grains);
# specimen_make_rigdisc: flattened Brazilian disc D 10 mm, t 5 mm (~620 grains)
add_test(NAME specimen_make_rigprism
         COMMAND ${CMAKE_COMMAND} -E env LIGGGHTS=$<TARGET_FILE:liggghts-poresp>
                 ${PORESP_PYTHON} ${MAKE_SPECIMEN} ${CASES}/specimen_make_rigprism/prism.data
                 --packing random --shape prism --width 0.005 --height 0.01 --rmax 0.0005 --seed 3)
set_tests_properties(specimen_make_rigprism PROPERTIES TIMEOUT 300 FIXTURES_SETUP rig_prism)
add_test(NAME specimen_make_rigdisc
         COMMAND ${CMAKE_COMMAND} -E env LIGGGHTS=$<TARGET_FILE:liggghts-poresp>
                 ${PORESP_PYTHON} ${MAKE_SPECIMEN} ${CASES}/specimen_make_rigdisc/disc.data
                 --packing random --shape disc --width 0.01 --height 0.005 --rmax 0.0005 --seed 4)
set_tests_properties(specimen_make_rigdisc PROPERTIES TIMEOUT 300 FIXTURES_SETUP rig_disc)
set(RP ${CASES}/specimen_make_rigprism)
set(RD ${CASES}/specimen_make_rigdisc)
set(EX ${PROJECT_SOURCE_DIR}/examples)

# specimen_make_ucsprism: the UCS prism 7 x 7 x 14 mm, r in [0.30, 0.50] mm, seed 3 (~1350
# grains, ~9 across). On the 5 mm rig prism (~5 grains across) the first bonds break at 51% of
# the peak, at the edge under the top platen, and the edge spalls: E50 -8%, nu50 +0.05 against
# the quasi-static values even with gauges that exclude the spalled grains (between 10 and 40%
# of the peak the same rig gives E +0.2%, nu -0.003), so E50 and nu50 (40-60% of the peak, ISRM)
# measure cracking there, not elasticity. doc/validation_bond_gran.md section 2.
add_test(NAME specimen_make_ucsprism
         COMMAND ${CMAKE_COMMAND} -E env LIGGGHTS=$<TARGET_FILE:liggghts-poresp>
                 ${PORESP_PYTHON} ${MAKE_SPECIMEN} ${CASES}/specimen_make_ucsprism/prism.data
                 --packing random --shape prism --width 0.007 --height 0.014 --rmax 0.0005 --seed 3)
set_tests_properties(specimen_make_ucsprism PROPERTIES TIMEOUT 300 FIXTURES_SETUP ucs_prism)
set(UP ${CASES}/specimen_make_ucsprism)
# quasi-static E, nu of the UCS prism (the independent reference of the UCS rig's E50, nu50)
poresp_deck_test(NAME rig_elastic DECK ${SPEC_DIR}/elastic.in NP 1 CHECK check_elastic.py
                 VARS data=${UP}/prism.data spec=${UP}/prism_spec.in axis=3 CHECK_ARGS one qs TIMEOUT 300)
set_tests_properties(rig_elastic PROPERTIES FIXTURES_REQUIRED ucs_prism FIXTURES_SETUP rig_qs)
# UCS at the default strain rate: post-peak drop, I < 1e-4, E50 within 5% and nu50 within 0.03
# of the quasi-static values. The gauges count only the grains still bonded to the specimen
# (fix bond/gran/cluster): grains that spall off fly at metres per second and, kept in the
# band means, gave nu50 3.7 and E50 +17% on the 5 mm prism.
poresp_deck_test(NAME rig_ucs DECK ${EX}/ucs/ucs.in NP 1 CHECK check_rigs.py
                 VARS data=${UP}/prism.data spec=${UP}/prism_spec.in CHECK_ARGS ucs ${CASES}/rig_elastic
                 TIMEOUT 300)
set_tests_properties(rig_ucs PROPERTIES FIXTURES_REQUIRED "ucs_prism;rig_qs" FIXTURES_SETUP rig_ucs)
# rate convergence: half the platen speed changes the UCS and E50 by less than 2%
poresp_deck_test(NAME rig_ucs_halfrate DECK ${EX}/ucs/ucs.in NP 1 CHECK check_rigs.py
                 VARS data=${UP}/prism.data spec=${UP}/prism_spec.in erate=1.0
                 CHECK_ARGS same ${CASES}/rig_ucs 0.02 E TIMEOUT 300)
set_tests_properties(rig_ucs_halfrate PROPERTIES FIXTURES_REQUIRED "ucs_prism;rig_ucs")
# Brazilian at the default strain rate: post-peak drop, I < 1e-4, a central split
poresp_deck_test(NAME rig_bts DECK ${EX}/brazilian/brazilian.in NP 1 CHECK check_rigs.py
                 VARS data=${RD}/disc.data spec=${RD}/disc_spec.in CHECK_ARGS bts TIMEOUT 300)
set_tests_properties(rig_bts PROPERTIES FIXTURES_REQUIRED rig_disc FIXTURES_SETUP rig_bts)
# the same on 2 ranks: BTS within 1%
poresp_deck_test(NAME rig_bts_np2 DECK ${EX}/brazilian/brazilian.in NP 2 CHECK check_rigs.py
                 VARS data=${RD}/disc.data spec=${RD}/disc_spec.in CHECK_ARGS same ${CASES}/rig_bts 0.01
                 TIMEOUT 300)
set_tests_properties(rig_bts_np2 PROPERTIES FIXTURES_REQUIRED "rig_disc;rig_bts")
# triaxial at three confinements on the rig prism: sigma3 held within 2% (the envelope is fitted
# on the UCS prism, rig_envelope below; these are the dry references of the saturated rigs)
foreach(s3 2e6 5e6 1e7)
  poresp_deck_test(NAME rig_triax_${s3} DECK ${EX}/triaxial/triaxial.in NP 1 CHECK check_rigs.py
                   VARS data=${RP}/prism.data spec=${RP}/prism_spec.in sig3=${s3}
                   CHECK_ARGS triax ${s3} TIMEOUT 300)
  set_tests_properties(rig_triax_${s3} PROPERTIES FIXTURES_REQUIRED rig_prism FIXTURES_SETUP rig_triax)
endforeach()
# saturated and drained (examples/triaxial/drained.inc: water at p0 = 5 MPa on all six porous
# platens) at total sigma3 = 10 MPa: the peak q of the dry run at 5 MPa within 5% (coupling
# issue, item 3, the triaxial rig; saturated-rock issue, item 1)
poresp_deck_test(NAME rig_triax_drained DECK ${EX}/triaxial/triaxial.in NP 1 CHECK check_rigs.py
                 VARS data=${RP}/prism.data spec=${RP}/prism_spec.in sig3=1e7 fluid=${EX}/triaxial/drained.inc p0=5e6
                 CHECK_ARGS effective 1e7 5e6 ${CASES}/rig_triax_5e6 0.05 TIMEOUT 600)
set_tests_properties(rig_triax_drained PROPERTIES FIXTURES_REQUIRED "rig_prism;rig_triax" DEPENDS rig_triax_5e6
                     FIXTURES_SETUP rig_triax_drained)
# Limit modes against coupled, in their limits (saturated-rock issue, model selection): mode
# drained on the drained run above (run = 1e3-1e4 t_d, Pi 8e-7), mode undrained on a
# loading at k = 1e-19 (run = 4e-5 t_d, Pi 33) to q = 3.3 MPa: q, mean p and the peak within
# 2% of coupled, the coupled runs WARN that the limit mode would do, the limit runs do not
# WARN that they misfit; compared up to the earlier of the two peaks (after it the fracture
# decides). Measured: 2.9e-3 (drained; the coupled run peaks 200 steps later), 3e-3 (undrained).
poresp_deck_test(NAME rig_mode_drained DECK ${EX}/triaxial/triaxial.in NP 1 CHECK check_rigs.py
                 VARS data=${RP}/prism.data spec=${RP}/prism_spec.in sig3=1e7 fluid=${EX}/triaxial/drained.inc p0=5e6
                      mode=drained
                 CHECK_ARGS limit ${CASES}/rig_triax_drained 0.02 drained TIMEOUT 600)
set_tests_properties(rig_mode_drained PROPERTIES FIXTURES_REQUIRED "rig_prism;rig_triax_drained"
                     FIXTURES_SETUP rig_mode_drained)
# the saturated rig on 2 ranks: the same peak q within 1% (saturated-rock issue)
poresp_deck_test(NAME rig_mode_drained_np2 DECK ${EX}/triaxial/triaxial.in NP 2 CHECK check_rigs.py
                 VARS data=${RP}/prism.data spec=${RP}/prism_spec.in sig3=1e7 fluid=${EX}/triaxial/drained.inc p0=5e6
                      mode=drained
                 CHECK_ARGS peak ${CASES}/rig_mode_drained 0.01 TIMEOUT 600)
set_tests_properties(rig_mode_drained_np2 PROPERTIES FIXTURES_REQUIRED "rig_prism;rig_mode_drained" PROCESSORS 2)
poresp_deck_test(NAME rig_undrained_coupled DECK ${EX}/triaxial/triaxial.in NP 1 CHECK check_rigs.py
                 VARS data=${RP}/prism.data spec=${RP}/prism_spec.in sig3=1e7 fluid=${EX}/triaxial/rate.inc p0=5e6
                      perm=1e-19 nsteps=30000
                 CHECK_ARGS triax 1e7 TIMEOUT 300)
set_tests_properties(rig_undrained_coupled PROPERTIES FIXTURES_REQUIRED rig_prism FIXTURES_SETUP rig_undrained_coupled)
poresp_deck_test(NAME rig_mode_undrained DECK ${EX}/triaxial/triaxial.in NP 1 CHECK check_rigs.py
                 VARS data=${RP}/prism.data spec=${RP}/prism_spec.in sig3=1e7 fluid=${EX}/triaxial/rate.inc p0=5e6
                      perm=1e-19 nsteps=30000 mode=undrained
                 CHECK_ARGS limit ${CASES}/rig_undrained_coupled 0.02 undrained TIMEOUT 300)
set_tests_properties(rig_mode_undrained PROPERTIES FIXTURES_REQUIRED "rig_prism;rig_undrained_coupled")
# sealed and undrained (rate.inc at k = 1e-19: the water cannot move within the run) in
# the servo walls at total sigma3 = p0 = 5 MPa, at rest: walls within 1%, mean pore
# pressure within 2% (the servo counts the water's stiffness, alpha^2/S_s = 15 GPa; without
# it walls and pressure rang at +-50%) - coupling issue, wall convention in the hard regime
poresp_deck_test(NAME rig_sealed_servo DECK ${EX}/triaxial/triaxial.in NP 1 CHECK check_rigs.py
                 VARS data=${RP}/prism.data spec=${RP}/prism_spec.in sig3=5e6 p0=5e6
                      fluid=${EX}/triaxial/rate.inc perm=1e-19 every=1 erate=0 nconf=200 nsteps=1000 nthermo=100
                 CHECK_ARGS sealed 5e6 5e6 TIMEOUT 120)
set_tests_properties(rig_sealed_servo PROPERTIES FIXTURES_REQUIRED rig_prism)
# Time scaling (PHYSICS 7; saturated-rock issue, item 6): the jacketed rig in the middle of its
# drained-undrained transition (nominal Pi = erate L^2 S_s mu/k = 1e-3, bench/brace_martin),
# loaded at erate 2 with k 2.5e-15 and at erate 1 with k 1.25e-15 (the same Pi): q and mean p
# against axial strain agree within 5% of q; the control at erate 1 with k 1e-14 (Pi 8x
# lower) must differ by more.
set(PI_VARS data=${RP}/prism.data spec=${RP}/prism_spec.in sig3=1e7 fluid=${EX}/triaxial/rate.inc p0=5e6)
poresp_deck_test(NAME rig_pi_ref DECK ${EX}/triaxial/triaxial.in NP 1 CHECK check_rigs.py
                 VARS ${PI_VARS} perm=2.5e-15 erate=2 nsteps=30000 CHECK_ARGS triax 1e7 TIMEOUT 300)
set_tests_properties(rig_pi_ref PROPERTIES FIXTURES_REQUIRED rig_prism FIXTURES_SETUP rig_pi_ref)
poresp_deck_test(NAME rig_pi_same DECK ${EX}/triaxial/triaxial.in NP 1 CHECK check_rigs.py
                 VARS ${PI_VARS} perm=1.25e-15 erate=1 nsteps=60000
                 CHECK_ARGS scaling ${CASES}/rig_pi_ref 0.05 TIMEOUT 300)
poresp_deck_test(NAME rig_pi_other DECK ${EX}/triaxial/triaxial.in NP 1 CHECK check_rigs.py
                 VARS ${PI_VARS} perm=1e-14 erate=1 nsteps=60000
                 CHECK_ARGS scaling ${CASES}/rig_pi_ref 0.05 differ TIMEOUT 300)
# Size (Brace & Martin: the critical rate moves with kappa/L^2): the rig prism scaled x10
# (tools/scale_specimen.py: L 50 mm, the same grains), loaded at erate 0.2 with k 2.5e-14, the
# same Pi: the same curves within 5% (measured 1e-8: the discrete equations are similar).
add_test(NAME rig_prism_x10
         COMMAND ${PORESP_PYTHON} ${PROJECT_SOURCE_DIR}/tools/scale_specimen.py ${RP}/prism.data
                 ${CASES}/rig_prism_x10/prism10.data 10)
file(MAKE_DIRECTORY ${CASES}/rig_prism_x10)
set_tests_properties(rig_prism_x10 PROPERTIES FIXTURES_REQUIRED rig_prism FIXTURES_SETUP rig_prism_x10)
poresp_deck_test(NAME rig_pi_size DECK ${EX}/triaxial/triaxial.in NP 1 CHECK check_rigs.py
                 VARS data=${CASES}/rig_prism_x10/prism10.data spec=${CASES}/rig_prism_x10/prism10_spec.in
                      sig3=1e7 fluid=${EX}/triaxial/rate.inc p0=5e6 perm=2.5e-14 erate=0.2 nsteps=30000
                 CHECK_ARGS scaling ${CASES}/rig_pi_ref 0.05 TIMEOUT 300)
set_tests_properties(rig_pi_same rig_pi_other PROPERTIES FIXTURES_REQUIRED "rig_prism;rig_pi_ref")
set_tests_properties(rig_pi_size PROPERTIES FIXTURES_REQUIRED "rig_prism_x10;rig_pi_ref")
# Dilatancy hardening (saturated-rock issue, item 2, the limit of a sealed sample): a rig
# prism with soft bond shear (kratio 50, mu 1.0; it dilates before its peak when dry) at
# sigma3' = 2 MPa (sigma3 7 MPa, p0 5 MPa). Drained (drained.inc, mode drained) and sealed
# (sealed.inc, k 1e-12: undrained as a whole, even inside): the sealed peak above the
# drained by more than 20% (measured 13.9 -> 21.0 MPa, +51%), its mean p at the peak below
# p0 - 1 MPa (measured 0.70 MPa), no grain below p_cav.
set(DIL_VARS data=${RP}/prism.data spec=${RP}/prism_spec.in sig3=7e6 p0=5e6 kratio=50 mu=1.0 emax=0.03)
poresp_deck_test(NAME rig_dilatancy_drained DECK ${EX}/triaxial/triaxial.in NP 1 CHECK check_rigs.py
                 VARS ${DIL_VARS} fluid=${EX}/triaxial/drained.inc mode=drained CHECK_ARGS triax 7e6 TIMEOUT 600)
set_tests_properties(rig_dilatancy_drained PROPERTIES FIXTURES_REQUIRED rig_prism FIXTURES_SETUP rig_dilatancy)
poresp_deck_test(NAME rig_dilatancy_sealed DECK ${EX}/triaxial/triaxial.in NP 1 CHECK check_rigs.py
                 VARS ${DIL_VARS} fluid=${EX}/triaxial/sealed.inc
                 CHECK_ARGS dilatancy 5e6 -9.8e4 ${CASES}/rig_dilatancy_drained 0.2 TIMEOUT 900)
set_tests_properties(rig_dilatancy_sealed PROPERTIES FIXTURES_REQUIRED "rig_prism;rig_dilatancy")
# Compaction weakening (item 3): the default rig prism, which compacts up to its peak, sealed
# at sigma3 10 MPa, p0 5 MPa: the peak below the drained one (rig_mode_drained) by more than
# 20% (measured 37.9 -> 25.8 MPa, -32%), the mean p at the peak above p0 + 1 MPa (9.4 MPa).
poresp_deck_test(NAME rig_compaction_sealed DECK ${EX}/triaxial/triaxial.in NP 1 CHECK check_rigs.py
                 VARS data=${RP}/prism.data spec=${RP}/prism_spec.in sig3=1e7 p0=5e6 fluid=${EX}/triaxial/sealed.inc
                 CHECK_ARGS compaction 5e6 ${CASES}/rig_mode_drained 0.2 TIMEOUT 600)
set_tests_properties(rig_compaction_sealed PROPERTIES FIXTURES_REQUIRED "rig_prism;rig_mode_drained")
# Strength against strain rate, drained to the cavitation cap (saturated-rock issue, items
# 2 and 4; examples/triaxial/rate_series.py): the jacketed rig, drained ends, kratio 50,
# sigma3 3 MPa, p0 1 MPa, force adjoint, rates by time scaling (k 1e-13 and 1e-15 at erate
# 2: nominal Pi 6e-4 and 5e-2). Asserted: the slow run within 5% of the dry rig at
# sigma3 - p0 (measured +1.8%), the fast one above it by more than 10% and, its mean p at
# the peak at p_cav, within 10% of the dry rig at sigma3 - p_cav (measured 15.97 against
# 16.02 MPa). The full series: doc/validation_porepressure.md.
add_test(NAME rig_rate_series
         COMMAND ${CMAKE_COMMAND} -E env LIGGGHTS=$<TARGET_FILE:liggghts-poresp>
                 ${PORESP_PYTHON} ${EX}/triaxial/rate_series.py --out ${CASES}/rig_rate_series --spec ${RP}
                 --perms 1e-13,1e-15 --jobs 2 --check --cap-reached)
set_tests_properties(rig_rate_series PROPERTIES FIXTURES_REQUIRED rig_prism TIMEOUT 1800 PROCESSORS 2)
# the envelope on the UCS prism: triaxial at the same three confinements (sigma3 held within
# 2%), then the Mohr-Coulomb fit of the peaks: phi in [20, 50] deg and a relative rms residual
# <= 3% (a bonded-particle envelope is slightly concave; a confinement that is not applied
# gives a flat or scattered envelope). On the 5 mm rig prism (rig_triax_* above) the three
# peaks fit with a residual of 0.0332 (c 7.1 MPa, phi 31.0 deg): the peak of a prism five
# grains across scatters more than that between confinements.
foreach(s3 2e6 5e6 1e7)
  poresp_deck_test(NAME rig_triax_ucsprism_${s3} DECK ${EX}/triaxial/triaxial.in NP 1 CHECK check_rigs.py
                   VARS data=${UP}/prism.data spec=${UP}/prism_spec.in sig3=${s3}
                   CHECK_ARGS triax ${s3} TIMEOUT 300)
  set_tests_properties(rig_triax_ucsprism_${s3} PROPERTIES FIXTURES_REQUIRED ucs_prism
                       FIXTURES_SETUP rig_triax_ucsprism)
endforeach()
add_test(NAME rig_envelope
         COMMAND ${PORESP_PYTHON} ${EX}/triaxial/envelope.py
                 --triax ${CASES}/rig_triax_ucsprism_2e6 ${CASES}/rig_triax_ucsprism_5e6
                         ${CASES}/rig_triax_ucsprism_1e7
                 --png ${CASES}/rig_envelope.png --out ${CASES}/rig_envelope.txt
                 --check-phi 20 50 --check-resid 0.03)
set_tests_properties(rig_envelope PROPERTIES FIXTURES_REQUIRED "ucs_prism;rig_triax_ucsprism"
                     DEPENDS "rig_triax_ucsprism_2e6;rig_triax_ucsprism_5e6;rig_triax_ucsprism_1e7")
# one step of tools/calibrate_bonds.py: misses named, and the parameters written are those run
add_test(NAME calibrate_step
         COMMAND ${CMAKE_COMMAND} -E env LIGGGHTS=$<TARGET_FILE:liggghts-poresp>
                 ${PORESP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_calibrate.py ${CASES}/calibrate_step
                 ${RP}/prism.data ${RD}/disc.data)
set_tests_properties(calibrate_step PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED "rig_prism;rig_disc")

# 2D (dimension 2, discs of thickness t2d): a random square 16 x 16 mm (~400 discs), its
# interior porosity that of a dense random disc packing (0.12-0.22; hexagonal order would give
# 0.09, a loose one 0.25+), and a quasi-static E along x at rest with no break
add_test(NAME specimen_make_2d
         COMMAND ${CMAKE_COMMAND} -E env LIGGGHTS=$<TARGET_FILE:liggghts-poresp>
                 ${PORESP_PYTHON} ${MAKE_SPECIMEN} ${CASES}/specimen_make_2d/sq.data
                 --packing random --dim 2 --shape prism --width 0.016 --height 0.016 --rmax 0.0005 --seed 5)
set_tests_properties(specimen_make_2d PROPERTIES TIMEOUT 300 FIXTURES_SETUP spec_2d)
set(SQ ${CASES}/specimen_make_2d)
poresp_deck_test(NAME specimen_E_2d DECK ${SPEC_DIR}/elastic.in NP 1 CHECK check_elastic.py
                 VARS data=${SQ}/sq.data spec=${SQ}/sq_spec.in axis=1 tstage=2.5e-4
                 CHECK_ARGS one 2d TIMEOUT 300)
set_tests_properties(specimen_E_2d PROPERTIES FIXTURES_REQUIRED spec_2d)
add_test(NAME specimen_porosity_2d
         COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR}/unittest
                 ${PORESP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_elastic.py porosity
                 --spec ${SQ}/sq_spec.in --porosity 0.12 0.22)
set_tests_properties(specimen_porosity_2d PROPERTIES FIXTURES_REQUIRED spec_2d)

# ---------------- calibrated potentials (potentials/*.bondgran) on the rig prism
# potentials_files: every file has its sources, targets, reached values and the misses named
# (static, no simulation); the README states the reached strengths
add_test(NAME potentials_files
         COMMAND ${PORESP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_potentials.py ${PROJECT_SOURCE_DIR}/potentials)
# For each rock: the quasi-static E, nu of the UCS prism (7 x 7 x 14 mm, ~1350 grains) with the
# potential, then the UCS rig at the default strain rate: the peak within a stated tolerance of
# the UCS the calibration reached on the 2043-grain standard prism (the smaller prism's peak
# differs by size and by the peak's scatter), the post-peak drop, I < 1e-4, and E50 within 10%
# of the quasi-static E of the same prism (quasi-static loading). On the 5 mm rig prism the
# granite's first bonds broke at 59% of its peak and an edge under the top platen spalled
# inside the E50 window (E50 -17% with the gauges that exclude the spalled grains, -97% with
# those that did not). Figures: doc/validation_bond_gran.md.
set(POT ${PROJECT_SOURCE_DIR}/potentials)
foreach(rock granite berea)
  if(rock STREQUAL granite)
    set(potfile ${POT}/lac_du_bonnet_granite.bondgran)
    set(ucs_tol 0.20)
    set(ucs_timeout 900)  # time step 8.6e-9 s: 376 s on a core at load average 8
  else()
    set(potfile ${POT}/berea_sandstone.bondgran)
    set(ucs_tol 0.20)
    set(ucs_timeout 600)
  endif()
  poresp_deck_test(NAME rig_elastic_${rock} DECK ${SPEC_DIR}/elastic.in NP 1 CHECK check_elastic.py
                   VARS data=${UP}/prism.data spec=${UP}/prism_spec.in axis=3 potential=${potfile}
                   s1=1e6 s2=3e6 CHECK_ARGS one ${rock} TIMEOUT 300)
  set_tests_properties(rig_elastic_${rock} PROPERTIES FIXTURES_REQUIRED ucs_prism
                       FIXTURES_SETUP rig_qs_${rock})
  poresp_deck_test(NAME rig_ucs_${rock} DECK ${EX}/ucs/ucs.in NP 1 CHECK check_rigs.py
                   VARS data=${UP}/prism.data spec=${UP}/prism_spec.in potential=${potfile}
                   CHECK_ARGS calibrated ${potfile} ${ucs_tol} ${CASES}/rig_elastic_${rock} 0.10
                   TIMEOUT ${ucs_timeout})
  set_tests_properties(rig_ucs_${rock} PROPERTIES FIXTURES_REQUIRED "ucs_prism;rig_qs_${rock}")
endforeach()
# isotropy of the calibrated granite (kratio 7.8, the softest shear springs of the two rocks) on
# the 8 mm random cube: E along x, y, z within 10% of each other. Measured 7.4% (64.4, 59.8,
# 64.2 GPa) against 4.15% for the deck defaults (kratio 2.5) on the same cube: soft shear springs
# make E follow the contact fabric more, and this cube's y fabric is the softer at both. An fcc
# lattice, the anisotropy this guards against, differs by far more between directions.
foreach(ax 1 2 3)
  poresp_deck_test(NAME specimen_E_granite_axis${ax} DECK ${SPEC_DIR}/elastic.in NP 1
                   CHECK check_elastic.py
                   VARS data=${CUBE}/cube.data spec=${CUBE}/cube_spec.in axis=${ax}
                        potential=${POT}/lac_du_bonnet_granite.bondgran
                   CHECK_ARGS one granite_axis${ax} TIMEOUT 300)
  set_tests_properties(specimen_E_granite_axis${ax} PROPERTIES FIXTURES_REQUIRED spec_cube
                       FIXTURES_SETUP spec_cube_Eg)
endforeach()
add_test(NAME specimen_isotropy_granite
         COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR}/unittest
                 ${PORESP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_elastic.py iso 0.10
                 ${CASES}/specimen_E_granite_axis1 ${CASES}/specimen_E_granite_axis2
                 ${CASES}/specimen_E_granite_axis3)
set_tests_properties(specimen_isotropy_granite PROPERTIES FIXTURES_REQUIRED "spec_cube;spec_cube_Eg"
                     DEPENDS "specimen_E_granite_axis1;specimen_E_granite_axis2;specimen_E_granite_axis3")
