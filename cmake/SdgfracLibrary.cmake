# sdgfrac_glob_library(<name> SOURCES_FROM <dir>... LINKS <targets>...)
# A static library made of the .cpp files of the given folders. A layer whose
# folder is still empty gets a generated empty translation unit, so the build
# graph stays the same while layers are being written.
function(sdgfrac_glob_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES_FROM;LINKS" ${ARGN})
  set(_src "")
  foreach(dir ${ARG_SOURCES_FROM})
    file(GLOB _found CONFIGURE_DEPENDS ${dir}/*.cpp)
    list(APPEND _src ${_found})
  endforeach()
  if(NOT _src)
    set(_empty ${CMAKE_CURRENT_BINARY_DIR}/${name}_empty.cpp)
    file(WRITE ${_empty} "// ${name}: no sources yet\n")
    set(_src ${_empty})
  endif()
  add_library(${name} STATIC ${_src})
  target_link_libraries(${name} PUBLIC sdgfrac_options ${ARG_LINKS})
endfunction()
