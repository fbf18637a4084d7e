# Control language: parser, grammar, completion, the control-port client, and artss-cli.
artss_unit_test(test_cl_parse test_cl_parse.c LABELS ctl)
