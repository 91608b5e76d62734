# End-to-end tests: run the built CLIs as child processes (tests/support/run_command.hpp) and
# check exit codes, one-line errors and the files they write.
