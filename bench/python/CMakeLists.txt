# What the Python binding adds to a trial: the same trial stepped in C++ and from Python (the
# embedded interpreter importing build/python/sfnn_bench).
sfnn_benchmark(python SOURCES python_benchmark.cc DEPS sfnn::simulation pybind11::embed)
add_dependencies(bench_python sfnn_python_core)
target_compile_definitions(bench_python PRIVATE SFNN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SFNN_PYTHON_DIR="${CMAKE_BINARY_DIR}/python")
set_target_properties(bench_python PROPERTIES CXX_VISIBILITY_PRESET hidden)
