# Every pool entry at every write (its model's rate): for analysing the dynamics themselves.
# About 5,600 samples per simulated second for artss-geo; see docs/operations.md for what that
# costs against the default profile.
name: full
description: Every pool entry every time its model writes it.
rules:
  - {match: "*", record: model}
