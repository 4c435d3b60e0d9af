#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The GNU parallel recipe of docs/performance.md ("Splitting the sweep across
# machines"), run here on one machine with Debian's parallel: the Fig. 2
# block's 8/8 space in 2 shards on 2 job slots, shard 2 killed (SIGKILL)
# after a few units, the recipe run again with --resume-failed (only shard 2
# re-runs, and it resumes from its log), then --merge, which must pass with
# the fingerprint of an unsplit run.
#   tb/verify/parallel_recipe.sh POLARDOT_VERIFY WORK_DIR
set -euo pipefail
verify="$1"
work="$2"
rm -rf "$work"
mkdir -p "$work"
out="$work/shards"
log="$work/verify.joblog"
fail() { echo "parallel recipe: $*" >&2; exit 1; }

# The reference: the same space unsplit (the pipelined block gives the same
# results, and runs it faster).
"$verify" --design pipe --widths 8:8 --threads 2 --out "$work/whole" > "$work/whole.txt" 2>&1 ||
  fail "the unsplit run failed: $(tail -3 "$work/whole.txt")"
want=$(awk '/fingerprint/ { print $2 }' "$work/whole.txt")

# First pass: the recipe's command, but shard 2 is killed once three of its
# units are on record.
cat > "$work/job.sh" <<JOB
#!/usr/bin/env bash
set -u
k="\$1"
"$verify" --design fig2 --widths 8:8 --out "$out" --threads 1 --shard "\$k/2" &
pid=\$!
if [ "\$k" = 2 ]; then
  while n=\$(grep -c '^unit=' "$out/shard-2-of-2.log" 2>/dev/null); [ "\${n:-0}" -lt 3 ]; do
    kill -0 \$pid 2>/dev/null || exit 99  # finished before the kill: the test cannot go on
    sleep 0.01
  done
  kill -KILL \$pid
fi
wait \$pid
JOB
seq 1 2 | parallel -j 2 --joblog "$log" bash "$work/job.sh" {} > "$work/pass1.txt" 2>&1 || true
status2=$(awk -F'\t' 'NR > 1 && $NF ~ /job.sh 2$/ { print $7 ":" $8 }' "$log")
[ "$status2" = "137:0" ] || [ "$status2" = "0:9" ] ||
  fail "shard 2 was not killed (exit:signal $status2); joblog: $(cat "$log")"
done2=$(grep -c '^unit=' "$out/shard-2-of-2.log")
[ "$done2" -ge 3 ] && [ "$done2" -lt 128 ] || fail "shard 2 has $done2 of 128 units on record"
"$verify" --widths 8:8 --design fig2 --out "$out" --merge > "$work/merge1.txt" 2>&1 &&
  fail "a merge with shard 2 unfinished passed"

# Second pass: the recipe as written, with --resume-failed.
seq 1 2 | parallel -j 2 --joblog "$log" --resume-failed \
  "$verify --design fig2 --widths 8:8 --out $out --threads 1 --shard {}/2" > "$work/pass2.txt" 2>&1 ||
  fail "the resumed run failed: $(tail -5 "$work/pass2.txt")"
grep -q "verify 2/2: $done2 of 128 units on record" "$work/pass2.txt" ||
  fail "shard 2 did not resume from its log: $(head -5 "$work/pass2.txt")"
grep -q "verify 1/2" "$work/pass2.txt" && fail "--resume-failed re-ran shard 1"

"$verify" --widths 8:8 --design fig2 --out "$out" --merge > "$work/merge.txt" 2>&1 ||
  fail "the merge did not pass: $(cat "$work/merge.txt")"
got=$(awk '/fingerprint/ { print $2 }' "$work/merge.txt")
[ "$got" = "$want" ] || fail "merged fingerprint $got, the unsplit run's $want"
grep -q "PASS: every input checked" "$work/merge.txt" || fail "no PASS line"
echo "parallel recipe: 2 shards on 2 slots, shard 2 killed after $done2 units and resumed; merged fingerprint $got = the unsplit run's"
