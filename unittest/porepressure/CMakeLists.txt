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
