# One GoogleTest executable per area, made of the test_*.cpp files of its
# folder (a glob for the reason given in cmake/SdgfracLibrary.cmake: the
# folder is the unit; helpers are headers).
function(sdgfrac_test_area area)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/test_*.cpp)
  if(NOT _src)
    return()
  endif()
  add_executable(test_${area} ${_src})
  target_link_libraries(test_${area} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(test_${area} PRIVATE
    SDGFRAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SDGFRAC_BINARY_DIR="${PROJECT_BINARY_DIR}"
    SDGFRAC_PYTHON="${SDGFRAC_PYTHON}")
  gtest_discover_tests(test_${area} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

sdgfrac_test_area(common sdgfrac_common)
sdgfrac_test_area(mesh sdgfrac_mesh)
sdgfrac_test_area(sdg sdgfrac_sdg)
sdgfrac_test_area(statics sdgfrac_statics sdgfrac_sdg)
sdgfrac_test_area(fracture sdgfrac_fracture)
sdgfrac_test_area(engine sdgfrac_engine)
sdgfrac_test_area(driver sdgfrac_driver)
sdgfrac_test_area(analysis sdgfrac_analysis)

# Command-line tests run the installed executable (bad input, exit codes, files).
file(GLOB _cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${_cli_tests})
  get_filename_component(_name ${script} NAME_WE)
  add_test(NAME cli.${_name} COMMAND bash ${script} $<TARGET_FILE:sdgfrac> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${_name} PROPERTIES TIMEOUT 900 ENVIRONMENT "SDGFRAC_PYTHON=${SDGFRAC_PYTHON}")
endforeach()

# Source checks: the engine's include graph points downwards (scripts/check_layering.sh).
add_test(NAME lint.layering COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lint/layering.sh ${PROJECT_SOURCE_DIR})
add_test(NAME lint.engine_page COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lint/engine_page.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(lint.layering lint.engine_page PROPERTIES TIMEOUT 120)

# The seeded mutation fuzzer of the spec front end (tests/fuzz/spec_fuzz.cpp):
# a short run in the suite; CI runs it longer (scripts/ci_checks.sh).
add_executable(spec_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/spec_fuzz.cpp)
target_link_libraries(spec_fuzz PRIVATE sdgfrac_driver)
add_test(NAME fuzz.spec_short COMMAND spec_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus --iterations 3000 --seed 7
         --failures ${CMAKE_CURRENT_BINARY_DIR}/fuzz-failures)
set_tests_properties(fuzz.spec_short PROPERTIES TIMEOUT 300)
