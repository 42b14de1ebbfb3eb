cmake_minimum_required(VERSION 3.20)
project(sdgfrac VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SDGFRAC_WITH_MPI "Open MPI dispatch for campaigns" ON)
option(SDGFRAC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SDGFRAC_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SDGFRAC_WERROR "Treat warnings as errors (CI turns it on: scripts/test.sh)" OFF)

# Sanitizers for the input, store and mesh layers and their tests
# (scripts/ci_checks.sh: address,undefined). The SDG and fracture numerics
# are built without them: instrumenting their templates costs most of the
# build time and they are not what the sanitizer subset exercises.
set(SDGFRAC_SANITIZE "" CACHE STRING "Sanitizers for -fsanitize= (e.g. address,undefined); empty: none")
if(SDGFRAC_SANITIZE)
  add_link_options(-fsanitize=${SDGFRAC_SANITIZE})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SdgfracDependencies)
include(SdgfracVersion)
include(SdgfracLibrary)
include(SdgfracArch)

# Every library of the project sees include/ and the generated version header.
add_library(sdgfrac_options INTERFACE)
target_include_directories(sdgfrac_options INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/generated)
# Warnings (docs/design.md, "Build habits"): -Wshadow, and of -Wconversion
# only -Wfloat-conversion (a floating value silently truncated or narrowed);
# the integer sign and width parts of -Wconversion flag every size_t/int
# index into Eigen and std::vector, thousands of lines of casts for no bug.
target_compile_options(sdgfrac_options INTERFACE -Wall -Wextra -Wno-unused-parameter -Wshadow -Wfloat-conversion)
if(SDGFRAC_WERROR)
  # Errors: every warning of the front end (the flags above). Warnings only:
  # the optimiser's flow-dependent ones, where GCC 12 at -O3 reports false
  # positives in code we do not own: -Warray-bounds on Eigen's 256-bit loads
  # of 2-vectors in the tent kernel, -Wrestrict in std::string (GCC bug
  # 105329), and their kin.
  target_compile_options(sdgfrac_options INTERFACE -Werror -Wno-error=array-bounds -Wno-error=restrict
                         -Wno-error=stringop-overflow -Wno-error=stringop-overread -Wno-error=maybe-uninitialized
                         -Wno-error=dangling-pointer -Wno-error=free-nonheap-object -Wno-error=use-after-free)
endif()
target_compile_features(sdgfrac_options INTERFACE cxx_std_20)
sdgfrac_arch_flags(sdgfrac_options)  # -march=${SDGFRAC_ARCH} (cmake/SdgfracArch.cmake)

add_subdirectory(engine)
add_subdirectory(driver)
add_subdirectory(analysis)
add_subdirectory(tools)

if(SDGFRAC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SDGFRAC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(examples)

if(SDGFRAC_SANITIZE)
  foreach(_t sdgfrac_common sdgfrac_mesh sdgfrac_engine sdgfrac_driver sdgfrac_analysis sdgfrac
             spec_fuzz test_common test_mesh test_driver)
    if(TARGET ${_t})
      target_compile_options(${_t} PRIVATE -fsanitize=${SDGFRAC_SANITIZE} -fno-omit-frame-pointer
                             -fno-sanitize-recover=all)
    endif()
  endforeach()
endif()
