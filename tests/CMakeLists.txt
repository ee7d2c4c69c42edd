include(GoogleTest)
# Each test folder/unit owns a CMakeLists fragment; fragments are included if present.
foreach(part unit/sim unit/vision unit/control unit/io unit/fil unit/protocol unit/eval integration fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
