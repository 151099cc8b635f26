# The install tree and the Debian package (ctest label "package"): see the script's header.
add_test(NAME package_install_tree_man_pages_and_deb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_and_package_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(package_install_tree_man_pages_and_deb PROPERTIES LABELS package TIMEOUT 300)
