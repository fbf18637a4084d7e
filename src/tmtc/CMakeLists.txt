# TM/TC handling: databases, telemetry formatter, telecommand decoder, CCSDS framing, XTCE export.
target_sources(artss_core PRIVATE ccsds.c tmdb_load.c tmdb_check.c tm_calib.c tcdb_load.c
               tm.c tc.c tc_exec.c xtce.c tms.c)

# The TM/TC tools live in src/app/; they are added from here (guarded) so that they build whether
# or not src/app has a CMakeLists.txt of its own that adds them too.
foreach(_tool tmdump tcsend)
  if(NOT TARGET artss-${_tool} AND EXISTS ${CMAKE_SOURCE_DIR}/src/app/${_tool}/CMakeLists.txt)
    add_subdirectory(${CMAKE_SOURCE_DIR}/src/app/${_tool} ${CMAKE_BINARY_DIR}/app/${_tool})
  endif()
endforeach()
