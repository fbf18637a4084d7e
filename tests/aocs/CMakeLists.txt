# AOCS tests: unit behaviour and anomalies on a core from the real spacecraft files (C), and the
# closed loop with the real binary over its control port (Python, reusing tests/system).
artss_unit_test(test_aocs_units test_aocs_units.c LABELS aocs)
artss_unit_test(test_aocs_sk test_aocs_sk.c LABELS aocs)
