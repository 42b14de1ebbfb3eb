# sdgfrac_glob_library(<name> SOURCES_FROM <dir>... LINKS <targets>...)
# A static library made of the .cpp files of the given folders.
# Why a glob rather than source lists: a layer IS its folder (docs/design.md,
# "Layers"; scripts/check_layering.sh checks the folder's includes), so a
# file belongs to a library by where it lives, and a list would only repeat
# the folder. CONFIGURE_DEPENDS re-globs on every build, so an added or
# removed file needs no CMake edit and no manual re-configure. A layer whose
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
