# Proves the install tree: installs fourws into a scratch prefix, then configures, builds and
# runs a tiny outside project that does find_package(fourws) and links fourws::core.
add_test(NAME install.consumer_builds_against_install_tree
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.sh
                 ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 ${CMAKE_CURRENT_BINARY_DIR}/work
                 ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}")
# Both install tests run `cmake --install` of one build tree (which writes its install_manifest.txt).
set_tests_properties(install.consumer_builds_against_install_tree PROPERTIES TIMEOUT 600
                     RESOURCE_LOCK fourws_install)

# The installed Python package imports from the prefix and loads the installed libraries.
if(TARGET fourws_python)
  add_test(NAME install.python_package_imports_from_install_tree
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python_install_test.sh
                   ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/python_work
                   ${FOURWS_PYTHON_EXECUTABLE} ${FOURWS_PYTHON_INSTALL_DIR})
  set_tests_properties(install.python_package_imports_from_install_tree PROPERTIES TIMEOUT 300
                       RESOURCE_LOCK fourws_install)
endif()
