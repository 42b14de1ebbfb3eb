# Statistics shared by the driver's summaries and the reports (C++); the
# figures and HTML report are made by analysis/python with Debian's numpy,
# matplotlib and h5py.
sdgfrac_glob_library(sdgfrac_analysis SOURCES_FROM ${CMAKE_CURRENT_SOURCE_DIR}/stats
  LINKS GSL::gsl SQLite::SQLite3)
