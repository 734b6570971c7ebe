# Installs the library for programs that embed sdg (issue 5, item 6):
#   find_package(sdg CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE sdg::sdg)
# The public header is <sdg/sdg.hpp>; the headers it includes come along.
# Included at the end of src/CMakeLists.txt, after sdg_core is defined.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(sdg::sdg ALIAS sdg_core)
set_target_properties(sdg_core PROPERTIES
  EXPORT_NAME sdg
  INTERFACE_INCLUDE_DIRECTORIES "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>;$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
set_target_properties(sdg_io PROPERTIES
  EXPORT_NAME io
  INTERFACE_INCLUDE_DIRECTORIES "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>;$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")

install(TARGETS sdg_core sdg_io EXPORT sdgTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/sdg DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp" PATTERN "testing" EXCLUDE)
install(EXPORT sdgTargets NAMESPACE sdg:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sdg)

file(WRITE ${PROJECT_BINARY_DIR}/sdgConfig.cmake.in [=[
@PACKAGE_INIT@
include(CMakeFindDependencyMacro)
find_dependency(CGAL 5.5)
find_dependency(Boost 1.74 COMPONENTS graph)
find_dependency(TBB)
find_dependency(nlohmann_json 3)
include("${CMAKE_CURRENT_LIST_DIR}/sdgTargets.cmake")
]=])
configure_package_config_file(${PROJECT_BINARY_DIR}/sdgConfig.cmake.in ${PROJECT_BINARY_DIR}/sdgConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sdg)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sdgConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sdgConfig.cmake ${PROJECT_BINARY_DIR}/sdgConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sdg)

# CTest: install into the build tree, then configure, build and run tools/consumer against it.
add_test(NAME "install: consumer project builds against the installed package"
  COMMAND bash ${PROJECT_SOURCE_DIR}/tools/consumer/test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/tools/consumer)
set_tests_properties("install: consumer project builds against the installed package" PROPERTIES LABELS install)
