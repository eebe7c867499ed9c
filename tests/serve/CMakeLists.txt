# The tests of `holdfast serve` (src/serve/): its API against a server started in-process on a
# free loopback port, the refusals, a bounded fuzz of malformed requests, the safety of names,
# and the program itself (first line, SIGTERM). Label `serve`: `ctest -L serve`.
add_executable(holdfast_serve_tests test_serve_api.cpp test_serve_safety.cpp test_serve_fuzz.cpp
               test_serve_program.cpp test_serve_requests.cpp serve_test_support.cpp)
target_link_libraries(holdfast_serve_tests PRIVATE holdfast::serve holdfast_app GTest::gtest_main holdfast_warnings)
target_compile_definitions(holdfast_serve_tests PRIVATE
  HOLDFAST_DATASETS_DIR="${PROJECT_SOURCE_DIR}/datasets"
  HOLDFAST_SMOKE_RUN_DIR="${PROJECT_SOURCE_DIR}/reports/examples/smoke"
  HOLDFAST_CLI="$<TARGET_FILE:holdfast>")
add_dependencies(holdfast_serve_tests holdfast)
gtest_discover_tests(holdfast_serve_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS serve)

# The page in headless Chromium (tests/browser/test_page.py); skipped (77) where Chromium,
# chromedriver or selenium is missing.
find_program(HOLDFAST_SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT HOLDFAST_SYSTEM_PYTHON3)
  set(HOLDFAST_SYSTEM_PYTHON3 python3)
endif()
add_test(NAME browser.page
         COMMAND ${HOLDFAST_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/../browser/test_page.py
                 --holdfast $<TARGET_FILE:holdfast> --output ${CMAKE_BINARY_DIR}/browser-screenshots)
set_tests_properties(browser.page PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
