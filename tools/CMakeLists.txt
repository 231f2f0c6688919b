# The project's test tools; plain C++17, no LAMMPS dependency. Tests and deck checks call them
# as $<TARGET_FILE:mps_dump_compare> and $<TARGET_FILE:mps_period>; mps_coating reads a coating
# dump's deposition efficiency, thickness, roughness, porosity and flattening (plot its --series
# with tools/coating_plot.gp).

add_executable(mps_dump_compare dump_compare.cpp)
target_link_libraries(mps_dump_compare PRIVATE mps_warnings)

find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(FFTW3 QUIET IMPORTED_TARGET fftw3)
endif()
if(TARGET PkgConfig::FFTW3)
  set(_mps_fftw3 PkgConfig::FFTW3)
else()
  find_path(FFTW3_INCLUDE_DIR fftw3.h)
  find_library(FFTW3_LIBRARY fftw3)
  if(NOT FFTW3_INCLUDE_DIR OR NOT FFTW3_LIBRARY)
    message(FATAL_ERROR "FFTW3 not found (needed by tools/mps_period): install libfftw3-dev or "
                        "set FFTW3_INCLUDE_DIR and FFTW3_LIBRARY")
  endif()
  add_library(mps_fftw3 INTERFACE)
  target_include_directories(mps_fftw3 INTERFACE ${FFTW3_INCLUDE_DIR})
  target_link_libraries(mps_fftw3 INTERFACE ${FFTW3_LIBRARY})
  set(_mps_fftw3 mps_fftw3)
endif()

add_executable(mps_period period.cpp)
target_link_libraries(mps_period PRIVATE mps_warnings ${_mps_fftw3})

add_executable(mps_coating coating.cpp)
target_link_libraries(mps_coating PRIVATE mps_warnings)
