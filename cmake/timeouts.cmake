# Every test's TIMEOUT is a hang guard written for an optimised build on a quiet machine. `make
# test` must pass on a loaded one too (a load average several times the core count leaves each
# process a fraction of a core) and under the sanitizers (several times slower again). So every
# TIMEOUT given to set_tests_properties, by whichever CMakeLists.txt registers the test, is
# multiplied by ARTSS_TIMEOUT_SCALE here (CMake 3.25 cannot change another directory's tests
# afterwards, hence the wrapper around the built-in command, which CMake keeps as
# _set_tests_properties).
if(ARTSS_SANITIZE)
  set(ARTSS_TIMEOUT_SCALE 8 CACHE STRING "Factor applied to every test's TIMEOUT")
else()
  set(ARTSS_TIMEOUT_SCALE 3 CACHE STRING "Factor applied to every test's TIMEOUT")
endif()

function(set_tests_properties)
  # Rebuilt argument by argument: a value that is itself a list ("unit;ctl") stays one argument.
  set(_args "")
  set(_next_is_timeout FALSE)
  math(EXPR _last "${ARGC} - 1")
  foreach(_i RANGE ${_last})
    set(_a "${ARGV${_i}}")
    if(_next_is_timeout)
      math(EXPR _a "${_a} * ${ARTSS_TIMEOUT_SCALE}")
      set(_next_is_timeout FALSE)
    elseif(_a STREQUAL "TIMEOUT")
      set(_next_is_timeout TRUE)
    endif()
    string(REPLACE ";" "\\;" _a "${_a}")
    list(APPEND _args "${_a}")
  endforeach()
  _set_tests_properties(${_args})
endfunction()
