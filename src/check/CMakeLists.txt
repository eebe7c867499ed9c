# holdfast::check: the LP check of Q1 through Ipopt. Apart from holdfast::core so that the
# installed kernel package does not need Ipopt; it is not installed.
add_library(holdfast_check STATIC lp_check.cpp ray_lp.cpp linear_program.cpp task_check.cpp)
add_library(holdfast::check ALIAS holdfast_check)
# Headers are included as "check/lp_check.h", from src/.
target_include_directories(holdfast_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# PkgConfig::IPOPT brings -I/usr/include/coin and HAVE_CSTDDEF (BUILD-NOTES, Ipopt 3.11); its
# include folder is a system one, so Ipopt's headers raise no warnings of ours.
target_link_libraries(holdfast_check PUBLIC holdfast::core PRIVATE PkgConfig::IPOPT fmt::fmt holdfast_warnings)
