# A stand-alone project that uses an installed slughorn through find_package.
# Built by the install_consumer test (tests/consumer/run_install_consumer.cmake).
cmake_minimum_required(VERSION 3.20)
project(slughorn_consumer LANGUAGES CXX)

find_package(slughorn 0.1 REQUIRED)

add_executable(slughorn_consumer main.cpp)
target_link_libraries(slughorn_consumer PRIVATE slughorn::slughorn)
# "$<0:>" keeps multi-config generators from adding a per-config subdirectory.
set_target_properties(slughorn_consumer PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin$<0:>")

# The node-kit too, when the installed tree has it (WITH_OSGSLUG from the test).
if(WITH_OSGSLUG)
  find_package(osgSlug 0.1 REQUIRED)
  add_executable(osgslug_consumer osgslug_main.cpp)
  target_link_libraries(osgslug_consumer PRIVATE osgSlug::osgSlug)
  set_target_properties(osgslug_consumer PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin$<0:>")
endif()
