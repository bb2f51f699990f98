# slughorn command-line tool: target slughorn_cli, installed as `slughorn`.

set(SLUGHORN_CLI_SOURCES
  arguments.cpp
  atlas_source.cpp
  contact_sheet.cpp
  convert_command.cpp
  font_command.cpp
  font_face.cpp
  info_command.cpp
  key_argument.cpp
  list_command.cpp
  main.cpp
  png_writer.cpp
  progress.cpp
  render_command.cpp
  sheet_command.cpp
  svg_command.cpp
  svg_writer.cpp
  text_command.cpp)
if(SLUGHORN_SVG)
  list(APPEND SLUGHORN_CLI_SOURCES svg_import_command.cpp)
endif()

# The CLI loads fonts (FreeType), shapes text (HarfBuzz) and writes PNGs (Cairo).
if(SLUGHORN_FREETYPE AND SLUGHORN_HARFBUZZ AND SLUGHORN_CAIRO)
  add_executable(slughorn_cli ${SLUGHORN_CLI_SOURCES})
  set_target_properties(slughorn_cli PROPERTIES OUTPUT_NAME slughorn)
  target_link_libraries(slughorn_cli PRIVATE slughorn $<BUILD_INTERFACE:slughorn_warnings>)
  target_link_libraries(slughorn_cli PRIVATE PkgConfig::CAIRO)
  target_compile_definitions(slughorn_cli PRIVATE SLUGHORN_VERSION="${PROJECT_VERSION}")
  install(TARGETS slughorn_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
