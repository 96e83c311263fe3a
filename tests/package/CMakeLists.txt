# A consumer project built against a fresh install: find_package(d3dx_compat CONFIG REQUIRED).
add_test(NAME package.install_and_consume
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCONFIG=$<CONFIG>
    -DEXPECT_FRAMEWORK=$<TARGET_EXISTS:d3dx_compat_dx8_framework>
    # sample/clip_mirror built alone against the install (where the package has the framework)
    -DSAMPLE_SRC=$<$<TARGET_EXISTS:d3dx_compat_dx8_framework>:${PROJECT_SOURCE_DIR}/sample/clip_mirror>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties(package.install_and_consume PROPERTIES LABELS package TIMEOUT 600)
