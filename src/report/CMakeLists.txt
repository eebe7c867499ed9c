# holdfast::report: pictures of results and distance maps, and the report of a run log.
# Apart from the kernel: it reads models, results and run logs and never changes them.
add_library(holdfast_report STATIC
  pictures.cpp
  picture_drawing.cpp
  distance_map.cpp
  format.cpp
  statistics.cpp
  grouping.cpp
  tables.cpp
  baseline.cpp
  findings.cpp
  csv_tables.cpp
  figures.cpp
  trace_figures.cpp
  measure_figures.cpp
  summary.cpp
  gnuplot.cpp
  run_report.cpp)
add_library(holdfast::report ALIAS holdfast_report)
target_include_directories(holdfast_report PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(holdfast_report PUBLIC holdfast::core holdfast::harness PRIVATE fmt::fmt holdfast_warnings)
