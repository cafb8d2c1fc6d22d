find_package(PCL 1.13 REQUIRED COMPONENTS common features segmentation surface)

# PCL's plain chain (normals, OrganizedMultiPlaneSegmentation, OrganizedFastMesh) is the reference
# the project's perception is measured against, so this program links PCL directly.
sfnn_benchmark(perception SOURCES perception_benchmark.cc
               DEPS sfnn::perception sfnn::detection sfnn::sensor sfnn::world ${PCL_LIBRARIES}
                    OpenMP::OpenMP_CXX)
target_include_directories(bench_perception SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(bench_perception PRIVATE ${PCL_DEFINITIONS}
                           SFNN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
