# slughorn command-line tool: target slughorn_cli, installed as `slughorn`.

file(GLOB SLUGHORN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The CLI loads fonts (FreeType) and writes PNGs (Cairo).
if(SLUGHORN_CLI_SOURCES AND SLUGHORN_FREETYPE AND SLUGHORN_CAIRO)
  add_executable(slughorn_cli ${SLUGHORN_CLI_SOURCES})
  set_target_properties(slughorn_cli PROPERTIES OUTPUT_NAME slughorn)
  target_link_libraries(slughorn_cli PRIVATE slughorn $<BUILD_INTERFACE:slughorn_warnings>)
  target_link_libraries(slughorn_cli PRIVATE PkgConfig::CAIRO)
  install(TARGETS slughorn_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
