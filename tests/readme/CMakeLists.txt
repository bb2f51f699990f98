# readme_tests: README.md's build.sh modes, CMake options, CLI commands and options and plugin
# options against the real ones, read at test time (test_readme.cpp). The CLI and plugin checks
# skip themselves where those are not built.

add_executable(readme_tests test_readme.cpp)
target_link_libraries(readme_tests PRIVATE GTest::gtest_main $<BUILD_INTERFACE:slughorn_warnings>)
target_compile_definitions(readme_tests PRIVATE SLUGHORN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(TARGET slughorn_cli)
  add_dependencies(readme_tests slughorn_cli)
  target_include_directories(readme_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/slughorn)
  target_compile_definitions(readme_tests PRIVATE SLUGHORN_CLI_PATH="$<TARGET_FILE:slughorn_cli>")
endif()

if(TARGET osgdb_slug)
  find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osg osgDB)
  add_dependencies(readme_tests osgdb_slug)
  target_include_directories(readme_tests SYSTEM PRIVATE ${OPENSCENEGRAPH_INCLUDE_DIRS})
  target_link_libraries(readme_tests PRIVATE ${OPENSCENEGRAPH_LIBRARIES})
  target_compile_definitions(readme_tests PRIVATE OSGDB_SLUG_LIBRARY_PATH="$<TARGET_FILE_DIR:osgdb_slug>/..")
endif()

gtest_discover_tests(readme_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS unit TIMEOUT 60)
