# analysis: statistics, the study analysis and its report, from plain tables. Never
# includes stimuli/ or runner/. Figures are drawn with cairo.
add_library(facestudy_analysis
  report/line_plot.cpp)
target_include_directories(facestudy_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(facestudy_analysis
  PUBLIC facestudy_common
  PRIVATE facestudy_warnings PkgConfig::CAIRO)
