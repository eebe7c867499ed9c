# holdfast-datasets regenerates every reference object in this folder:
#   holdfast-datasets OUTPUT_DIR
# A test checks that its output matches the committed files byte for byte.
add_executable(holdfast-datasets generate.cpp)
target_link_libraries(holdfast-datasets PRIVATE holdfast::core holdfast_warnings)
