#!/usr/bin/env bash
# Regenerates every figure of README.md and docs/ (`make docs-images`): each tool writes into
# out/docs_images/ (ignored), then exactly the listed files are copied into docs/ under the names
# the pages use. Nothing else in the checkout is written. Needs the FMUs in out/ for this machine
# (make fmu-host) and the study and cosim environments (scripts/setup.sh study, cosim).
set -euo pipefail
cd "$(dirname "$0")/.."
out=out/docs_images
rm -rf "$out"
mkdir -p "$out"
bin=target/release
py=.venv/bin/python
cargo build --release --quiet --bins

# copy <from> <docs name>
copy() { cp "$1" "docs/$2"; echo "docs_images: docs/$2 <- $1"; }

# README: make run's default case.
$py scripts/simulate_default.py out/IcedSection.fmu "$out/run"
copy "$out/run/default.png" default_run.png

# docs/stability.md and docs/geometry.md
$bin/gallop-stability --alpha-step 0.5 --speed-range 2:30:15 --quiet --out "$out/stability"
copy "$out/stability/stability_map.png" stability_map.png
for name in crescent_illustrative:geometry_crescent square_prism:geometry_square_prism; do
  $bin/section-geometry "fmu/resources/${name%%:*}.toml" --out "$out/geometry" --name "${name#*:}" >/dev/null
  copy "$out/geometry/${name#*:}.png" "${name#*:}.png"
done
$bin/gallop-stability --geometry fmu/resources/crescent_illustrative.toml --alpha-step 0.5 \
  --speed-range 2:30:15 --quiet --out "$out/geometry/stability"
copy "$out/geometry/stability/stability_map.png" geometry_crescent_stability_map.png

# docs/span.md
$bin/cable-span wind --quiet --out "$out/span"
$bin/cable-span support --quiet --out "$out/span"
copy "$out/span/span_wind.png" span_wind.png
copy "$out/span/span_support.png" span_support.png

# docs/rotorcraft.md
$bin/tether-stability all --quiet --out "$out/tether"
for fig in fig4_boundary fig5_gamma fig6_hp_sea_level fig7_hp_standard_atmosphere wind; do
  copy "$out/tether/$fig.png" "rotorcraft_$fig.png"
done

# docs/wind.md
$py scripts/plot_wind_spectrum.py out/WindSource.fmu "$out/wind_spectrum.png"
copy "$out/wind_spectrum.png" wind_spectrum.png

# docs/cosim.md
$py examples/cosim.py out "$out/cosim" >/dev/null
copy "$out/cosim/cosim_tower_line.png" cosim_tower_line.png
copy "$out/cosim/cosim_tower_cable.png" cosim_tower_cable.png

# docs/studies.md: the example studies, each in its own results folder under out/docs_images.
study() { # <study file> <metric>...
  local file=$1
  .venv/bin/gallop-study run "$file" --workers 2 --out "$out/studies/$(basename "$file" .toml)" >/dev/null
}
study examples/studies/section_wind.toml
copy "$out/studies/section_wind/amplitude_y.png" study_section_wind.png
copy "$out/studies/section_wind/amplitude_histogram.png" study_section_wind_histogram.png
study examples/studies/section_ramp.toml
.venv/bin/gallop-study plot examples/studies/section_ramp.toml --metric onset_time \
  --out "$out/studies/section_ramp" >/dev/null
copy "$out/studies/section_ramp/onset_time.png" study_section_ramp_onset.png
study examples/studies/section_turbulence.toml
copy "$out/studies/section_turbulence/amplitude_y.png" study_section_turbulence.png
study examples/studies/span_wind.toml
copy "$out/studies/span_wind/amplitude_y_2.png" study_span_wind.png

# docs/studies.md: the line section study (56 runs of LineSection, ~9 min on 2 workers).
study examples/studies/line_wind.toml
copy "$out/studies/line_wind/amplitude_span2.in_plane_2.png" study_line_wind.png

# docs/windfield.md
$py scripts/plot_windfield.py out/WindField.fmu "$out/windfield.png" >/dev/null
copy "$out/windfield.png" windfield.png

# docs/cosim.md: the coupling study (~1 min).
$py examples/coupling_study.py out "$out/coupling" >/dev/null
copy "$out/coupling/coupling_study.png" coupling_study.png

# README and docs/line-section.md: the galloping five-span section (~40 s).
$py examples/line_section/galloping_run.py examples/line_section/galloping_five_span.toml \
  --out "$out/line_section_galloping" --docs "$out/line_section_galloping.png" >/dev/null
copy "$out/line_section_galloping.png" line_section_galloping.png
