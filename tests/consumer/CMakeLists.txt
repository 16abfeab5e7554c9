# navd as a package: a filter-only build installed, and found by another
# project (label install: it configures and builds twice, about a minute).
add_test(NAME Install.FilterOnlyPackageIsFoundAndLinkedByAnotherProject
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consume_install.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(Install.FilterOnlyPackageIsFoundAndLinkedByAnotherProject PROPERTIES
  LABELS install TIMEOUT 900 PASS_REGULAR_EXPRESSION "aligned: lat 52\\.0000")
