# Every public header compiles on its own, included twice (self-sufficient includes, a working
# include guard), with only the include paths its library promises: osgSlug's headers with OSG's
# and ours (no FreeType, no HarfBuzz), slughorn's with GLM's, its backend headers with their
# backend's. The headers are compiled by the test (target public_header_check is not part of
# `all`), so `ctest` reports a header that needs more.

# The dependencies' include paths (their find results are scoped to the libraries' directories).
find_path(SLUGHORN_GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
if(SLUGHORN_FREETYPE)
  find_package(Freetype REQUIRED)
endif()
if(SLUGHORN_CAIRO)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CAIRO REQUIRED cairo)
endif()
if(TARGET osgSlug)
  find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osg)
endif()

set(_check_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(_check_sources)

# header_check_source(<lib> <header path> <out var>): a .cpp that includes <lib>/<name> twice.
function(header_check_source lib header out)
  file(RELATIVE_PATH _rel ${PROJECT_SOURCE_DIR}/${lib}/include ${header})
  string(MAKE_C_IDENTIFIER ${_rel} _id)
  set(_source ${_check_dir}/${_id}.cpp)
  file(CONFIGURE OUTPUT ${_source} CONTENT "#include <${_rel}>\n#include <${_rel}>\n")
  set(${out} ${_source} PARENT_SCOPE)
endfunction()

file(GLOB _slughorn_headers CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/slughorn/include/slughorn/*.hpp
  ${PROJECT_SOURCE_DIR}/slughorn/include/slughorn/detail/*.hpp)
foreach(_header IN LISTS _slughorn_headers)
  get_filename_component(_name ${_header} NAME_WE)
  set(_backend_includes)
  if(_name MATCHES "^(freetype(_color)?|harfbuzz)$")
    if(NOT SLUGHORN_FREETYPE OR (_name STREQUAL "harfbuzz" AND NOT SLUGHORN_HARFBUZZ))
      continue()
    endif()
    set(_backend_includes ${FREETYPE_INCLUDE_DIRS})
  elseif(_name STREQUAL "cairo")
    if(NOT SLUGHORN_CAIRO)
      continue()
    endif()
    set(_backend_includes ${CAIRO_INCLUDE_DIRS})
  endif()
  header_check_source(slughorn ${_header} _source)
  if(_backend_includes)
    set_source_files_properties(${_source} PROPERTIES INCLUDE_DIRECTORIES "${_backend_includes}")
  endif()
  list(APPEND _check_sources ${_source})
endforeach()

if(TARGET osgSlug)
  file(GLOB _osgslug_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/osgSlug/include/osgSlug/*.hpp)
  foreach(_header IN LISTS _osgslug_headers)
    header_check_source(osgSlug ${_header} _source)
    list(APPEND _check_sources ${_source})
  endforeach()
endif()

add_library(public_header_check OBJECT EXCLUDE_FROM_ALL ${_check_sources})
target_include_directories(public_header_check PRIVATE
  ${PROJECT_SOURCE_DIR}/slughorn/include
  ${PROJECT_SOURCE_DIR}/osgSlug/include
  ${OPENSCENEGRAPH_INCLUDE_DIRS}
  ${SLUGHORN_GLM_INCLUDE_DIR})
target_link_libraries(public_header_check PRIVATE $<BUILD_INTERFACE:slughorn_warnings>)

add_test(NAME public_headers_standalone
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target public_header_check)
set_tests_properties(public_headers_standalone PROPERTIES LABELS unit TIMEOUT 600)
