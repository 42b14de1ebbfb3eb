# Programs that show the engine's public API at work, built and run by the
# test suite (the way MFEM's examples are).
add_executable(one_realisation one_realisation.cpp)
target_link_libraries(one_realisation PRIVATE sdgfrac_driver)
set_target_properties(one_realisation PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

if(SDGFRAC_BUILD_TESTS)
  # A small problem (coarse mesh, 150 us): seconds. Exit 0 only when the
  # written-out realisation gives run_realisation's metrics bit for bit.
  set(_small --set mesh.h_min=25mm --set mesh.h_max=0.2m --set loading.ramp_time=50us
             --set numerics.end_time=150us)
  add_test(NAME example.one_realisation COMMAND one_realisation ${_small})
  add_test(NAME example.one_realisation_pc_traction_threads COMMAND one_realisation ${_small}
           --set damage.predictor_corrector=true --set numerics.outer_boundary=traction --set numerics.threads=2)
  set_tests_properties(example.one_realisation example.one_realisation_pc_traction_threads PROPERTIES TIMEOUT 300)
endif()
