# holdfast::solvers: every solver, each in its own folder, behind one registry. Solvers see the
# kernel (holdfast::core) only through Problem, Termination and Result. A new solver folder is
# picked up by this glob: adding a solver touches its folder and one line of registry.cpp.
file(GLOB HOLDFAST_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(holdfast_solvers registry.cpp ${HOLDFAST_SOLVER_SOURCES})
add_library(holdfast::solvers ALIAS holdfast_solvers)
target_include_directories(holdfast_solvers PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(holdfast_solvers PUBLIC holdfast::core Threads::Threads PRIVATE holdfast_warnings)
# polish drives NLopt (found in the top CMakeLists.txt); only its .cpp includes nlopt.hpp.
target_link_libraries(holdfast_solvers PRIVATE NLopt::nlopt)
