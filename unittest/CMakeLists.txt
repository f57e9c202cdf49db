# PORE_SP tests. Two kinds:
#  - C++ unit tests (GoogleTest) of the host-independent physics headers;
#  - deck tests: a LIGGGHTS input run by liggghts-poresp (or, in lammps/, a LAMMPS
#    input run by lmp-poresp) on N MPI ranks, then a checker script that asserts
#    against the exact answer (PHYSICS.md section 6).
# Each style keeps its tests in its own sub-folder with its own CMakeLists.txt.

find_package(GTest REQUIRED)
find_program(PORESP_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(MPIEXEC_BIN NAMES mpirun mpiexec)
set(PORESP_RUN_CASE ${CMAKE_CURRENT_SOURCE_DIR}/run_case.py)

# poresp_unit_test(name src...) : GoogleTest executable on the physics headers
function(poresp_unit_test name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src/PORE_SP)
  target_link_libraries(${name} PRIVATE GTest::GTest GTest::Main)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

# poresp_deck_test(NAME name DECK deck.in NP n CHECK check.py [VARS k=v ...] [TIMEOUT s]
#                  [FILES extra files copied next to the deck] [EXE target])
# Runs the deck in a fresh folder build/unittest/cases/<name> and then the checker
# there with that folder as its working directory. EXE: the host executable's target
# (default liggghts-poresp; the LAMMPS tests give lmp-poresp).
function(poresp_deck_test)
  cmake_parse_arguments(T "" "NAME;DECK;NP;CHECK;TIMEOUT;EXE" "VARS;FILES;CHECK_ARGS" ${ARGN})
  if(NOT T_EXE)
    set(T_EXE liggghts-poresp)
  endif()
  if(NOT T_NP)
    set(T_NP 1)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  if(PORESP_SANITIZE)
    # ASan + UBSan run the decks ~3x slower, more on a loaded machine
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * 5")
  endif()
  if(IS_ABSOLUTE ${T_DECK})
    set(deck ${T_DECK})
  else()
    set(deck ${CMAKE_CURRENT_SOURCE_DIR}/${T_DECK})
  endif()
  set(args --exe $<TARGET_FILE:${T_EXE}> --mpirun ${MPIEXEC_BIN} --np ${T_NP}
           --deck ${deck}
           --workdir ${CMAKE_BINARY_DIR}/unittest/cases/${T_NAME})
  foreach(v ${T_VARS})
    list(APPEND args --var ${v})
  endforeach()
  foreach(f ${T_FILES})
    if(IS_ABSOLUTE ${f})
      list(APPEND args --file ${f})
    else()
      list(APPEND args --file ${CMAKE_CURRENT_SOURCE_DIR}/${f})
    endif()
  endforeach()
  if(T_CHECK)
    if(IS_ABSOLUTE ${T_CHECK})
      list(APPEND args --check ${T_CHECK})
    else()
      list(APPEND args --check ${CMAKE_CURRENT_SOURCE_DIR}/${T_CHECK})
    endif()
  endif()
  foreach(a ${T_CHECK_ARGS})
    list(APPEND args --check-arg=${a})
  endforeach()
  add_test(NAME ${T_NAME} COMMAND ${PORESP_PYTHON} ${PORESP_RUN_CASE} ${args})
  set_tests_properties(${T_NAME} PROPERTIES TIMEOUT ${T_TIMEOUT})
  if(T_NP GREATER 1)
    # Open MPI busy-waits by default: an oversubscribed multi-rank case beside another test
    # on a 2-core machine crawled (servowall_stress_np3: 3 s alone, 180 s timeout in the
    # suite). Yield when idle, and book two cores so that ctest -j2 runs it alone.
    set_tests_properties(${T_NAME} PROPERTIES PROCESSORS 2 ENVIRONMENT OMPI_MCA_mpi_yield_when_idle=1)
  endif()
endfunction()

file(GLOB subdirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${subdirs})
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
