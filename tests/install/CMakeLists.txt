# The installed tree, used as a user would: DESTDIR install, then the programs from an unrelated
# directory; CLI conventions, man pages against --help, and the systemd unit (test_install.py).
# The tools it needs (xmllint, groff, objcopy, systemd-analyze) come with `scripts/deps.sh --test`;
# the test fails, naming the package, when one is missing.
find_program(PYTHON3 python3 REQUIRED)
add_test(NAME install_tree COMMAND ${PYTHON3} -m unittest -v test_install
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(install_tree PROPERTIES LABELS "install;system" TIMEOUT 300 ENVIRONMENT
  "ARTSS_BUILD=${CMAKE_BINARY_DIR};ARTSS_SOURCE=${CMAKE_SOURCE_DIR};ARTSS_VERSION=${PROJECT_VERSION};ARTSS_SANITIZED=$<BOOL:${ARTSS_SANITIZE}>")
