#!/bin/sh
# expect_exit.sh STATUS COMMAND [ARG ...]: runs COMMAND and succeeds only when it exits with STATUS
# (for tests of commands that must fail in one particular way, e.g. exit 2 for bad input rather
# than valgrind's 99).
expected="$1"
shift
"$@"
status=$?
if [ "$status" -ne "$expected" ]; then
  echo "expect_exit.sh: exit status $status, expected $expected" >&2
  exit 1
fi
