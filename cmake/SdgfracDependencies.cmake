# Third-party dependencies, all from Debian packages (scripts/setup.sh installs them).
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(SQLite3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

if(SDGFRAC_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

if(SDGFRAC_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(SDGFRAC_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# HDF5 as one imported target (Debian's serial HDF5, C API).
if(NOT TARGET sdgfrac_hdf5)
  add_library(sdgfrac_hdf5 INTERFACE)
  target_include_directories(sdgfrac_hdf5 INTERFACE ${HDF5_INCLUDE_DIRS})
  target_link_libraries(sdgfrac_hdf5 INTERFACE ${HDF5_C_LIBRARIES})
  target_compile_definitions(sdgfrac_hdf5 INTERFACE ${HDF5_DEFINITIONS})
endif()

# Python interpreter with numpy / matplotlib / h5py (Debian's python3, not a
# pyenv shim that lacks them).
set(SDGFRAC_PYTHON "" CACHE FILEPATH "Python 3 with numpy, matplotlib and h5py")
if(NOT SDGFRAC_PYTHON)
  foreach(candidate /usr/bin/python3 python3)
    find_program(_py NAMES ${candidate} NO_CACHE)
    if(_py)
      execute_process(COMMAND ${_py} -c "import numpy, matplotlib, h5py"
                      RESULT_VARIABLE _ok OUTPUT_QUIET ERROR_QUIET)
      if(_ok EQUAL 0)
        set(SDGFRAC_PYTHON ${_py} CACHE FILEPATH "Python 3 with numpy, matplotlib and h5py" FORCE)
        break()
      endif()
    endif()
    unset(_py)
  endforeach()
endif()
message(STATUS "sdgfrac: analysis python = ${SDGFRAC_PYTHON}")
