#!/usr/bin/env bash
# slurm_wrapper.sh — pipeline/slurm-submit.sh against stand-ins for sbatch and
# scancel (no cluster needed): the job's exit code comes back, Ctrl-C cancels
# the job, and `make SLURM=1` on the tiny scene gives the bytes of a local run.
set -u
BUILD=${BUILD:-build}
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
fails=0
check() { if eval "$2"; then echo "ok   - $1"; else echo "FAIL - $1"; fails=$((fails+1)); fi; }
mkdir -p "$root/bin"
# sbatch stand-in: --wait --parsable ... --wrap CMD; prints a job id, runs CMD.
cat > "$root/bin/sbatch" <<'SB'
#!/usr/bin/env bash
wrap=
while [ $# -gt 0 ]; do case "$1" in --wrap) wrap=$2; shift 2 ;; *) shift ;; esac; done
echo "4242"
echo "$wrap" >> "$MOCK_LOG"
bash -c "$wrap"
SB
cat > "$root/bin/scancel" <<'SC'
#!/usr/bin/env bash
echo "scancel $*" >> "$MOCK_LOG"
SC
chmod +x "$root/bin/sbatch" "$root/bin/scancel"
export PATH="$root/bin:$PATH" MOCK_LOG="$root/mock.log"

pipeline/slurm-submit.sh true
check "a job that succeeds exits 0" '[ $? -eq 0 ]'
pipeline/slurm-submit.sh bash -c 'exit 3'
check "a job's exit code comes back (3)" '[ $? -eq 3 ]'
pipeline/slurm-submit.sh bash -c '[ "$1" = "two words" ]' _ 'two words'
check "arguments with spaces survive --wrap" '[ $? -eq 0 ]'

# (timeout delivers SIGINT as a terminal would; a job started with & would
# have SIGINT ignored.)
timeout --preserve-status -s INT 1 pipeline/slurm-submit.sh sleep 30
rc=$?
check "Ctrl-C cancels the job (scancel 4242) and exits 130" 'grep -qx "scancel 4242" "$MOCK_LOG" && [ $rc -eq 130 ]'

make --no-print-directory BUILD="$BUILD" SCENE=tiny DATA="$root/w" tables > "$root/local.log" 2>&1
sums() { (cd "$1" && find . -type f -name '*.h5' ! -name '*.ckpt' | LC_ALL=C sort | xargs sha256sum); }
sums "$root/w" > "$root/local.sums"
rm -rf "$root/w"
: > "$MOCK_LOG"
make --no-print-directory BUILD="$BUILD" SCENE=tiny DATA="$root/w" SLURM=1 -j2 tables > "$root/slurm.log" 2>&1
check "make SLURM=1 tables succeeds" '[ $? -eq 0 ]'
check "every packing went through sbatch" '[ "$(grep -c jam_simulate "$MOCK_LOG")" -eq 24 ]'
check "SLURM=1 gives the bytes of a local run" 'diff "$root/local.sums" <(sums "$root/w") > /dev/null'
echo "slurm_wrapper.sh: $fails failure(s)"
[ $fails -eq 0 ]
