# GoogleTest suites, one folder per library, all run by CTest.
include(GoogleTest)
foreach(sub core cli sim maps planning tracking eval config install fuzz replay python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
