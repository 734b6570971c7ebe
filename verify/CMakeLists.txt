# sdg_verify: the independent mesh checker (issue 6). Shares only the readers with sdg_core.
file(GLOB SDG_VERIFY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SDG_VERIFY_SOURCES EXCLUDE REGEX "\\.test\\.cpp$")
if(SDG_VERIFY_SOURCES)
  add_library(sdg_verify STATIC ${SDG_VERIFY_SOURCES})
else()
  add_library(sdg_verify INTERFACE)
endif()
