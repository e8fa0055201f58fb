# Durable outputs (issue 13): every output reaches the disk before its name, and its name
# before the program goes on. Under strace: the temporary file is fsynced, renamed onto the
# final name, then the folder is fsynced. Checked for a written file (a recording), a streamed
# one (an MP4) and a run's checkpoint; paths with a comma and a space.
source "$(dirname "$0")/lib.sh"
command -v strace >/dev/null || fail "strace is missing (tools/bootstrap.sh installs it)"
if ! strace -f -qq -o /dev/null true 2>/dev/null; then
  echo "test_durability: SKIPPED (strace cannot trace here: ptrace is not permitted)"
  exit 77 # CTest's SKIP_RETURN_CODE: reported as skipped, never as passed
fi
export LP_NUM_THREADS=2
FLAPPER="$CREATURES/medium/flapper.json"
mkdir -p "out, here"

traced() {  # traced CMD...: runs CMD under strace into trace.txt, expecting exit 0
  # (LeakSanitizer cannot run under ptrace: off for these runs of a sanitizer build.)
  ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" strace -f -qq -e trace=openat,fsync,rename,renameat,renameat2 -o trace.txt "$@" >out.txt 2>err.txt \
    || { cat err.txt; fail "failed under strace: $*"; }
}

# durable FINAL: the trace shows fsync(temp) < rename(temp, FINAL) < fsync(FINAL's folder).
durable() {
  $PY - "$1" <<'PY' || fail "$1 is not written durably (trace.txt above)"
import os, re, sys
final = sys.argv[1]
folder = os.path.dirname(final) or "."
fds, synced, renames, pending = {}, set(), 0, False
for line in open("trace.txt"):
    line = re.sub(r"^\d+\s+", "", line)
    m = re.match(r'openat\(AT_FDCWD, "(.*)", [^)]*\)\s+= (\d+)', line)
    if m:
        fds[m.group(2)] = m.group(1)
        continue
    m = re.match(r"fsync\((\d+)\)\s+= 0", line)
    if m:
        path = fds.get(m.group(1), "")
        synced.add(path)
        if pending and path == folder:
            pending = False
        continue
    m = re.match(r'rename(?:at2?)?\((?:AT_FDCWD, )?"(.*)", (?:AT_FDCWD, )?"(.*)"', line)
    if m and m.group(2) == final:
        if m.group(1) not in synced:
            print(f"renamed {m.group(1)} before it was fsynced"); sys.exit(1)
        if pending:
            print(f"{folder} not fsynced between two renames onto {final}"); sys.exit(1)
        renames += 1
        pending = True
if renames == 0:
    print(f"no rename onto {final}"); sys.exit(1)
if pending:
    print(f"{folder} not fsynced after the last rename"); sys.exit(1)
PY
}

traced "$FLYER" simulate "$FLAPPER" --seconds 0.5 --out "out, here/f.rec"
durable "out, here/f.rec"
traced "$FLYER" render "out, here/f.rec" --width 64 --height 48 --fps 10 --out "out, here/f.mp4"
durable "out, here/f.mp4"
traced "$FLYER" evolve --species medium --grid 5x5 --generations 1 --eval-seconds 0.5 --seed 1 \
  --threads 1 --out "out, here/run"
durable "out, here/run/checkpoint.json"
durable "out, here/run/stats.csv"
echo "ok"
