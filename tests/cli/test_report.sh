source "$(dirname "$0")/lib.sh"
# flyer report: a static site of two small runs that opens in headless Chromium from file://
# with every image and video loading, no console error, no network request, and a 3D viewer
# whose canvas is not blank and changes along the slider; a second run writes nothing.
export LP_NUM_THREADS=2
modules="$ROOT/tools/npm/node_modules"
[ -d "$modules/playwright-core" ] || fail "no playwright-core: run tools/bootstrap.sh"
command -v chromium >/dev/null || fail "no chromium: run tools/bootstrap.sh"
expect_status 0 "$FLYER" evolve --species medium --population 25 --generations 2 --eval-seconds 5 \
  --seed 3 --threads 2 --out runA
expect_status 0 "$FLYER" evolve --species small --population 25 --generations 1 --eval-seconds 5 \
  --seed 3 --threads 2 --out runB
expect_status 0 "$FLYER" report --runs runA runB --out rep --top 1 --seconds 2 --threads 2
contains out.txt "rep/index.html: 2 creatures (2 rendered, 0 up to date)"
for f in index.html run-runA.html run-runB.html creature-runA-M1.html creature-runB-S1.html \
         three/three.min.js three/OrbitControls.js viewer.js report.css \
         charts/runA/fig14_fitness.png media/runA-M1.flight.js media/runA-M1.mp4; do
  [ -s "rep/$f" ] || fail "rep/$f missing"
done
node "$ROOT/tests/cli/report_check.js" "$modules" rep >check.json 2>check.err || fail "report_check: $(cat check.err)"
$PY - <<'PY' || fail "the report in Chromium: $(head -c 2000 check.json)"
import json
d = json.load(open("check.json"))
assert d["console_errors"] == [], d["console_errors"]
assert d["network"] == [], d["network"]
pages = d["pages"]
assert len(pages) == 5, sorted(pages)
for name, p in pages.items():
    bad = [i["src"] for i in p["images"] if not i["ok"]]
    assert not bad, (name, bad)
    for v in p["videos"]:
        assert not v.get("error") and v["duration"] > 0 and (v["width"], v["height"]) == (1280, 720), (name, v)
    if name.startswith("creature-"):
        assert len(p["videos"]) == 1 and len(p["images"]) == 2, (name, p)
        viewer = p["viewer"]
        assert viewer["first"]["colours"] > 50 and viewer["middle"]["colours"] > 50, (name, viewer)
        assert viewer["middle"]["frame"] > 0 and viewer["differs"], (name, viewer)
        play = viewer["play"]
        assert [play[k]["label"] for k in ("paused", "playing", "stopped")] == ["Play", "Pause", "Play"], (name, play)
        assert play["playing"]["frame"] != play["paused"]["frame"], ("play did not move", name, play)
        assert play["later"] == play["stopped"]["frame"], ("pause did not stop", name, play)
print("report ok:", len(pages), "pages")
PY
grep -q "Table 3" rep/run-runA.html || fail "no Table 3 on the run page"
grep -q "strouhal\|St = fA/U" rep/creature-runA-M1.html || fail "no Strouhal number on the creature page"
grep -q "converged\"><b>Converged</b>\|diverged\"><b>Not converged</b>" rep/creature-runA-M1.html ||
  fail "no convergence verdict on the creature page"
grep -q "<h2>Disturbances</h2>" rep/creature-runA-M1.html || fail "no disturbances on the creature page"
[ "$(json_get rep/media/runA-M1.disturb.json 'sorted(j) == ["pitch_down", "pitch_up", "roll"]')" = True ] ||
  fail "runA-M1.disturb.json: $(head -c 400 rep/media/runA-M1.disturb.json)"
[ "$(json_get rep/media/runA-M1.converge.json 'j["substeps"] >= 1 and j["seconds"] == 45')" = True ] ||
  fail "runA-M1.converge.json: $(cat rep/media/runA-M1.converge.json)"
# Re-running changes nothing: no file is written, none renders again.
before=$(find rep -type f -printf '%p %T@\n' | sort | md5sum)
expect_status 0 "$FLYER" report --runs runA runB --out rep --top 1 --seconds 2 --threads 2
contains out.txt "0 rendered, 2 up to date), 0 files written"
after=$(find rep -type f -printf '%p %T@\n' | sort | md5sum)
[ "$before" = "$after" ] || fail "a re-run touched files"
# One more generation of runA: its pages change, runB's do not.
expect_status 0 "$FLYER" evolve --resume runA --generations 3
cp rep/run-runB.html runB.before
expect_status 0 "$FLYER" report --runs runA runB --out rep --top 1 --seconds 2 --threads 2
cmp -s rep/run-runB.html runB.before || fail "runB's page changed though runB did not"

# Bad input: one line, exit 2, nothing made.
mkdir notarun
expect_one_line_error "$FLYER" report --runs notarun --out rep2
[ -e rep2 ] && fail "a refused report left rep2"
expect_one_line_error "$FLYER" report --runs runA --out runA/report
contains err.txt "inside the run"
[ -e runA/report ] && fail "a refused report left runA/report"
FLYER_PYTHON=false expect_one_line_error "$FLYER" report --runs runA --out rep4
contains err.txt "matplotlib"
[ -e rep4 ] && fail "a report without matplotlib left rep4"
FLYER_THREE_DIR=/nonexistent expect_one_line_error "$FLYER" report --runs runA --out rep3
contains err.txt "libjs-three"
[ -e rep3 ] && fail "a refused report left rep3"
echo ok
