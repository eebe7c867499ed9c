# holdfast_serve: the HTTP server behind `holdfast serve` (SPEC section 5) and its page. It sits
# on the front ends' library (holdfast_api, src/api/requests.h) and adds only what HTTP needs:
# routes, a job table for searches, safe name resolution, uploads and static files.
#
# cpp-httplib is a compiled library in Debian (BUILD-NOTES section 10): its pkg-config Cflags
# (OpenSSL, zlib, brotli support) must match the library, so they come with the imported target.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# The page's scripts come from Debian packages (libjs-three r111, libjs-chart.js 3.9.1), never
# from a CDN: found now, and looked for again at run time where they are missing.
find_file(HOLDFAST_THREE_JS three.min.js PATHS /usr/share/javascript/three/build NO_DEFAULT_PATH)
find_file(HOLDFAST_ORBIT_CONTROLS_JS OrbitControls.js PATHS /usr/share/javascript/three/examples/js/controls
          NO_DEFAULT_PATH)
find_file(HOLDFAST_CHART_JS chart.min.js PATHS /usr/share/javascript/chart.js /usr/share/javascript/chart.js/dist
          NO_DEFAULT_PATH)
foreach(script HOLDFAST_THREE_JS HOLDFAST_ORBIT_CONTROLS_JS HOLDFAST_CHART_JS)
  if(NOT ${script})
    message(WARNING "${script} not found (install libjs-three and libjs-chart.js): the page of `holdfast serve` "
                    "will not draw until it is")
  endif()
endforeach()

holdfast_library(serve
  safe_path.cpp
  request_json.cpp
  model_catalog.cpp
  model_view.cpp
  element_maps.cpp
  result_picture.cpp
  run_catalog.cpp
  job_table.cpp
  static_files.cpp
  routes.cpp
  server.cpp
)
target_link_libraries(holdfast_serve
  PUBLIC holdfast::core holdfast::harness holdfast::report holdfast::api nlohmann_json::nlohmann_json PkgConfig::HTTPLIB
         Threads::Threads
  PRIVATE fmt::fmt holdfast_warnings)
# Where the page and the bundled models are: the source folder, else the installed copy.
target_compile_definitions(holdfast_serve PRIVATE
  HOLDFAST_SERVE_PAGE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/page"
  HOLDFAST_SERVE_INSTALLED_PAGE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/holdfast/page"
  HOLDFAST_SERVE_DATASETS_DIR="${PROJECT_SOURCE_DIR}/datasets"
  HOLDFAST_SERVE_INSTALLED_DATASETS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/holdfast/datasets"
  HOLDFAST_SERVE_THREE_JS="${HOLDFAST_THREE_JS}"
  HOLDFAST_SERVE_ORBIT_CONTROLS_JS="${HOLDFAST_ORBIT_CONTROLS_JS}"
  HOLDFAST_SERVE_CHART_JS="${HOLDFAST_CHART_JS}"
  HOLDFAST_VERSION="${PROJECT_VERSION}")

install(DIRECTORY page/ DESTINATION ${CMAKE_INSTALL_DATADIR}/holdfast/page)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/datasets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/holdfast/datasets
        FILES_MATCHING PATTERN "*.xy" PATTERN "*.off" PATTERN "*.csv")
