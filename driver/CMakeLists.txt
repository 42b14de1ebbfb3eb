# The campaign driver: spec parsing, sampling, scheduling (serial / threads /
# MPI), the SQLite + HDF5 store, and the command line.
set(_d ${CMAKE_CURRENT_SOURCE_DIR})
sdgfrac_glob_library(sdgfrac_driver SOURCES_FROM ${_d}/spec ${_d}/campaign ${_d}/store
  LINKS sdgfrac_engine sdgfrac_analysis PkgConfig::TOMLPP SQLite::SQLite3)
if(SDGFRAC_WITH_MPI)
  target_link_libraries(sdgfrac_driver PUBLIC MPI::MPI_CXX)
  target_compile_definitions(sdgfrac_driver PUBLIC SDGFRAC_WITH_MPI=1)
endif()

file(GLOB _cli_src CONFIGURE_DEPENDS ${_d}/cli/*.cpp)
add_executable(sdgfrac ${_cli_src})
target_link_libraries(sdgfrac PRIVATE sdgfrac_driver CLI11::CLI11)
set_target_properties(sdgfrac PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Both include generated/sdgfrac/version.hpp: refresh the git revision first.
add_dependencies(sdgfrac_driver sdgfrac_version)
add_dependencies(sdgfrac sdgfrac_version)
target_compile_definitions(sdgfrac PRIVATE SDGFRAC_ANALYSIS_DIR="${PROJECT_SOURCE_DIR}/analysis")
