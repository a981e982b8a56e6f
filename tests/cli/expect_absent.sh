#!/usr/bin/env bash
# expect_absent.sh <expected exit code> <regex> <command...>
# Runs the command and checks its exit status and that no line of its output
# (stdout+stderr) matches the regex.
set -u
want=$1; shift
regex=$1; shift
out=$("$@" 2>&1); code=$?
if [ "$code" -ne "$want" ]; then echo "exit $code, expected $want"; echo "$out"; exit 1; fi
if grep -Eq -- "$regex" <<<"$out"; then echo "output matches /$regex/:"; echo "$out"; exit 1; fi
echo "ok: exit $code, no output matches /$regex/"
