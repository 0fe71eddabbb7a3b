#!/usr/bin/env bash
# Instructions per solve of flutter_modal_k_method and flutter_modal_pk_method
# on the Goland wing (bench/modal.c's systems, default options), by callgrind:
# each count is the whole program doing one solve minus the same program that
# only builds the model ("none"); Q evals are the calls of the Q(k) callback
# in that solve (once per evaluation, see bench/modal.c).
# Usage: bash bench/modal_callgrind.sh [N...]  (from the repository root;
# needs valgrind; default n = 2 4 6 10 16; about 10 s, most of it n = 16 p-k)
set -eu
B=${B:-build}
mkdir -p "$B"
${CC:-cc} -std=c99 -O2 -I. bench/modal.c -o "$B/modal_count" -lm
count() {
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$B/modal_count" count "$@" 2>&1 |
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
qevals() { "$B/modal_count" count "$@" | sed -n 's/^qevals //p'; }
ns=${*:-2 4 6 10 16}
printf '%3s %16s %8s %12s %16s %8s %12s\n' n "modal_k instr" "Q evals" "instr/eval" "modal_pk instr" "Q evals" "instr/eval"
for n in $ns; do
  base=$(count none "$n" 1)
  k=$(( $(count k "$n" 1) - base ))
  pk=$(( $(count pk "$n" 1) - base ))
  ek=$(qevals k "$n" 1)
  epk=$(qevals pk "$n" 1)
  printf '%3d %16d %8d %12d %16d %8d %12d\n' "$n" "$k" "$ek" $(( k / ek )) "$pk" "$epk" $(( pk / epk ))
done
