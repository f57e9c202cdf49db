cmake_minimum_required(VERSION 3.16)
project(PORE_SP LANGUAGES CXX)

# PORE_SP: pore-pressure coupling and bonded-particle rock for LIGGGHTS 3.8 and LAMMPS.
# Builds `liggghts-poresp`, a drop-in for Debian's `liggghts` executable with the
# PORE_SP styles registered in the style maps before the input deck runs, and, when
# LAMMPS (liblammps-dev) is found, `lmp-poresp`, the same for Debian's `lmp`.

set(CMAKE_CXX_STANDARD 11)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# -O3 (measured: the fix's pair sweeps 25-30% faster than at -O2, bench/porepressure/
# RESULTS.md, notes), without -ffast-math on purpose: NaN checks in the fix must keep their
# meaning and sums their order.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# The 4-wide sweeps' AVX2 instances (sp_vec4.h) are inlined into their twins, never
# called: GCC's note that a 32-byte vector's calling convention depends on -mavx is moot.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-psabi)
endif()

# Sanitizer build of the package, the driver and the unit tests (bash scripts/test.sh
# --sanitize builds it in build-asan): AddressSanitizer, UndefinedBehaviorSanitizer (every
# finding fatal) and libstdc++'s bounds checks. LIGGGHTS itself is Debian's build.
option(PORESP_SANITIZE "Build with ASan + UBSan + _GLIBCXX_ASSERTIONS" OFF)
if(PORESP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
                      -D_GLIBCXX_ASSERTIONS -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(MPI REQUIRED COMPONENTS CXX)

find_path(LIGGGHTS_INCLUDE_DIR lammps.h PATH_SUFFIXES liggghts
          HINTS /usr/include /usr/local/include)
find_library(LIGGGHTS_LIBRARY NAMES liggghts)
if(NOT LIGGGHTS_INCLUDE_DIR OR NOT LIGGGHTS_LIBRARY)
  message(FATAL_ERROR "LIGGGHTS headers/library not found: install libliggghts-dev "
                      "(scripts/install-deps.sh does it)")
endif()

set(PORESP_SRC_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/PORE_SP)
file(GLOB PORESP_SOURCES CONFIGURE_DEPENDS ${PORESP_SRC_DIR}/*.cpp)
file(GLOB PORESP_HEADERS CONFIGURE_DEPENDS ${PORESP_SRC_DIR}/*.h)
# The host-independent core (sp_*.cpp) is compiled once and linked into both hosts.
file(GLOB PORESP_CORE_SOURCES CONFIGURE_DEPENDS ${PORESP_SRC_DIR}/sp_*.cpp)
list(REMOVE_ITEM PORESP_SOURCES ${PORESP_CORE_SOURCES})
add_library(poresp_core OBJECT ${PORESP_CORE_SOURCES})
target_include_directories(poresp_core PUBLIC ${PORESP_SRC_DIR})
# -fno-math-errno: sqrt need not set errno (nothing here reads it), so the kernel loops of
# the pair sweeps vectorise square roots included; the same results (not -ffast-math)
target_compile_options(poresp_core PRIVATE -Wall -Wno-unused-parameter -fno-math-errno)

# Style registration by LIGGGHTS' own Make.sh rule: fix styles only from fix_*.h,
# pair styles only from pair_*.h (a style line in any other file would work here and
# silently not in a source-tree build; unittest/styles checks the same rule).
set(GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${GEN_DIR})
set(STYLE_FIX "")
set(STYLE_PAIR "")
foreach(h ${PORESP_HEADERS})
  file(READ ${h} content)
  get_filename_component(hn ${h} NAME)
  if(hn MATCHES "^fix_.*\\.h$" AND content MATCHES "FixStyle\\(")
    string(APPEND STYLE_FIX "#include \"${hn}\"\n")
  endif()
  if(hn MATCHES "^pair_.*\\.h$" AND content MATCHES "PairStyle\\(")
    string(APPEND STYLE_PAIR "#include \"${hn}\"\n")
  endif()
endforeach()
file(WRITE ${GEN_DIR}/style_fix_poresp.h.tmp "${STYLE_FIX}")
file(WRITE ${GEN_DIR}/style_pair_poresp.h.tmp "${STYLE_PAIR}")
configure_file(${GEN_DIR}/style_fix_poresp.h.tmp ${GEN_DIR}/style_fix_poresp.h COPYONLY)
configure_file(${GEN_DIR}/style_pair_poresp.h.tmp ${GEN_DIR}/style_pair_poresp.h COPYONLY)

add_library(poresp STATIC ${PORESP_SOURCES} $<TARGET_OBJECTS:poresp_core>)
target_include_directories(poresp PUBLIC ${PORESP_SRC_DIR} ${LIGGGHTS_INCLUDE_DIR})
target_link_libraries(poresp PUBLIC ${LIGGGHTS_LIBRARY} MPI::MPI_CXX)
target_compile_options(poresp PRIVATE -Wall -Wno-unused-parameter)

add_executable(liggghts-poresp src/driver/main.cpp)
target_include_directories(liggghts-poresp PRIVATE ${GEN_DIR})
target_link_libraries(liggghts-poresp PRIVATE poresp ${CMAKE_DL_LIBS})
# export the driver's LAMMPS::post_create so that the library's calls reach it
set_target_properties(liggghts-poresp PROPERTIES ENABLE_EXPORTS ON)

# ---- LAMMPS host (optional: without LAMMPS the LIGGGHTS build is the same) ----
# Debian's liblammps-dev (LAMMPS 29 Sep 2021 update 2) installs a CMake package
# (target LAMMPS::lammps: /usr/include/lammps, -DLAMMPS_SMALLBIG). The adapters in
# src/PORE_SP/lammps/ are file = style = class like the LIGGGHTS ones one level up.
option(PORESP_LAMMPS "Build lmp-poresp when LAMMPS (liblammps-dev) is found" ON)
if(PORESP_LAMMPS)
  find_package(LAMMPS CONFIG QUIET)
endif()
if(PORESP_LAMMPS AND TARGET LAMMPS::lammps)
  get_target_property(LAMMPS_INCLUDE_DIRS LAMMPS::lammps INTERFACE_INCLUDE_DIRECTORIES)
  message(STATUS "LAMMPS found (${LAMMPS_INCLUDE_DIRS}): building lmp-poresp")
  set(PORESP_LAMMPS_DIR ${PORESP_SRC_DIR}/lammps)
  file(GLOB PORESP_LAMMPS_SOURCES CONFIGURE_DEPENDS ${PORESP_LAMMPS_DIR}/*.cpp)
  file(GLOB PORESP_LAMMPS_HEADERS CONFIGURE_DEPENDS ${PORESP_LAMMPS_DIR}/*.h)
  set(STYLE_FIX "")
  set(STYLE_PAIR "")
  foreach(h ${PORESP_LAMMPS_HEADERS})
    file(READ ${h} content)
    get_filename_component(hn ${h} NAME)
    if(content MATCHES "FixStyle\\(")
      string(APPEND STYLE_FIX "#include \"${hn}\"\n")
    endif()
    if(content MATCHES "PairStyle\\(")
      string(APPEND STYLE_PAIR "#include \"${hn}\"\n")
    endif()
  endforeach()
  file(WRITE ${GEN_DIR}/style_fix_poresp_lammps.h.tmp "${STYLE_FIX}")
  file(WRITE ${GEN_DIR}/style_pair_poresp_lammps.h.tmp "${STYLE_PAIR}")
  configure_file(${GEN_DIR}/style_fix_poresp_lammps.h.tmp ${GEN_DIR}/style_fix_poresp_lammps.h COPYONLY)
  configure_file(${GEN_DIR}/style_pair_poresp_lammps.h.tmp ${GEN_DIR}/style_pair_poresp_lammps.h COPYONLY)

  add_library(poresp_lammps STATIC ${PORESP_LAMMPS_SOURCES} $<TARGET_OBJECTS:poresp_core>)
  # lammps/ first: its fix_sp_*.h are the LAMMPS classes of the same names
  target_include_directories(poresp_lammps PUBLIC ${PORESP_LAMMPS_DIR} ${PORESP_SRC_DIR})
  # the installed headers include LAMMPS' bundled fmt/format.h without shipping it
  # (compat/fmt/format.h says why the names suffice)
  list(GET LAMMPS_INCLUDE_DIRS 0 LAMMPS_INCLUDE_DIR)
  if(NOT EXISTS ${LAMMPS_INCLUDE_DIR}/fmt/format.h)
    target_include_directories(poresp_lammps PUBLIC ${PORESP_LAMMPS_DIR}/compat)
  endif()
  target_link_libraries(poresp_lammps PUBLIC LAMMPS::lammps MPI::MPI_CXX)
  target_compile_options(poresp_lammps PRIVATE -Wall -Wno-unused-parameter)

  add_executable(lmp-poresp src/driver/lmp_main.cpp)
  target_include_directories(lmp-poresp PRIVATE ${GEN_DIR})
  target_link_libraries(lmp-poresp PRIVATE poresp_lammps ${CMAKE_DL_LIBS})
  # export the driver's LAMMPS::post_create so that the library's calls reach it
  set_target_properties(lmp-poresp PROPERTIES ENABLE_EXPORTS ON)
else()
  message(STATUS "LAMMPS not found or PORESP_LAMMPS=OFF: lmp-poresp not built "
                 "(install liblammps-dev: scripts/install-deps.sh)")
endif()

option(PORESP_TESTS "Build the PORE_SP tests" ON)
if(PORESP_TESTS)
  enable_testing()
  add_subdirectory(unittest)
endif()
