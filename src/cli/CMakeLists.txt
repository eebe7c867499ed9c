# The command-line program. Its logic is a library so that tests can run commands in-process.
add_library(holdfast_app STATIC app.cpp batch_evaluate.cpp check_command.cpp commands.cpp info_command.cpp
            search_command.cpp result_text.cpp help_format.cpp interrupt.cpp
            parse_errors.cpp picture_output.cpp progress.cpp report_command.cpp setting_flags.cpp
            sweep_command.cpp serve_command.cpp)
target_include_directories(holdfast_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(holdfast_app
  PUBLIC holdfast::core holdfast::solvers holdfast::check holdfast::api holdfast::harness holdfast::report
         holdfast::serve
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt holdfast_warnings)
target_compile_definitions(holdfast_app PRIVATE HOLDFAST_VERSION="${PROJECT_VERSION}")

add_executable(holdfast main.cpp)
target_link_libraries(holdfast PRIVATE holdfast_app holdfast_warnings)
# SPEC section 5: the program sits at the build folder's root.
set_target_properties(holdfast PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS holdfast RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
