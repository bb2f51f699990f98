# slughorn command-line tool: target slughorn_cli, installed as `slughorn`.

file(GLOB SLUGHORN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

if(SLUGHORN_CLI_SOURCES)
  add_executable(slughorn_cli ${SLUGHORN_CLI_SOURCES})
  set_target_properties(slughorn_cli PROPERTIES OUTPUT_NAME slughorn)
  target_link_libraries(slughorn_cli PRIVATE slughorn $<BUILD_INTERFACE:slughorn_warnings>)
  if(SLUGHORN_CAIRO)
    target_link_libraries(slughorn_cli PRIVATE PkgConfig::CAIRO)
  endif()
  install(TARGETS slughorn_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
