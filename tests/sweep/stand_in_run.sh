#!/bin/sh
# Stand-in for `railweld run` in the sweep tests:
#   stand_in_run.sh TEMPLATES CASE --out DIR [other run options...]
# Appends "ID ARGS..." to TEMPLATES/launches.log (ID = the --out folder's
# name); when TEMPLATES/ID.hang exists, then waits to be killed (a run in
# flight); else copies TEMPLATES/ID.json to DIR/summary.json when it exists,
# prints a last line for the log and exits with the code in TEMPLATES/ID.exit
# (0 when absent).
templates=$1
shift
args="$*"
out=""
while [ $# -gt 0 ]; do
  if [ "$1" = "--out" ]; then
    out=$2
    shift
  fi
  shift
done
id=$(basename "$out")
echo "$id $args" >> "$templates/launches.log"
mkdir -p "$out"
if [ -f "$templates/$id.hang" ]; then
  exec sleep 600
fi
if [ -f "$templates/$id.json" ]; then
  cp "$templates/$id.json" "$out/summary.json"
fi
code=0
if [ -f "$templates/$id.exit" ]; then
  code=$(cat "$templates/$id.exit")
fi
echo "stand-in run $id: exit $code"
exit "$code"
