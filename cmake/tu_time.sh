#!/bin/sh
# Compiler launcher (WOLFPACK_TU_TIMES=<log>): runs the compile under /usr/bin/time and appends
# "<cpu seconds> <peak MB> <object>" to the log, so a build can print its slowest translation units.
log=$1
shift
obj=unknown
prev=
for a in "$@"; do
  [ "$prev" = "-o" ] && obj=$a
  prev=$a
done
stats=$(mktemp)
/usr/bin/time -f "%U %S %M" -o "$stats" "$@"
rc=$?
awk -v o="$obj" 'NR == 1 { printf "%.1f %.0f %s\n", $1 + $2, $3 / 1024, o }' "$stats" >>"$log"
rm -f "$stats"
exit $rc
