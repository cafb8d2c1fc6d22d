# Python and sfnn-bench, both ways, against Debian's /usr/bin/python3 (whose numpy, pandas and
# pytest the tests use):
# - sfnn_bench, the package: the extension sfnn_bench._core (the Episode) beside the package's
#   Python files, in build/python/sfnn_bench/; `PYTHONPATH=build/python /usr/bin/python3`
#   imports it;
# - python_strategy: python:FILE.py:FUNCTION strategies for the CLI, in an embedded interpreter.
# Both hand Python the same observation and candidates (observation.cc).
add_library(sfnn_python_observation STATIC observation.cc)
target_link_libraries(sfnn_python_observation PUBLIC sfnn::exploration pybind11::headers
                      Python::Module)
target_include_directories(sfnn_python_observation PUBLIC ${PROJECT_SOURCE_DIR}/src)
# pybind11's objects are hidden; so must be the classes that hold them.
set_target_properties(sfnn_python_observation PROPERTIES CXX_VISIBILITY_PRESET hidden)
target_compile_options(sfnn_python_observation PRIVATE -Wall -Wextra)

set(package_dir ${CMAKE_BINARY_DIR}/python/sfnn_bench)
# NO_EXTRAS: no link-time optimisation (a minute of serial LTO for nothing the tests measure).
pybind11_add_module(sfnn_python_core MODULE NO_EXTRAS episode_module.cc)
set_target_properties(sfnn_python_core PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_compile_options(sfnn_python_core PRIVATE -Wall -Wextra)
target_link_libraries(sfnn_python_core PRIVATE sfnn::simulation sfnn_python_observation)

file(GLOB package_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/sfnn_bench/*.py)
foreach(source ${package_sources})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${package_dir}/${name} COPYONLY)
endforeach()

add_library(sfnn_python_strategy STATIC python_strategy.cc)
add_library(sfnn::python_strategy ALIAS sfnn_python_strategy)
target_link_libraries(sfnn_python_strategy PUBLIC sfnn::exploration
                      PRIVATE sfnn_python_observation pybind11::embed)
target_include_directories(sfnn_python_strategy PUBLIC ${PROJECT_SOURCE_DIR}/src)
set_target_properties(sfnn_python_strategy PROPERTIES CXX_VISIBILITY_PRESET hidden)
target_compile_options(sfnn_python_strategy PRIVATE -Wall -Wextra)
# The embedded interpreter takes its prefix (and so its packages) from this executable, not from
# the first python3 on PATH.
target_compile_definitions(sfnn_python_strategy PRIVATE
                           SFNN_PYTHON_EXECUTABLE="${Python_EXECUTABLE}")
