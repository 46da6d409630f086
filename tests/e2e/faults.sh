#!/usr/bin/env bash
# faults.sh — bad input and crashes never lose data.  For every case: the
# exit code, the message, and that nothing appears under the final output
# name (an error exit leaves no temporary either; a SIGKILL leaves at most
# NAME.tmp.<pid>, which .gitignore and every Make rule ignore).
#
#   scene files   garbage bytes, NUL, overflow, NaN, trailing junk, empty
#                 value, long line, repeated grid value, phi_init >= phi_guess,
#                 a directory
#   HDF5 inputs   to jam_extract and to jam_simulate --from: empty, cut at
#                 five lengths, corrupt (bytes overwritten at several
#                 offsets: exit 3, or 0 where only raw numbers were hit —
#                 never a crash), wrong format version, another format (a
#                 checkpoint), a dataset missing, NaN values, no grains
#   text inputs   --from with a non-finite box, radius or velocity
#   outputs       a full disk (a 16 KiB tmpfs when mount works, else
#                 `ulimit -f` with SIGXFSZ ignored) for packings, statistics
#                 and checkpoints (FULL_DISK=ulimit forces the second); an
#                 injected ENOSPC / EIO (LD_PRELOAD shim)
#                 at create, close and fsync; -o naming a directory; a path
#                 too long for its temporary
#   kills         SIGKILL inside a packing write, before its rename, inside a
#                 checkpoint write: no output under the final name, and the
#                 rerun gives the bytes of an undisturbed run
#   signals       SIGINT without --checkpoint: exit 7, nothing written
# Not repeated here: unknown/malformed/out-of-range keys, missing files,
# truncated packings and usage errors (simulate_errors.sh, test_packing_io,
# test_contact_stats), SIGINT/SIGTERM + resume (simulate_resume.sh).
# Cases marked KNOWN (none at present) document open defects: they print
# KNOWN and fail only with JAM_KNOWN_BUGS=1.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
case $BUILD in /*) ;; *) BUILD=$(pwd)/$BUILD ;; esac
SIM=$BUILD/bin/jam_simulate
EXT=$BUILD/bin/jam_extract
TINY=$(pwd)/pipeline/scenes/tiny.scene
scratch faults
mnt=
cleanup() { [ -n "$mnt" ] && umount "$mnt" 2>/dev/null; rm -rf "$root"; }
trap cleanup EXIT
known=0
known() {   # known NAME CONDITION: the correct behaviour, not yet there
  if eval "$2"; then echo "ok   - $1"
  elif [ "${JAM_KNOWN_BUGS:-0}" = 1 ]; then echo "FAIL - $1 (known bug)"; fails=$((fails+1))
  else echo "KNOWN - $1"; known=$((known+1)); fi
}
for t in "$SIM" "$EXT"; do [ -x "$t" ] || { echo "FAIL - $t not built"; exit 1; }; done
# ASan refuses to start after an LD_PRELOAD library unless told it is fine;
# LeakSanitizer (SAN=1) would report HDF5's own leaks on corrupt files
export ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0
export LSAN_OPTIONS=${LSAN_OPTIONS:+$LSAN_OPTIONS:}suppressions=$(pwd)/tests/fuzz/lsan.supp
mkdir -p "$root/in" "$root/out"
OUT=$root/out

# ---- helpers: an HDF5 editor and a fault-injection shim, built here ----
have_cc=0
if command -v cc >/dev/null && pkg-config --exists hdf5 2>/dev/null; then
cat > "$root/mkh5.c" <<'EOF'
/* mkh5 MODE IN OUT [ARG]: copy a packing IN to OUT and damage it.
 * version N | format NAME | drop DATASET | nan DATASET | empty */
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
static int copy(const char *a, const char *b) {
    FILE *f = fopen(a, "rb"), *g = fopen(b, "wb"); char buf[65536]; size_t n;
    if (!f || !g) return 1;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0) fwrite(buf, 1, n, g);
    fclose(f); return fclose(g) != 0;
}
static void empty_set(hid_t f, const char *name, int cols, hid_t type) {
    hsize_t d[2] = {0, (hsize_t)cols};
    H5Ldelete(f, name, H5P_DEFAULT);
    hid_t s = H5Screate_simple(cols > 1 ? 2 : 1, d, NULL);
    H5Dclose(H5Dcreate2(f, name, type, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    H5Sclose(s);
}
int main(int argc, char **argv) {
    if (argc < 4 || copy(argv[2], argv[3])) return 2;
    const char *m = argv[1], *arg = argc > 4 ? argv[4] : "";
    hid_t f = H5Fopen(argv[3], H5F_ACC_RDWR, H5P_DEFAULT);
    if (f < 0) return 3;
    if (!strcmp(m, "version")) {
        long v = atol(arg); hid_t a = H5Aopen(f, "format_version", H5P_DEFAULT);
        H5Awrite(a, H5T_NATIVE_LONG, &v); H5Aclose(a);
    } else if (!strcmp(m, "format")) {
        H5Adelete(f, "format");
        hid_t t = H5Tcopy(H5T_C_S1); H5Tset_size(t, strlen(arg) + 1);
        hid_t s = H5Screate(H5S_SCALAR), a = H5Acreate2(f, "format", t, s, H5P_DEFAULT, H5P_DEFAULT);
        H5Awrite(a, t, arg); H5Aclose(a); H5Sclose(s); H5Tclose(t);
    } else if (!strcmp(m, "drop")) {
        if (H5Ldelete(f, arg, H5P_DEFAULT) < 0) return 4;
    } else if (!strcmp(m, "nan")) {
        hid_t d = H5Dopen2(f, arg, H5P_DEFAULT), s = H5Dget_space(d);
        hssize_t n = H5Sget_simple_extent_npoints(s);
        double *v = malloc((size_t)n * sizeof *v);
        H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
        v[n / 2] = NAN;
        H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
        free(v); H5Sclose(s); H5Dclose(d);
    } else if (!strcmp(m, "empty")) {
        empty_set(f, "/particles/grains/position", 2, H5T_IEEE_F64LE);
        empty_set(f, "/particles/grains/velocity", 2, H5T_IEEE_F64LE);
        empty_set(f, "/particles/grains/radius", 1, H5T_IEEE_F64LE);
        empty_set(f, "/particles/grains/omega", 1, H5T_IEEE_F64LE);
        empty_set(f, "/connectivity/contacts", 2, H5T_STD_I32LE);
        empty_set(f, "/contacts/normal_force", 1, H5T_IEEE_F64LE);
        empty_set(f, "/contacts/tangential_force", 1, H5T_IEEE_F64LE);
        empty_set(f, "/contacts/overlap", 1, H5T_IEEE_F64LE);
    } else return 2;
    return H5Fclose(f) < 0 ? 5 : 0;
}
EOF
cat > "$root/shim.c" <<'EOF'
/* LD_PRELOAD shim; JAM_FAULT selects one fault on files named *.tmp.*:
 * kill-write:N (SIGKILL at the N-th write), kill-rename:N (SIGKILL before
 * the N-th rename), enospc-write:N (the N-th and later writes fail with
 * ENOSPC), eio-fsync (fsync fails with EIO). */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>
static long nwrites, nrenames;
static int is_tmp_fd(int fd) {
    char l[64], p[4096];
    snprintf(l, sizeof l, "/proc/self/fd/%d", fd);
    ssize_t n = readlink(l, p, sizeof p - 1);
    if (n <= 0) return 0;
    p[n] = '\0';
    return strstr(p, ".tmp.") != NULL;
}
static long arg(const char *m, const char *key) {
    size_t k = strlen(key);
    return m && strncmp(m, key, k) == 0 ? atol(m + k) : 0;
}
static int write_fault(int fd) {
    const char *m = getenv("JAM_FAULT");
    long n;
    if (!m || !is_tmp_fd(fd)) return 0;
    nwrites++;
    if ((n = arg(m, "kill-write:")) && nwrites >= n) kill(getpid(), SIGKILL);
    if ((n = arg(m, "enospc-write:")) && nwrites >= n) { errno = ENOSPC; return 1; }
    return 0;
}
#define REAL(T, name, args) static T(*real) args; if (!real) real = (T(*) args)dlsym(RTLD_NEXT, name)
ssize_t write(int fd, const void *b, size_t n) {
    REAL(ssize_t, "write", (int, const void *, size_t));
    return write_fault(fd) ? -1 : real(fd, b, n);
}
ssize_t pwrite(int fd, const void *b, size_t n, off_t o) {
    REAL(ssize_t, "pwrite", (int, const void *, size_t, off_t));
    return write_fault(fd) ? -1 : real(fd, b, n, o);
}
ssize_t pwrite64(int fd, const void *b, size_t n, off_t o) {
    REAL(ssize_t, "pwrite64", (int, const void *, size_t, off_t));
    return write_fault(fd) ? -1 : real(fd, b, n, o);
}
int fsync(int fd) {
    REAL(int, "fsync", (int));
    const char *m = getenv("JAM_FAULT");
    if (m && !strcmp(m, "eio-fsync") && is_tmp_fd(fd)) { errno = EIO; return -1; }
    return real(fd);
}
int rename(const char *a, const char *b) {
    REAL(int, "rename", (const char *, const char *));
    const char *m = getenv("JAM_FAULT");
    long n;
    if (m && strstr(a, ".tmp.") && (n = arg(m, "kill-rename:")) && ++nrenames >= n)
        kill(getpid(), SIGKILL);
    return real(a, b);
}
EOF
  if cc -O1 -o "$root/mkh5" "$root/mkh5.c" $(pkg-config --cflags --libs hdf5) -lm 2> "$root/cc.err" &&
     cc -O1 -shared -fPIC -o "$root/shim.so" "$root/shim.c" -ldl 2>> "$root/cc.err"; then
    have_cc=1
  else
    echo "note: helpers did not build (cat below); HDF5-damage and shim cases skipped"; cat "$root/cc.err"
  fi
else
  echo "note: no cc or hdf5 pkg-config: HDF5-damage and shim cases skipped"
fi

# expect TOOL NAME CODE MESSAGE FINAL ARGS...: exit CODE, MESSAGE on stderr,
# FINAL (a path) absent, and no temporary anywhere under $OUT
# (K=known before it: a known defect)
expect() {
  local tool=$1 name=$2 code=$3 msg=$4 final=$5 c=${K:-check}; shift 5
  "$tool" "$@" > "$root/stdout" 2> "$root/stderr"; local rc=$?
  $c "$name: exit $code" "[ $rc -eq $code ] || { echo \"  got $rc: \$(head -c 300 $root/stderr)\"; false; }"
  $c "$name: message" "grep -qF -- \"$msg\" \"$root/stderr\" || { echo \"  stderr: \$(head -c 300 $root/stderr)\"; false; }"
  $c "$name: nothing under the final name, no temporary" \
    "[ ! -e \"$final\" ] && [ -z \"\$(find \"$OUT\" -name '*.tmp.*' | head -1)\" ]"
  rm -rf "$OUT"/* 2>/dev/null
}
sim_from() { local name=$1 code=$2 msg=$3; shift 3
  expect "$SIM" "jam_simulate --from $name" "$code" "$msg" "$OUT/p.h5" --scene "$TINY" "$@" -o "$OUT/p.h5" --quiet; }
ext() { local name=$1 code=$2 msg=$3 in=$4; shift 4
  expect "$EXT" "jam_extract $name" "$code" "$msg" "$OUT/s.h5" "$in" -o "$OUT/s.h5" --tsv "$OUT/s.tsv" "$@"
  ${K:-check} "jam_extract $name: no table either" '[ ! -e "$OUT/s.tsv" ]'; }

# ---- a good packing and a good scene to damage ----
"$SIM" --scene "$TINY" --mu 0.01 --p 1e-3 --realization 0 -o "$root/in/good.h5" --quiet
check "reference packing (tiny, mu 0.01, p 1e-3)" '[ $? -eq 0 ] && [ -s "$root/in/good.h5" ]'
GOOD=$root/in/good.h5

# ---- scene files ----
scene() { printf "$2" > "$root/in/$1.scene"; }
run=(--mu 0.1 --p 1e-3 --realization 0 -o "$OUT/p.h5" --quiet)
scenecase() { local name=$1 msg=$2
  expect "$SIM" "scene $name" 3 "$msg" "$OUT/p.h5" --scene "$root/in/$name.scene" "${run[@]}"; }
head -c 3000 "$GOOD" > "$root/in/garbage.scene"
scenecase garbage "garbage.scene:"
scene nul 'n = 6\0004\n'
scenecase nul "nul.scene:1:"
scene overflow 'n = 64\nk_n = 1e400\n'
scenecase overflow "key 'k_n': '1e400' is not a number"
scene nan 'mu_list = 0.1 nan\n'
scenecase nan "value 'nan' is not a number"
scene junk 'n = 64abc\n'
scenecase junk "key 'n': '64abc' is not a number"
scene novalue 'n =\n'
scenecase novalue "novalue.scene:1: empty key or value"
{ printf 'n = 64\n# '; head -c 9000 /dev/zero | tr '\0' x; printf '\n'; } > "$root/in/long.scene"
scenecase long "long.scene:2: line too long"
scene repeat 'p_list = 1e-3 2e-3 1e-3\n'
scenecase repeat "value '1e-3' repeated"
scene phi 'phi_init = 0.5\nphi_guess = 0.4\n'
scenecase phi "phi_init 0.5 must be below phi_guess 0.4"
scene hugen 'n = 99999999999\n'
scenecase hugen "key 'n': 99999999999 is out of range"
mkdir -p "$root/in/dir.scene"
expect "$SIM" "scene is a directory" 4 "dir.scene" "$OUT/p.h5" --scene "$root/in/dir.scene" "${run[@]}"

# ---- HDF5 inputs to both tools ----
: > "$root/in/empty.h5"
sim_from "an empty file" 3 "empty.h5: not an HDF5 file" --from "$root/in/empty.h5" --evaluate
ext "an empty file" 3 "empty.h5: not an HDF5 file" "$root/in/empty.h5"
ext "a directory" 3 "dir.h5" "$(mkdir -p "$root/in/dir.h5"; echo "$root/in/dir.h5")"
if [ $have_cc = 1 ]; then
  M=$root/mkh5
  $M version "$GOOD" "$root/in/v3.h5" 3
  sim_from "format version 3" 3 "jam-packing format version 3 is not supported (this code reads 2)" --from "$root/in/v3.h5" --evaluate
  ext "format version 3" 3 "jam-packing format version 3 is not supported (this code reads 2)" "$root/in/v3.h5"
  # a file of before the checksums (version 1) is refused, not read unchecked
  $M version "$GOOD" "$root/in/v1.h5" 1
  ext "format version 1" 3 "v1.h5: jam-packing format version 1 is older than this code reads (2): make the file again" "$root/in/v1.h5"
  $M format "$GOOD" "$root/in/ck.h5" jam-checkpoint
  sim_from "another format" 3 "format is 'jam-checkpoint', expected 'jam-packing'" --from "$root/in/ck.h5" --evaluate
  ext "another format" 3 "format is 'jam-checkpoint', expected 'jam-packing'" "$root/in/ck.h5"
  $M drop "$GOOD" "$root/in/norad.h5" /particles/grains/radius
  sim_from "a dataset missing" 3 "dataset /particles/grains/radius missing" --from "$root/in/norad.h5" --evaluate
  ext "a dataset missing" 3 "dataset /particles/grains/radius missing" "$root/in/norad.h5"
  $M nan "$GOOD" "$root/in/nanv.h5" /particles/grains/velocity
  sim_from "a NaN velocity" 3 "nanv.h5: /particles/grains/velocity has a non-finite value" --from "$root/in/nanv.h5" --evaluate
  $M nan "$GOOD" "$root/in/nanf.h5" /contacts/normal_force
  ext "a NaN contact force" 3 "nanf.h5: /contacts/normal_force has a non-finite value" "$root/in/nanf.h5"
  $M nan "$GOOD" "$root/in/nanx.h5" /particles/grains/position
  sim_from "a NaN position" 3 "nanx.h5: /particles/grains/position has a non-finite value" --from "$root/in/nanx.h5" --evaluate
  $M empty "$GOOD" "$root/in/none.h5"
  sim_from "no grains (--p 1e-3)" 3 "none.h5: 0 grains" --from "$root/in/none.h5" --p 1e-3 --evaluate
  sim_from "no grains (--steps 10)" 3 "none.h5: 0 grains" --from "$root/in/none.h5" --steps 10
  ext "no grains" 3 "packing has no particles" "$root/in/none.h5"
fi
# cut at every quarter (and one byte short): refused by both tools
size=$(stat -c %s "$GOOD")
for len in 1 $((size / 4)) $((size / 2)) $((size * 3 / 4)) $((size - 1)); do
  head -c $len "$GOOD" > "$root/in/t$len.h5"
  sim_from "a packing cut to $len of $size bytes" 3 "t$len.h5:" --from "$root/in/t$len.h5" --evaluate
  ext "a packing cut to $len of $size bytes" 3 "t$len.h5:" "$root/in/t$len.h5"
done
# metadata overwritten at several offsets: refused (exit 3) or, where only
# raw numbers were hit, read as they are (exit 0) — never a crash
size=$(stat -c %s "$GOOD")
for off in 0 64 200 800 1500 2400 4000 $((size / 2)) $((size - 600)); do
  cp "$GOOD" "$root/in/c$off.h5"
  head -c 48 /dev/zero | tr '\0' '\252' | dd of="$root/in/c$off.h5" bs=1 seek=$off conv=notrunc status=none
  "$EXT" "$root/in/c$off.h5" -o "$OUT/s.h5" > /dev/null 2> "$root/stderr"; rc=$?
  check "jam_extract on a file corrupt at byte $off: exit 0 or 3 (got $rc)" \
    "{ [ $rc -eq 3 ] && [ ! -e $OUT/s.h5 ] && grep -q 'c$off.h5' $root/stderr; } || [ $rc -eq 0 ]"
  "$SIM" --scene "$TINY" --from "$root/in/c$off.h5" --evaluate -o "$OUT/p.h5" --quiet > /dev/null 2> "$root/stderr"; rc=$?
  check "jam_simulate --from a file corrupt at byte $off: exit 0, 3 or 5 (got $rc)" \
    "{ [ $rc -eq 3 ] || [ $rc -eq 5 ]; } && [ ! -e $OUT/p.h5 ] || [ $rc -eq 0 ]"
  check "... no temporary left" '[ -z "$(find "$OUT" -name "*.tmp.*" | head -1)" ]'
  rm -rf "$OUT"/*
done

# ---- text configurations with non-finite numbers ----
printf '# L = inf\n1 1 0.5\n3 3 0.5\n5 5 0.5\n' > "$root/in/infbox.txt"
sim_from "a text box L = inf" 3 "no '# ... L = <box>' header line" --from "$root/in/infbox.txt" --evaluate
printf '# L = 10\n1 1 inf\n3 3 0.5\n5 5 0.5\n' > "$root/in/infr.txt"
sim_from "a text radius inf" 3 "infr.txt:2: expected 'x y radius' with radius > 0" --from "$root/in/infr.txt" --evaluate
printf '# L = 10\n1 1 0.5\n3 3 0.5\n5 5 0.5\n' > "$root/in/ok.txt"
printf '0 0\nnan 0\n0 0\n' > "$root/in/nan.vel"
sim_from "a velocity nan" 3 "nan.vel:2: expected 'vx vy'" --from "$root/in/ok.txt" --vel "$root/in/nan.vel" --evaluate
printf '0 0\n0 -inf\n0 0\n' > "$root/in/inf.vel"
sim_from "a velocity -inf" 3 "inf.vel:2: expected 'vx vy'" --from "$root/in/ok.txt" --vel "$root/in/inf.vel" --steps 10

# ---- outputs that cannot be written ----
mkdir -p "$OUT/isdir.h5"
"$SIM" --scene "$TINY" --mu 0.01 --p 1e-3 -o "$OUT/isdir.h5" --quiet 2> "$root/stderr"; rc=$?
check "-o names a directory: exit 4, rename refused" '[ $rc -eq 4 ] && grep -q "rename failed" "$root/stderr"'
check "... the directory untouched, no temporary" '[ -d "$OUT/isdir.h5" ] && [ -z "$(ls -A "$OUT/isdir.h5")" ] && [ -z "$(find "$OUT" -name "*.tmp.*")" ]'
rm -rf "$OUT"/*
long=$OUT/$(head -c 4190 /dev/zero | tr '\0' a).h5
# (the message is cut at 1 KiB, so it ends before "path too long")
expect "$SIM" "-o longer than its temporary name allows" 3 "[atomic_file.c:" "$long" --scene "$TINY" --mu 0.01 --p 1e-3 -o "$long" --quiet

# full disk: a real one if we may mount, else a file-size limit
full=
if [ "${FULL_DISK:-tmpfs}" = tmpfs ] && [ "$(id -u)" = 0 ] && mkdir -p "$root/mnt" &&
   mount -t tmpfs -o size=16k tmpfs "$root/mnt" 2>/dev/null; then
  mnt=$root/mnt full=tmpfs
  echo "note: full disk = a 16 KiB tmpfs"
else
  full=ulimit
  echo "note: full disk = ulimit -f 8 (SIGXFSZ ignored)"
fi
# on_full CMD...: run CMD on the full disk (in a subshell for the ulimit)
on_full() {
  if [ $full = tmpfs ]; then "$@"
  else ( ulimit -f 8; trap '' XFSZ; "$@" ); fi
}
FD=${mnt:-$OUT}
on_full "$SIM" --scene "$TINY" --mu 0.01 --p 1e-3 -o "$FD/p.h5" --quiet 2> "$root/stderr"; rc=$?
check "full disk, packing: exit 4 (got $rc)" '[ $rc -eq 4 ]'
check "full disk, packing: says so" 'grep -q "p.h5: close failed (disk full?)" "$root/stderr"'
check "full disk, packing: nothing under the final name, no temporary" '[ ! -e "$FD/p.h5" ] && [ -z "$(ls -A "$FD")" ]'
rm -rf "$FD"/*
on_full "$EXT" "$GOOD" -o "$FD/s.h5" --tsv "$FD/s.tsv" 2> "$root/stderr"; rc=$?
check "full disk, statistics: exit 4 (got $rc)" '[ $rc -eq 4 ] && grep -q "disk full" "$root/stderr"'
check "full disk, statistics: no .h5, no .tsv, no temporary" '[ -z "$(ls -A "$FD")" ]'
rm -rf "$FD"/*
printf 'n = 64\nhold_steps = 500\ntol_force = 1e-4\ncheckpoint_every = 1000\n' > "$root/in/ck.scene"
on_full "$SIM" --scene "$root/in/ck.scene" --mu 0.01 --p 1e-3 -o "$OUT/p.h5" --checkpoint "$FD/p.ck" --quiet 2> "$root/stderr"; rc=$?
check "full disk, checkpoint: exit 4 (got $rc), says so" '[ $rc -eq 4 ] && grep -Eq "p.ck(.tmp.[0-9]+)?: (close failed .disk full|cannot create checkpoint)" "$root/stderr"'
check "full disk, checkpoint: no packing; the last whole checkpoint kept, if any" '[ ! -e "$OUT/p.h5" ] && [ -z "$(ls -A "$FD" | grep -vx p.ck | grep -v "^p.ck.tmp.")" ]'
check "full disk, checkpoint: no temporary left" '[ -z "$(find "$FD" -name "*.tmp.*")" ]'
if [ -e "$FD/p.ck" ]; then
  "$SIM" --scene "$root/in/ck.scene" --mu 0.01 --p 1e-3 -o "$root/ckref.h5" --quiet
  cp "$FD/p.ck" "$OUT/p.ck"
  "$SIM" --scene "$root/in/ck.scene" --mu 0.01 --p 1e-3 -o "$OUT/p.h5" --checkpoint "$OUT/p.ck" --quiet 2> "$root/stderr"; rc=$?
  check "... with space again it resumes from that checkpoint: exit 0, undisturbed bytes" \
    '[ $rc -eq 0 ] && ! grep -q "ignoring checkpoint" "$root/stderr" && cmp -s "$root/ckref.h5" "$OUT/p.h5"'
fi
rm -rf "$FD"/* "$OUT"/*

if [ $have_cc = 1 ]; then
  fault() { JAM_FAULT=$1 LD_PRELOAD=$root/shim.so "${@:2}"; }
  for f in enospc-write:1 enospc-write:3 eio-fsync; do
    fault $f "$SIM" --scene "$TINY" --mu 0.01 --p 1e-3 -o "$OUT/p.h5" --quiet 2> "$root/stderr"; rc=$?
    check "injected $f, packing: exit 4 (got $rc), nothing left" \
      '[ $rc -eq 4 ] && [ -z "$(ls -A "$OUT")" ] || { head -c 300 "$root/stderr"; ls "$OUT"; false; }'
    rm -rf "$OUT"/*
    fault $f "$EXT" "$GOOD" -o "$OUT/s.h5" --tsv "$OUT/s.tsv" 2> "$root/stderr"; rc=$?
    check "injected $f, statistics: exit 4 (got $rc), nothing left" \
      '[ $rc -eq 4 ] && [ -z "$(ls -A "$OUT")" ]'
    rm -rf "$OUT"/*
  done

  # ---- SIGKILL inside a write ----
  "$SIM" --scene "$TINY" --mu 0.01 --p 1e-3 -o "$root/ref.h5" --quiet
  for f in kill-write:1 kill-write:6 kill-rename:1; do
    fault $f "$SIM" --scene "$TINY" --mu 0.01 --p 1e-3 -o "$OUT/p.h5" --quiet 2> /dev/null; rc=$?
    left=$(ls -A "$OUT")
    check "SIGKILL at $f: killed (137), no p.h5, only p.h5.tmp.<pid> left" \
      "[ $rc -eq 137 ] && [ ! -e $OUT/p.h5 ] && printf '%s\n' $left | grep -Eqx 'p\.h5\.tmp\.[0-9]+' && [ \$(printf '%s\n' $left | wc -l) -eq 1 ]"
    "$SIM" --scene "$TINY" --mu 0.01 --p 1e-3 -o "$OUT/p.h5" --quiet
    check "... the rerun gives the undisturbed bytes" 'cmp -s "$root/ref.h5" "$OUT/p.h5"'
    rm -rf "$OUT"/*
  done
  # s.h5 is the Make target of jam_extract; its table is committed first,
  # so a kill in between never leaves a target without its table
  fault kill-rename:2 "$EXT" "$GOOD" -o "$OUT/s.h5" --tsv "$OUT/s.tsv" 2> /dev/null; rc=$?
  check "jam_extract SIGKILL before its 2nd rename: killed (137)" '[ $rc -eq 137 ]'
  check "... the target s.h5 does not appear before its table s.tsv" '[ ! -e "$OUT/s.h5" ] && [ -e "$OUT/s.tsv" ]'
  rm -rf "$OUT"/*

  # SIGKILL inside a checkpoint write: the previous checkpoint stays whole
  [ -s "$root/ckref.h5" ] || "$SIM" --scene "$root/in/ck.scene" --mu 0.01 --p 1e-3 -o "$root/ckref.h5" --quiet
  for n in 40 230 500; do
    fault kill-write:$n "$SIM" --scene "$root/in/ck.scene" --mu 0.01 --p 1e-3 -o "$OUT/p.h5" \
        --checkpoint "$OUT/p.ck" --event-log "$OUT/ev.jsonl" --quiet 2> /dev/null; rc=$?
    nck=$(grep -c '"event":"checkpoint"' "$OUT/ev.jsonl" 2>/dev/null)
    check "SIGKILL at temp write $n ($nck checkpoints before): no packing, a checkpoint or none" \
      '[ $rc -eq 137 ] && [ ! -e "$OUT/p.h5" ] && { [ "${nck:-0}" -eq 0 ] || [ -s "$OUT/p.ck" ]; }'
    "$SIM" --scene "$root/in/ck.scene" --mu 0.01 --p 1e-3 -o "$OUT/p.h5" --checkpoint "$OUT/p.ck" \
        --event-log "$OUT/ev.jsonl" --quiet 2> "$root/stderr"; rc=$?
    check "... resumed (no warning), exit 0, undisturbed bytes" \
      '[ $rc -eq 0 ] && ! grep -q "ignoring checkpoint" "$root/stderr" && cmp -s "$root/ckref.h5" "$OUT/p.h5"'
    rm -rf "$OUT"/*
  done
fi

# ---- SIGINT without a checkpoint ----
printf 'n = 400\nhold_steps = 5000\ntol_force = 1e-6\n' > "$root/in/slow.scene"
"$SIM" --scene "$root/in/slow.scene" --mu 0.5 --p 1e-5 -o "$OUT/p.h5" --event-log "$OUT/ev.jsonl" --quiet 2> "$root/stderr" &
pid=$!
for k in $(seq 300); do grep -q '"event":"start"' "$OUT/ev.jsonl" 2>/dev/null && break; sleep 0.01; done
sleep 0.2; kill -INT $pid; wait $pid; rc=$?
check "SIGINT, no --checkpoint: exit 7, says so" '[ $rc -eq 7 ] && grep -q "interrupted by signal 2 at step" "$root/stderr"'
check "... nothing written but the event log" '[ "$(ls -A "$OUT")" = ev.jsonl ]'

finish faults ", $known known"
