# Each concern folder owns a CMakeLists.txt that defines its library.
foreach(dir common robot config vision stereo sim control report io run fil eval)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
