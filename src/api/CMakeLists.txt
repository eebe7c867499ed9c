# holdfast::api, what every front end calls (the command line, the Python module, the server):
# the commands as library functions on requests keyed by the flags' names, returning the JSON
# objects that `--json` prints, on the declarations of the case, the limits, the run and the
# solvers.
add_library(holdfast_api STATIC contact_set.cpp output.cpp requests.cpp search.cpp verification.cpp)
add_library(holdfast::api ALIAS holdfast_api)
# Headers are included as "api/requests.h", from src/.
target_include_directories(holdfast_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(holdfast_api
  PUBLIC holdfast::core holdfast::solvers holdfast::check nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt holdfast_warnings)
target_compile_definitions(holdfast_api PRIVATE HOLDFAST_VERSION="${PROJECT_VERSION}")
