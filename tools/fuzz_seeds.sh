#!/bin/sh
# Seeds for tests/fuzz/fuzz_inputs: each fixture file behind the byte that
# picks its path in the target (0 .FLY, 1 scenario JSON, 2 .RFV, 3 .CMV,
# 4 .GAF, 5 measured CSV, 6 .FLY with flight points for FINDCD's inversion).
# Usage: tools/fuzz_seeds.sh OUT_DIR [ASCENT_CLI]   (the CLI writes the JSON seed)
set -eu
out=${1:?usage: tools/fuzz_seeds.sh OUT_DIR [ASCENT_CLI]}
cli=${2:-build/native/core/ascent}
here=$(dirname "$0")/..
fixtures=$here/tests/fixtures/oracle
mkdir -p "$out"
seed() {  # seed BYTE NAME FILE
  { printf "\\$(printf '%03o' "$1")"; cat "$3"; } > "$out/$2"
}
for deck in "$fixtures"/*.fly; do seed 0 "fly_$(basename "$deck" .fly)" "$deck"; done
if [ -x "$cli" ]; then
  "$cli" example default --to "$out/default.json.tmp" && seed 1 json_default "$out/default.json.tmp"
  # The same with effects in the model, whose parameters reshape the sounding and the sun.
  sed 's/"model": {/"model": {"effects": [{"id": "tropopause", "params": {"tropopause_shift_m": -800}}, {"id": "air_temperature", "params": {"troposphere_offset_K": 2}}, {"id": "albedo", "params": {"albedo": 0.4}}],/' \
    "$out/default.json.tmp" > "$out/effects.json.tmp" && seed 1 json_effects "$out/effects.json.tmp"
  # And with commands at a time, an altitude on the way down and the balloon's sunset and sunrise.
  sed 's/"controls": \[\]/"controls": [{"kind": "ballast", "at_time_s": 3600, "mass_kg": 20, "rate_kgps": 0.5}, {"kind": "valve", "at_altitude_m": 30000, "when": "descending", "duration_s": 120}, {"kind": "ballast", "at_sun": "sunset", "delay_s": 900, "mass_kg": 40}, {"kind": "valve", "at_sun": "sunrise", "duration_s": 60}, {"kind": "ballast", "at_sun": "sunset", "every": true, "mass_kg": 30}]/' \
    "$out/default.json.tmp" > "$out/controls.json.tmp" && seed 1 json_controls "$out/controls.json.tmp"
  rm -f "$out/default.json.tmp" "$out/effects.json.tmp" "$out/controls.json.tmp"
fi
for rfv in "$fixtures"/*.rfv; do seed 2 "rfv_$(basename "$rfv" .rfv)" "$rfv"; done
seed 3 cmv_carlson "$fixtures/carlson.cmv"
seed 4 gaf_default "$fixtures/default.gaf"
seed 5 csv_measured "$here/web/public/examples/measured-flight.csv"
seed 6 findcd_c "$fixtures/findcd_c.fly"
