#!/bin/sh
# A stand-in program for the option fuzzer's own test: one numeric option in
# its --help, and an internal error (exit 3) for any value of it.
if [ "$1" = "--help" ] || [ "$3" = "--help" ]; then
  echo "Options:"
  echo "  --speed FLOAT               forward speed [m/s]"
  exit 0
fi
echo "fixture: internal error (please report)" >&2
exit 3
