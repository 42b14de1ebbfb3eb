# Version and git revision in generated/sdgfrac/version.hpp: written now and
# refreshed at every build by the sdgfrac_version target
# (SdgfracWriteVersion.cmake), which the targets including it depend on.
set(SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(BINARY_DIR ${CMAKE_CURRENT_BINARY_DIR})
include(SdgfracWriteVersion)
add_custom_target(sdgfrac_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}
          -DPROJECT_VERSION=${PROJECT_VERSION} -DSDGFRAC_PYTHON=${SDGFRAC_PYTHON}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/SdgfracWriteVersion.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/sdgfrac/version.hpp
  COMMENT "sdgfrac: git revision"
  VERBATIM)
