# The layers of docs/architecture.md, checked on every test run.
add_test(NAME Layering.IncludesFollowTheLayers
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(Layering.IncludesFollowTheLayers PROPERTIES LABELS unit)
