# The engine: layers depend downwards only (realisation -> fracture -> sdg -> mesh -> common;
# realisation -> statics -> mesh: the static elasticity solve of the quasi-static start).
# Each layer is one library made of the .cpp files of its folder.
set(_e ${CMAKE_CURRENT_SOURCE_DIR})
sdgfrac_glob_library(sdgfrac_common SOURCES_FROM ${_e}/common LINKS Eigen3::Eigen sdgfrac_hdf5 Threads::Threads)
sdgfrac_glob_library(sdgfrac_mesh SOURCES_FROM ${_e}/mesh LINKS sdgfrac_common CGAL::CGAL)
sdgfrac_glob_library(sdgfrac_sdg SOURCES_FROM ${_e}/sdg LINKS sdgfrac_mesh)
sdgfrac_glob_library(sdgfrac_fracture SOURCES_FROM ${_e}/fracture LINKS sdgfrac_sdg GSL::gsl)
sdgfrac_glob_library(sdgfrac_statics SOURCES_FROM ${_e}/statics LINKS sdgfrac_mesh)
sdgfrac_glob_library(sdgfrac_engine SOURCES_FROM ${_e}/realisation LINKS sdgfrac_fracture sdgfrac_statics)
