#!/bin/bash
# Differential fuzz of GL errors and state: runs errfuzz.c with the same
# seeds on the system libOSMesa (Mesa) and on softgl, and diffs the outputs
# up to the call where Mesa stopped (Mesa crashes on some random sequences,
# in glEndList, glBitmap and glArrayElement among others).
#
# Usage: tools/errfuzz/run.sh [FIRST_SEED [LAST_SEED [CALLS]]]
#   (default seeds 1..16, 1500 calls each). Needs a release build of
#   softgl-capi (cargo build --release -p softgl-capi).
# Output in $OUT (default /tmp/errfuzz-out): m<seed>.txt (Mesa),
# s<seed>.txt (softgl), d<seed>.txt (diff) and summary.txt, which counts
# the differing calls by function and result (first example of each).
set -e
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
OUT=${OUT:-/tmp/errfuzz-out}
first=${1:-1}; last=${2:-16}; calls=${3:-1500}
mkdir -p "$OUT/lib"
ln -sf "$root/target/release/libsoftgl.so" "$OUT/lib/libOSMesa.so.8"
cc -O1 -w -I"$root/include" -I"$here" "$here/errfuzz.c" -o "$OUT/errfuzz" \
    -L/usr/lib/x86_64-linux-gnu -l:libOSMesa.so.8
for s in $(seq "$first" "$last"); do
    "$OUT/errfuzz" "$s" "$calls" > "$OUT/m$s.full" 2>/dev/null || true
    LD_LIBRARY_PATH="$OUT/lib" timeout 300 "$OUT/errfuzz" "$s" "$calls" \
        > "$OUT/s$s.full" 2>/dev/null || echo "seed $s: softgl exited $?"
    n=$(wc -l < "$OUT/m$s.full")
    tail -1 "$OUT/m$s.full" | grep -q '^done' || n=$((n - 1))
    head -n "$n" "$OUT/m$s.full" > "$OUT/m$s.txt"
    head -n "$n" "$OUT/s$s.full" > "$OUT/s$s.txt"
    diff "$OUT/m$s.txt" "$OUT/s$s.txt" > "$OUT/d$s.txt" || true
    echo "seed $s: $n lines compared, $(grep -c '^<' "$OUT/d$s.txt") differ"
done
python3 "$here/summary.py" "$OUT" $(seq "$first" "$last") > "$OUT/summary.txt"
echo "summary: $OUT/summary.txt"
