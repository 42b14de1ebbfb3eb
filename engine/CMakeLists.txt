# The engine: layers depend downwards only (realisation -> fracture, sdg -> mesh -> common).
# Each layer is one library made of the .cpp files of its folder.
function(sdgfrac_layer name dir)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  add_library(${name} STATIC ${_src})
  target_link_libraries(${name} PUBLIC sdgfrac_options ${ARGN})
endfunction()

sdgfrac_layer(sdgfrac_common common Eigen3::Eigen sdgfrac_hdf5 Threads::Threads)
sdgfrac_layer(sdgfrac_mesh mesh sdgfrac_common CGAL::CGAL)
sdgfrac_layer(sdgfrac_sdg sdg sdgfrac_mesh)
sdgfrac_layer(sdgfrac_fracture fracture sdgfrac_sdg GSL::gsl)
sdgfrac_layer(sdgfrac_engine realisation sdgfrac_fracture)
