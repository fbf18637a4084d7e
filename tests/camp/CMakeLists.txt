# Campaigns: the generator, the expansion and the overrides as units; artss campaign driven as a
# user drives it (locally, and under mpirun when artss is built with MPI).
artss_unit_test(test_camp test_camp.c LABELS camp)

find_program(PYTHON3 python3 REQUIRED)
set(_env "ARTSS_BUILD=${CMAKE_BINARY_DIR}" "ARTSS_DATA_DIR=${CMAKE_SOURCE_DIR}/data")
add_test(NAME system_campaign COMMAND ${PYTHON3} -m unittest -v test_campaign_system
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(system_campaign PROPERTIES LABELS "system;camp" ENVIRONMENT "${_env}"
                     TIMEOUT 600)
if(ARTSS_HAVE_MPI)
  find_program(MPIRUN mpirun)
  if(MPIRUN)
    # Open MPI under the sanitizers reports its own allocations at exit: optimised build only.
    add_test(NAME system_campaign_mpi COMMAND ${PYTHON3} -m unittest -v test_campaign_mpi
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(system_campaign_mpi PROPERTIES LABELS "system;camp;nosan"
                         ENVIRONMENT "${_env};ARTSS_MPIRUN=${MPIRUN}" TIMEOUT 600)
  endif()
endif()
