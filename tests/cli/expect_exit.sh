#!/bin/sh
# usage: expect_exit.sh CODE STDERR_PATTERN FILE_TO_EXIST COMMAND...
# Runs COMMAND; fails unless it exits with CODE, its stderr matches
# STDERR_PATTERN (if not empty) and FILE_TO_EXIST (if not empty) is a
# non-empty file, and for a .csv one with a header and at least one row.
# A STDERR_PATTERN starting with '=' is an exact line instead (a whole
# `file:line:col: error: message` diagnostic), without the '='.
want=$1; pattern=$2; file=$3; shift 3
[ -n "$file" ] && rm -f "$file"
err=$(mktemp)
"$@" >/dev/null 2>"$err"
got=$?
status=0
if [ "$got" -ne "$want" ]; then
  echo "exit code $got, expected $want"; status=1
fi
case "$pattern" in
  "") ;;
  =*) if ! grep -Fxq -- "${pattern#=}" "$err"; then
        echo "stderr has no line '${pattern#=}':"; cat "$err"; status=1
      fi ;;
  *) if ! grep -q -- "$pattern" "$err"; then
       echo "stderr does not match '$pattern':"; cat "$err"; status=1
     fi ;;
esac
if [ -n "$file" ]; then
  if [ ! -s "$file" ]; then
    echo "$file missing or empty"; status=1
  elif [ "${file%.csv}" != "$file" ] && [ "$(wc -l < "$file")" -lt 2 ]; then
    echo "$file has no rows"; status=1
  fi
fi
rm -f "$err"
exit $status
