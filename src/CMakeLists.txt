# holdfast::core, the kernel: models, wrenches, quality measures, distances, sampling, the
# solver interface, settings declarations and the JSON of results. It never includes anything
# from solvers/. nlohmann_json is public: result_json.h hands out nlohmann::json objects.
add_library(holdfast_core
  holdfast/errors.cpp
  holdfast/name_table.cpp
  holdfast/text_parsing.cpp
  holdfast/model.cpp
  holdfast/region.cpp
  holdfast/polygon_geometry.cpp
  holdfast/polygon_io.cpp
  holdfast/mesh_io.cpp
  holdfast/mesh_off.cpp
  holdfast/mesh_obj.cpp
  holdfast/mesh_ply.cpp
  holdfast/mesh_stl.cpp
  holdfast/mesh_om.cpp
  holdfast/mesh_child_process.cpp
  holdfast/mesh_topology.cpp
  holdfast/mesh_writer.cpp
  holdfast/model_io.cpp
  holdfast/contact.cpp
  holdfast/wrench.cpp
  holdfast/min_norm_point.cpp
  holdfast/inner_polytope.cpp
  holdfast/linf_quality.cpp
  holdfast/quality.cpp
  holdfast/task_factor.cpp
  holdfast/support_bound.cpp
  holdfast/problem.cpp
  holdfast/termination.cpp
  holdfast/element_graph.cpp
  holdfast/solver.cpp
  holdfast/sampling.cpp
  holdfast/search_memory.cpp
  holdfast/settings.cpp
  holdfast/run_settings.cpp
  holdfast/result_json.cpp
  holdfast/element_ids.cpp
  holdfast/progress.cpp
  holdfast/case_settings.cpp
  holdfast/parallel.cpp
  holdfast/result.cpp
)
add_library(holdfast::core ALIAS holdfast_core)
set_target_properties(holdfast_core PROPERTIES OUTPUT_NAME holdfast EXPORT_NAME core
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(holdfast_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(holdfast_core PUBLIC cxx_std_17)
target_link_libraries(holdfast_core
  PUBLIC Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE Qhull::qhullcpp OpenMeshCore $<BUILD_INTERFACE:holdfast_warnings>)

install(TARGETS holdfast_core EXPORT holdfastTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY holdfast/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/holdfast
        FILES_MATCHING PATTERN "*.h")

# GCC 12 reports a false -Wmaybe-uninitialized inside OpenMesh's property vectors (an inlined
# std::vector push_back of a default-constructed point); it is OpenMesh's code, not ours.
# mesh_om.cpp is the one file that includes OpenMesh.
set_source_files_properties(holdfast/mesh_om.cpp PROPERTIES COMPILE_OPTIONS
                            $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
