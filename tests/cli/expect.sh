#!/usr/bin/env bash
# expect.sh <expected exit code> <regex on stdout+stderr> <command...>
# Runs the command and checks both its exit status and its output.
set -u
want=$1; shift
regex=$1; shift
out=$("$@" 2>&1); code=$?
if [ "$code" -ne "$want" ]; then echo "exit $code, expected $want"; echo "$out"; exit 1; fi
if ! grep -Eq -- "$regex" <<<"$out"; then echo "output does not match /$regex/:"; echo "$out"; exit 1; fi
echo "ok: exit $code, output matches /$regex/"
