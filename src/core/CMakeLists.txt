find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED)

sfnn_library(core
  SOURCES config.cc config_overrides.cc csv_row.cc files.cc format.cc log.cc map_reader.cc number_rule.cc
          random.cc threads.cc types.cc yaml_writer.cc
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp OpenMP::OpenMP_CXX)
target_compile_definitions(sfnn_core PRIVATE SFNN_YAML_CPP_VERSION="${yaml-cpp_VERSION}")
