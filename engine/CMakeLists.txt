# The engine: layers depend downwards only (engine -> fracture -> sdg -> mesh -> io, common;
# engine -> statics -> mesh: the static elasticity solve of the quasi-static start).
# Each layer is one library made of the .cpp files of its folder (io's go with common);
# scripts/check_layering.sh checks the includes against the order in docs/design.md, "Layers".
set(_e ${CMAKE_CURRENT_SOURCE_DIR})
sdgfrac_glob_library(sdgfrac_common SOURCES_FROM ${_e}/common ${_e}/io LINKS Eigen3::Eigen sdgfrac_hdf5 Threads::Threads)
sdgfrac_glob_library(sdgfrac_mesh SOURCES_FROM ${_e}/mesh LINKS sdgfrac_common CGAL::CGAL)
sdgfrac_glob_library(sdgfrac_sdg SOURCES_FROM ${_e}/sdg LINKS sdgfrac_mesh)
sdgfrac_glob_library(sdgfrac_fracture SOURCES_FROM ${_e}/fracture LINKS sdgfrac_sdg GSL::gsl)
sdgfrac_glob_library(sdgfrac_statics SOURCES_FROM ${_e}/statics LINKS sdgfrac_mesh)
sdgfrac_glob_library(sdgfrac_engine SOURCES_FROM ${_e}/engine LINKS sdgfrac_fracture sdgfrac_statics)
