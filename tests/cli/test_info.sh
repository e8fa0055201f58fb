source "$(dirname "$0")/lib.sh"

expect_status 0 "$FLYER" info "$GENOMES/valid.json" --json
cp out.txt info.json
for key in mass_kg wing_area_m2 half_span_m aspect_ratio wing_loading_g_cm2 \
           body_frontal_area_m2 v_mp_m_s v_mc_m_s frequency_hz start_altitude_m viable substeps; do
  json_get info.json "j['$key']" >/dev/null || fail "info --json has no $key"
done
check "$(json_get info.json "j['viable']") == True" "valid.json is not viable"
# The sub-steps info prints are the ones simulate takes by default.
expect_status 0 "$FLYER" simulate "$GENOMES/valid.json" --seconds 0.05 --json
check "$(json_get out.txt "j['substeps']") == $(json_get info.json "j['substeps']")" \
  "info's sub-steps differ from simulate's"
check "abs($(json_get info.json "j['frequency_hz']") - 2.5) < 1e-12" "frequency is not 1/T"
# AR = 4 b^2 / S and V_mp from eq. (10) agree with the printed values.
check "abs($(json_get info.json "4*j['half_span_m']**2/j['wing_area_m2'] - j['aspect_ratio']")) < 1e-12" "AR"
check "abs($(json_get info.json "3.0246*(j['mass_kg']**2/(j['half_span_m']**2*j['body_frontal_area_m2']))**0.25/j['v_mp_m_s'] - 1")) < 1e-4" "V_mp"

# Human-readable form.
expect_status 0 "$FLYER" info "$GENOMES/valid.json"
contains out.txt "wing loading"
contains out.txt "viable"

# A non-viable creature is described, with its problems.
$PY - "$GENOMES/valid.json" <<'PYEOF' >crossing.json
import json, sys
g = json.load(open(sys.argv[1]))
for s, (ap, psi, length) in zip(g["segments"], [(0, 1.44, 0.11), (1, 0.53, 0.28), (1, 0.43, 0.17), (1, 1.3, 0.21)]):
    s.update(ap=ap, psi=psi, length=length)
print(json.dumps(g))
PYEOF
expect_status 0 "$FLYER" info crossing.json --json
check "$(json_get out.txt "j['viable']") == False" "crossing wings reported viable"
contains out.txt "plane of symmetry"
expect_status 2 "$FLYER" validate crossing.json
contains err.txt "not viable"

expect_one_line_error "$FLYER" info
expect_user_error "$FLYER" info "$GENOMES/bad/nan_value.json"
expect_one_line_error "$FLYER" info "$GENOMES/valid.json" extra-argument
expect_one_line_error "$FLYER" info --bogus "$GENOMES/valid.json"
echo ok
