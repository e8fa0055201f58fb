#!/usr/bin/env bash
# mpirun -np 3 against --threads 2, the master's cost per evaluation, and a model of the
# speed-up at 16, 64 and 256 ranks; writes the "mpi" section of docs/PERFORMANCE.md.
#   bench/mpi_bench.sh RUN_DIR...   (run directories, one per species)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build="${FLYER_BUILD_DIR:-build}"
cmake --build "$build" --target bench_mpi bench_evolve -j "$(nproc)" >/dev/null
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
results=$(mktemp)
for run in "$@"; do
  mpirun -np 3 "$build/bench/bench_mpi" "$run" 100 >>"$results"
  "$build/bench/bench_evolve" "$run" 2 100 | sed 's/^/THREADS /' >>"$results"
done
python3 - "$results" "$(bench/machine.sh)" <<'PY' | python3 bench/perf_doc.py mpi docs/PERFORMANCE.md
import heapq, json, statistics, sys
mpi, threads = {}, {}
for line in open(sys.argv[1]):
    if line.startswith("THREADS "):
        j = json.loads(line[8:]); threads[j["species"]] = j
    else:
        j = json.loads(line); mpi[j["species"]] = j
print("## MPI evaluation (issue 6)\n")
print(f"Machine: {sys.argv[2]}. `bench/mpi_bench.sh` on the runs of docs/RESULTS.md, OpenMPI on")
print("loopback: 100 evaluations of each run's final population (best of three passes) by")
print("`mpirun -np 3` (a master and two single-threaded workers) and by `--threads 2`.\n")
print("| species | evals/s, mpirun -np 3 | evals/s, --threads 2 | ratio | master per evaluation |")
print("|---|---|---|---|---|")
for s in ("small", "medium", "heavy"):
    if s in mpi:
        m, t = mpi[s], threads[s]
        print(f"| {s} | {m['evals_per_s']:.2f} | {t['evals_per_s']:.2f} | {m['evals_per_s'] / t['evals_per_s']:.2f}x | "
              f"{1e6 * m['master_s_per_eval']:.0f} µs |")
print()
print("Model of one generation of the article's setting (400 creatures, 200 evaluations per")
print("generation) on R ranks. The master first runs the GA's own work for the generation")
print("(measured by bench_evolve on a 20 x 20 grid, 200 matings: `GA`), then hands the 200")
print("evaluations out one at a time to R - 1 workers; every evaluation costs the master the")
print("time above, one after the other, and the generation ends with the last result (its")
print("barrier). Evaluation times are each run's measured ones, in the population's order.\n")
print("| species | mean eval (s) | longest (s) | GA (ms) | 16 ranks | 64 ranks | 256 ranks | any number |")
print("|---|---|---|---|---|---|---|---|")
for s in ("small", "medium", "heavy"):
    if s not in mpi:
        continue
    d = mpi[s]["durations_s"]
    master = mpi[s]["master_s_per_eval"]
    ga = threads[s]["article_ga_s"]
    work = [d[i % len(d)] for i in range(200)]
    one_worker = ga + sum(work)
    def generation(ranks):
        free = 0.0  # the master's clock: it serves one message at a time
        done = []
        for w in work[: ranks - 1]:
            free += master
            heapq.heappush(done, free + w)
        for w in work[ranks - 1:]:
            free = max(free, heapq.heappop(done)) + master
            heapq.heappush(done, free + w)
        return ga + max(done)
    cells = [f"{one_worker / generation(r):.1f}x" for r in (16, 64, 256)]
    print(f"| {s} | {statistics.mean(d):.3f} | {max(d):.3f} | {1e3 * ga:.1f} | " + " | ".join(cells) +
          f" | {one_worker / generation(len(work) + 1):.0f}x |")
print()
print("Speed-up is against one worker without a master. `any number` is the limit with a worker")
print("for every evaluation: the generation then lasts the GA's work plus its slowest creature (a")
print("full 45 s flight) plus the master's dispatch. With 200 evaluations per generation the")
print("speed-up grows almost in proportion up to 16 ranks, reaches two thirds to three quarters of")
print("the ideal at 64, and past about 200 ranks extra workers get no work at all.")
PY
rm -f "$results"
sed -n '/<!-- mpi begin -->/,/<!-- mpi end -->/p' docs/PERFORMANCE.md
