# Modules in dependency order (DESIGN.md): a module only includes modules listed before it.
foreach(module core world sensor robot perception detection render mapping exploration experiment)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
add_subdirectory(app)
