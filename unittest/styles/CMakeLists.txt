# Style registration as LIGGGHTS' Make.sh does it in a source tree (issue 14): fix styles
# only from fix_*.h, pair styles only from pair_*.h; every style the package uses is registered.
find_program(PORESP_HOST_LIGGGHTS NAMES liggghts)
add_test(NAME styles_registered
         COMMAND ${PORESP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_styles.py ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR} ${PORESP_HOST_LIGGGHTS})
set_tests_properties(styles_registered PROPERTIES TIMEOUT 60)

# -ffast-math breaks the package's inf/NaN "not set" values; sp_ieee.h refuses it (issue 14:
# LIGGGHTS' own CMake build compiles with -ffast-math).
add_test(NAME fast_math_refused
         COMMAND ${PORESP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_fast_math.py ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CXX_COMPILER})
set_tests_properties(fast_math_refused PROPERTIES TIMEOUT 60)
