# Unit tests of the pure kernels in src/kernel/ (header-only, no LAMMPS): one executable per
# concept, each test registered with ctest as kernel.<Suite>.<Test>.
set(MPS_KERNEL_TESTS weight elastic operators tensor pairwise hyperelastic material_file
    hardening hardening_ptw j2 symmetric_eigen stable_step contact pairwise_plasticity family_loops
    cell_search conduction exact_sum partner_order sub_models fusion viscous_boundary transition)

foreach(name IN LISTS MPS_KERNEL_TESTS)
  add_executable(test_${name} test_${name}.cpp lattice.h)
  target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_${name} PRIVATE mps_kernel mps_warnings GTest::gtest_main)
  target_compile_definitions(test_${name} PRIVATE
    MPS_POTENTIALS_DIR="${PROJECT_SOURCE_DIR}/potentials")
  gtest_discover_tests(test_${name} TEST_PREFIX "kernel." DISCOVERY_TIMEOUT 60)
endforeach()
