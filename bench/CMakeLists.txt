# One folder per benchmark program; each builds build/bin/bench/<name>.
foreach(program depth_camera robot perception exploration frame python)
  if(program STREQUAL python AND NOT SFNN_PYTHON)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${program}/CMakeLists.txt)
    add_subdirectory(${program})
  endif()
endforeach()
