# fix sp/porepressure tests
poresp_unit_test(sp_kernel test_kernel.cpp)
poresp_unit_test(sp_operators test_operators.cpp)
