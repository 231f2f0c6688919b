find_package(GTest REQUIRED)
include(GoogleTest)

# Test areas: kernel/ (pure kernels, no LAMMPS), styles/ (LAMMPS in-process through the loaded
# plugin), decks/ (lmp under mpirun against reference dumps), tools/ (the project's own tools),
# plastic/ (plasticity decks), stability/ (stability decks), heat/ (heat conduction decks),
# absorb/ (viscous boundary decks), multires/ (bodies whose spacing changes), fuzz/ (parser
# fuzz target, opt-in).
foreach(area kernel tools styles decks plastic stability heat absorb multires fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
