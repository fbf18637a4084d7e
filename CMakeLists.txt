# ARTSS build: one static library with the kernel, control language, configuration, models and
# interfaces, linked into the programs and the tests.
cmake_minimum_required(VERSION 3.22)
project(artss VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ARTSS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ARTSS_FUZZ "Build libFuzzer targets (needs clang)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror)
# POSIX.1-2008 for clock_nanosleep, strdup, fnmatch; we stay C11 otherwise.
add_compile_definitions(_POSIX_C_SOURCE=200809L _DEFAULT_SOURCE)
if(ARTSS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(ERFA REQUIRED IMPORTED_TARGET erfa)
pkg_check_modules(CYAML REQUIRED IMPORTED_TARGET libcyaml)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
# The web console: libwebsockets serves HTTP and WebSocket; libsodium hashes passwords (argon2id)
# and draws session ids.
pkg_check_modules(LWS REQUIRED IMPORTED_TARGET libwebsockets)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
find_package(Threads REQUIRED)
find_library(READLINE_LIB readline REQUIRED)
find_library(MATH_LIB m REQUIRED)
# The Reed-Solomon code of the TM link's optional channel coding (libfec, no pkg-config file).
find_library(FEC_LIB fec REQUIRED)
find_path(FEC_INCLUDE fec.h REQUIRED)
include(${CMAKE_SOURCE_DIR}/cmake/fuzz.cmake)
include(${CMAKE_SOURCE_DIR}/cmake/timeouts.cmake)

# The programs find their data and the console page beside themselves (src/config/paths.h):
# installed, in share/artss/ reached from the programs' directory by ARTSS_REL_SHARE; in the build
# tree, through the links data/ and web/ at its top, beside the programs. No source path is
# compiled into a program.
include(GNUInstallDirs)
set(ARTSS_SHARE_DIR "${CMAKE_INSTALL_DATADIR}/artss")
file(RELATIVE_PATH ARTSS_REL_SHARE "${CMAKE_INSTALL_FULL_BINDIR}"
     "${CMAKE_INSTALL_FULL_DATADIR}/artss")
if(NOT CMAKE_BINARY_DIR STREQUAL CMAKE_SOURCE_DIR)
  foreach(_link "data=data" "web=web/dist")
    string(REPLACE "=" ";" _pair "${_link}")
    list(GET _pair 0 _name)
    list(GET _pair 1 _target)
    # Relative, so that a clone moved together with its build still finds its data.
    file(RELATIVE_PATH _rel "${CMAKE_BINARY_DIR}" "${CMAKE_SOURCE_DIR}/${_target}")
    if(NOT EXISTS "${CMAKE_BINARY_DIR}/${_name}" AND NOT IS_SYMLINK "${CMAKE_BINARY_DIR}/${_name}")
      file(CREATE_LINK "${_rel}" "${CMAKE_BINARY_DIR}/${_name}" SYMBOLIC)
    endif()
  endforeach()
endif()

add_library(artss_core STATIC)
target_include_directories(artss_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_definitions(artss_core PUBLIC ARTSS_VERSION="${PROJECT_VERSION}"
                           PRIVATE ARTSS_REL_SHARE="${ARTSS_REL_SHARE}")
target_link_libraries(artss_core PUBLIC PkgConfig::ERFA PkgConfig::CYAML PkgConfig::YAML
                      PkgConfig::SQLITE3 Threads::Threads ${FEC_LIB} ${MATH_LIB})
target_include_directories(artss_core PRIVATE ${FEC_INCLUDE})

# Each area adds its own sources to artss_core (or its programs) in its own CMakeLists.txt.
file(GLOB _areas LIST_DIRECTORIES true "${CMAKE_SOURCE_DIR}/src/*" "${CMAKE_SOURCE_DIR}/src/models/*")
foreach(_dir ${_areas})
  if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
# The instrumented copy of artss_core that the fuzz targets link (cmake/fuzz.cmake).
artss_fuzz_core()

add_subdirectory(packaging)
