# Statistics shared by the driver's summaries and the reports (C++); the
# figures and HTML report are made by analysis/python with Debian's numpy,
# matplotlib and h5py.
file(GLOB _analysis_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stats/*.cpp)
add_library(sdgfrac_analysis STATIC ${_analysis_src})
target_link_libraries(sdgfrac_analysis PUBLIC sdgfrac_options GSL::gsl SQLite::SQLite3)
