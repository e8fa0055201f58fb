source "$(dirname "$0")/lib.sh"
# The MPI evaluator on loopback: one master and two workers.
if ! "$FLYER" evolve --help | grep -q -- "--evaluator"; then fail "no --evaluator option"; fi
command -v mpirun >/dev/null || fail "mpirun is missing (tools/bootstrap.sh installs openmpi-bin)"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
# In an AddressSanitizer build (tools/test.sh --sanitize sets ASAN_OPTIONS) the ranks' leak
# check is off: OpenMPI leaves about 120 KB per rank in components it dlopens and unloads at
# MPI_Finalize, whose stacks end in "<unknown module>" and so cannot be suppressed by name
# (OpenMPI 4.1.4 has no parameter to keep them loaded). Address and UB checks stay on, and
# the rest of the suite checks our code for leaks.
if [ -n "${ASAN_OPTIONS:-}" ]; then export ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0"; fi
args=(--species medium --population 25 --generations 5 --eval-seconds 2 --seed 11)

digest() {
  cut -d, -f1-13,15- "$1/stats.csv" >"$1.stats"
  $PY - "$1" <<'PY' >"$1.state"
import json, sys
print(json.dumps(json.load(open(sys.argv[1] + "/checkpoint.json"))["population"], sort_keys=True))
print(json.dumps(json.load(open(sys.argv[1] + "/hall_of_fame.json")), sort_keys=True))
PY
}
expect_status 0 timeout 300 mpirun -np 3 "$FLYER" evolve "${args[@]}" --evaluator mpi --out mpi
expect_status 0 "$FLYER" evolve "${args[@]}" --threads 2 --out t2
# (--threads 1 against 2 and 4: Evolution.SameSeedSameRunWithOneTwoAndFourThreads.)
for d in mpi t2; do digest $d; done
cmp -s mpi.stats t2.stats || fail "stats differ between mpirun -np 3 and --threads 2"
cmp -s mpi.state t2.state || fail "population or hall of fame differ (mpi, threads 2)"
grep -q '"evaluator": "mpi:3 ranks"' mpi/config.json || fail "config.json does not name the evaluator"

# A worker killed mid-run ends the run within seconds, non-zero; resuming finishes it as the
# uninterrupted run (t2) did. The MPI path's one resume test; soak.kill_resume is the threads'.
long=("${args[@]}")
start=$(date +%s)
timeout 120 mpirun -np 3 "$FLYER" evolve "${long[@]}" --evaluator mpi --out killed >killed.log 2>&1 &
job=$!
victim=""
for i in $(seq 1 100); do
  for p in $(pgrep -f -- "--out killed" || true); do
    if tr '\0' '\n' <"/proc/$p/environ" 2>/dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=1'; then victim=$p; fi
  done
  [ -n "$victim" ] && [ -s killed/stats.csv ] && break
  sleep 0.1
done
[ -n "$victim" ] || fail "found no worker to kill"
kill -9 "$victim"
wait "$job"
code=$?
elapsed=$(( $(date +%s) - start ))
[ "$code" -ne 0 ] || fail "the run exited 0 after losing a worker"
[ "$code" -ne 124 ] || fail "the run hung after losing a worker"
[ "$elapsed" -lt 60 ] || fail "the run took $elapsed s to notice the lost worker"
at=$(json_get killed/checkpoint.json 'j["generation"]')
[ "$at" -lt 5 ] || fail "the worker was killed after the last generation ($at)"
expect_status 0 "$FLYER" evolve --resume killed --threads 2
digest killed
cmp -s t2.stats killed.stats || fail "the resumed run's stats differ from the uninterrupted run's"
cmp -s t2.state killed.state || fail "the resumed run's population or hall of fame differ"

# rank_pid RANK OUT JOB: waits until the run into OUT has saved a generation, then prints the
# pid of its rank RANK among the ranks of JOB (timeout -> mpirun -> ranks; empty if none).
rank_pid() {
  local found=""
  for i in $(seq 1 150); do
    for m in $(pgrep -P "$3" || true); do
      for p in $(pgrep -P "$m" || true); do
        if tr '\0' '\n' <"/proc/$p/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$1"; then found=$p; fi
      done
    done
    [ -n "$found" ] && [ -s "$2/stats.csv" ] && break
    sleep 0.1
  done
  echo "$found"
}
# ranks_left OUT: how many processes of the run into OUT are still there.
ranks_left() {
  sleep 1
  pgrep -f -- "--out $1" | wc -l
}

# A hung worker (stopped, SIGSTOP) ends the run after FLYER_MPI_TIMEOUT (3 s here: an
# evaluation of these 2 s flights takes a fraction of a second) with one line saying so, exit
# 1, and no process of the run is left.
start=$(date +%s)
FLYER_MPI_TIMEOUT=3 timeout 120 mpirun -np 3 "$FLYER" evolve "${long[@]}" --evaluator mpi --out hung \
  >hung.log 2>&1 &
job=$!
victim=$(rank_pid 1 hung "$job")
[ -n "$victim" ] || fail "found no worker to stop"
kill -STOP "$victim"
wait "$job"
code=$?
elapsed=$(( $(date +%s) - start ))
[ "$code" -eq 1 ] || { cat hung.log; ps -o pid,stat,cmd -p "$victim"; fail "a hung worker: exit $code, expected 1"; }
[ "$elapsed" -lt 60 ] || fail "a hung worker: the run took $elapsed s to give up"
# Stopped mid-batch, the master waits for a result; stopped between batches, it waits for
# the worker to take its next one. Either way it names the 3 s.
contains hung.log "for 3 s (a worker was lost?)"
[ "$(ranks_left hung)" = 0 ] || fail "a hung worker: processes of the run are left"

# A worker that stops itself after greeting the master (FLYER_MPI_FAULT): the master's first
# message to it, larger than OpenMPI's eager limit, waits for a receive that never comes.
start=$(date +%s)
expect_status 1 env FLYER_MPI_FAULT=stop:1 FLYER_MPI_TIMEOUT=2 timeout 60 \
  mpirun -np 3 "$FLYER" evolve "${long[@]}" --evaluator mpi --out idle
elapsed=$(( $(date +%s) - start ))
[ "$elapsed" -lt 30 ] || fail "a worker stopped before its first batch: the run took $elapsed s"
contains err.txt "MPI: rank 1 took no work for 2 s (a worker was lost?)"
[ "$(ranks_left idle)" = 0 ] || fail "a worker stopped before its first batch: processes are left"

# An error raised on a worker ends the run, exit 1, with a line naming the rank and the error.
expect_status 1 env FLYER_MPI_FAULT=fail:2 timeout 60 \
  mpirun -np 3 "$FLYER" evolve "${long[@]}" --evaluator mpi --out failing
contains err.txt "flyer evolve: rank 2: injected fault (FLYER_MPI_FAULT)"
[ "$(ranks_left failing)" = 0 ] || fail "a failing worker: processes of the run are left"

# The master killed: every worker ends within seconds, and mpirun says which rank died.
timeout 120 mpirun -np 3 "$FLYER" evolve "${long[@]}" --evaluator mpi --out headless >headless.log 2>&1 &
job=$!
master=$(rank_pid 0 headless "$job")
[ -n "$master" ] || fail "found no master to kill"
kill -9 "$master"
wait "$job"
code=$?
[ "$code" -ne 0 ] && [ "$code" -ne 124 ] || fail "the master killed: exit $code"
contains headless.log "rank 0"
[ "$(ranks_left headless)" = 0 ] || fail "the master killed: workers are left"

# Bad input: MPI without mpirun.
expect_one_line_error "$FLYER" evolve "${args[@]}" --evaluator mpi --out alone
contains err.txt "mpirun"
[ -e alone ] && fail "a refused run left a directory"
expect_one_line_error "$FLYER" evolve "${args[@]}" --evaluator cloud --out x
echo ok

# Bad input found by the master under mpirun: every rank ends, exit 2, with the line.
expect_status 2 timeout 60 mpirun -np 3 "$FLYER" evolve --resume no-such-run --evaluator mpi
contains err.txt "flyer evolve: no-such-run/config.json: cannot open"
sleep 1
[ "$(pgrep -f -- "--resume no-such-run" | wc -l)" = 0 ] || fail "bad input under mpirun: processes of the run are left"
