# fix sp/porepressure tests
poresp_unit_test(sp_kernel test_kernel.cpp)
poresp_unit_test(sp_operators test_operators.cpp)

set(CASES ${CMAKE_BINARY_DIR}/unittest/cases)

# PHYSICS 6.3, 1D diffusion through a fixed pack, on 1, 2 and 4 ranks; the fields
# of 2 and 4 ranks must equal the serial field to 1e-10 relative.
foreach(np 1 2 4)
  poresp_deck_test(NAME pp_diffusion_np${np} DECK diffusion.in NP ${np}
                   FILES pack_lattice.inc CHECK check_diffusion.py)
  set_tests_properties(pp_diffusion_np${np} PROPERTIES FIXTURES_SETUP diffusion_np${np})
endforeach()
foreach(np 2 4)
  add_test(NAME pp_diffusion_mpi_np${np}
           COMMAND ${PORESP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_fields.py
                   ${CASES}/pp_diffusion_np1 dump.400.txt 1e-10 f_pp[1] f_pp[2] f_pp[3]
           WORKING_DIRECTORY ${CASES}/pp_diffusion_np${np})
  set_tests_properties(pp_diffusion_mpi_np${np} PROPERTIES
                       FIXTURES_REQUIRED "diffusion_np1;diffusion_np${np}"
                       ENVIRONMENT PYTHONPATH=${PROJECT_SOURCE_DIR}/unittest)
endforeach()

# Confined pack (six sp/wall/servo walls): prepared once, then drained reference runs
# and coupled runs that read its restart file.
poresp_deck_test(NAME pp_box_prep DECK box_prep.in FILES box_setup.inc)
set_tests_properties(pp_box_prep PROPERTIES FIXTURES_SETUP box_pack)
foreach(c iso unload)
  if(c STREQUAL "unload")
    set(v unload=1)
  else()
    set(v unload=0)
  endif()
  poresp_deck_test(NAME pp_box_drained_${c} DECK box_drained.in VARS ${v}
                   FILES box_setup.inc box_walls.inc ${CASES}/pp_box_prep/box.restart)
  set_tests_properties(pp_box_drained_${c} PROPERTIES FIXTURES_REQUIRED box_pack
                       FIXTURES_SETUP box_${c})
endforeach()
# PHYSICS 6.2: swelling
poresp_deck_test(NAME pp_swelling DECK box_swelling.in
                 FILES box_setup.inc box_walls.inc box_strain.py ${CASES}/pp_box_prep/box.restart
                 CHECK check_box.py CHECK_ARGS swelling ${CASES}/pp_box_drained_unload)
set_tests_properties(pp_swelling PROPERTIES FIXTURES_REQUIRED "box_pack;box_unload")

# Oedometer (periodic sides): PHYSICS 6.5 Terzaghi, with M from the drained run.
poresp_deck_test(NAME pp_oedo_prep DECK oedo_prep.in FILES box_setup.inc)
set_tests_properties(pp_oedo_prep PROPERTIES FIXTURES_SETUP oedo_pack)
poresp_deck_test(NAME pp_oedo_drained DECK oedo_load.in VARS coupled=0 nrun=10000
                 FILES box_setup.inc ${CASES}/pp_oedo_prep/oedo.restart)
set_tests_properties(pp_oedo_drained PROPERTIES FIXTURES_REQUIRED oedo_pack FIXTURES_SETUP oedo_M)
poresp_deck_test(NAME pp_terzaghi DECK oedo_load.in VARS coupled=1 nrun=32000
                 FILES box_setup.inc ${CASES}/pp_oedo_prep/oedo.restart
                 CHECK check_terzaghi.py CHECK_ARGS ${CASES}/pp_oedo_drained)
set_tests_properties(pp_terzaghi PROPERTIES FIXTURES_REQUIRED "oedo_pack;oedo_M")

# Restart in the middle of the diffusion run, on 1 and 2 ranks
foreach(np 1 2)
  poresp_deck_test(NAME pp_restart_np${np} DECK diffusion_restart.in NP ${np}
                   FILES pack_lattice.inc CHECK check_restart.py)
endforeach()
