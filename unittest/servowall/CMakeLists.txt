# Tests of fix sp/wall/servo (doc/fix_sp_wall_servo.md). Whole set: ~20 s on 2 cores.
poresp_unit_test(servowall_kernels test_sp_wall.cpp)

poresp_deck_test(NAME servowall_sphere_rest DECK sphere_rest.in NP 1
                 CHECK check_sphere_rest.py TIMEOUT 60)

# stress servo: one rank is the reference, the others must reproduce its wall
poresp_deck_test(NAME servowall_stress_np1 DECK stress_box.in NP 1
                 CHECK check_stress.py TIMEOUT 120)
set_tests_properties(servowall_stress_np1 PROPERTIES FIXTURES_SETUP servowall_stress_ref)
foreach(np 2 3)
  poresp_deck_test(NAME servowall_stress_np${np} DECK stress_box.in NP ${np}
                   CHECK check_stress.py
                   CHECK_ARGS --compare ${CMAKE_BINARY_DIR}/unittest/cases/servowall_stress_np1
                   TIMEOUT 180)
  set_tests_properties(servowall_stress_np${np} PROPERTIES FIXTURES_REQUIRED servowall_stress_ref)
endforeach()

# the same with the fixed-gain law (0.5 m/s per unit relative force error)
poresp_deck_test(NAME servowall_stress_gain DECK stress_box.in NP 1 VARS gain=0.5
                 CHECK check_stress.py TIMEOUT 120)

# velocity wall, then its continuation from the restart file
poresp_deck_test(NAME servowall_velocity DECK velocity_wall.in NP 1
                 CHECK check_velocity.py CHECK_ARGS first TIMEOUT 60)
set_tests_properties(servowall_velocity PROPERTIES FIXTURES_SETUP servowall_velocity_restart)
poresp_deck_test(NAME servowall_velocity_restart DECK velocity_restart.in NP 2
                 VARS restart=${CMAKE_BINARY_DIR}/unittest/cases/servowall_velocity/velwall.restart
                 CHECK check_velocity.py CHECK_ARGS restart TIMEOUT 60)
set_tests_properties(servowall_velocity_restart PROPERTIES FIXTURES_REQUIRED servowall_velocity_restart)

# bad input: each deck must stop with an ERROR containing the text after --expect-error
function(servowall_error name args expected)
  poresp_deck_test(NAME servowall_error_${name} DECK bad_input.in NP 1
                   VARS "args=${args}" ${ARGN}
                   CHECK check_error.py CHECK_ARGS --expect-error "${expected}" TIMEOUT 60)
endfunction()
servowall_error(unknown_keyword "face zhi position 0.01 bogus 1" "unknown keyword 'bogus'")
servowall_error(missing_value "face zhi position 0.01 stress" "keyword 'stress' needs a value")
servowall_error(unknown_face "face top position 0.01" "face 'top' unknown")
servowall_error(no_position "face zhi" "keyword 'position' is required")
servowall_error(bad_number "face zhi position abc" "keyword 'position' expects a number, got 'abc'")
servowall_error(stress_and_velocity "face zhi position 0.01 stress 1e4 velocity 0.1"
                "give either 'stress' or 'velocity'")
servowall_error(bad_E "face zhi position 0.01 E -1" "E = -1 must be > 0")
servowall_error(bad_nu "face zhi position 0.01 nu 0.7" "nu = 0.7 must lie in")
servowall_error(bad_area "face zhi position 0.01 stress 1e4 area 0" "area = 0 must be > 0")
servowall_error(bad_gain "face zhi position 0.01 stress 1e4 gain 0" "gain = 0 must be > 0")
servowall_error(bad_vmax "face zhi position 0.01 stress 1e4 vmax -2" "vmax = -2 must be > 0")
servowall_error(bad_integral "face zhi position 0.01 stress 1e4 integral 1" "integral = 1 must lie in")
servowall_error(bad_damping "face zhi position 0.01 damping -0.1" "damping = -0.1 must be >= 0")
servowall_error(periodic_axis "face xlo position 0.0" "face xlo lies on a periodic axis")
servowall_error(unknown_variable "face zhi position 0.01 stress v_nothere"
                "keyword 'stress': variable v_nothere does not exist")
servowall_error(atom_variable "face zhi position 0.01 stress v_va"
                "keyword 'stress': variable v_va is not equal-style")
servowall_error(no_radius "face zhi position 0.01" "requires an atom style with per-particle radius"
                astyle=atomic)
