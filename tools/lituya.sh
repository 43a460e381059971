#!/usr/bin/env bash
# The simplified Lituya Bay section (xml-cases/Lituya2D) end to end: builds rsph, runs the 40 s
# at the resolution given (dp in metres, default 8: 43 s on 2 idle cores; 4: about
# 6 minutes; 2, the study's: 81 minutes, 125,876 steps against 14,078 at dp 8, measured in
# session 12), measures the wave at x = 885 m, the run-up on the opposite
# slope and the slide, plots them, and prints them against Fritz's (2001) experiment.
#   tools/lituya.sh [DP] [OUTDIR]        (OUTDIR default out/lituya_dpDP)
set -euo pipefail
cd "$(dirname "$0")/.."
dp=${1:-8}
out=${2:-out/lituya_dp$dp}
cargo build --release --quiet
rsph=target/release/rsph
"$rsph" run xml-cases/Lituya2D/Lituya2D_Def.xml "$out" -dp:"$dp"
# The opposite slope from its toe (1172, -122) to its top (2294, 1000); the slide's mass below
# z = -100 m is the part that reached the basin floor; x = 122 is the slide slope's toe.
"$rsph" landslide -dirin "$out" -slidemk:2 -watermk:1 -runup:1172,-122,2294,1000 -belowz:-100 \
    -section:122 -savecsv "$out/post/Lituya" > "$out/post_landslide.txt"
"$rsph" plot "$out/GaugesSWL_x885.csv:time:swlz" --label "rsph dp $dp" --title "Lituya2D: water surface at x = 885 m" \
    --ylabel "surface elevation (m)" -o "$out/post/gauge_x885.png" > /dev/null
"$rsph" plot "$out/post/Lituya_Runup.csv:Time:RunupZ" --label "rsph dp $dp" --title "Lituya2D: run-up on the opposite slope" \
    --ylabel "run-up (m)" -o "$out/post/runup.png" > /dev/null
"$rsph" plot "$out/post/Lituya_SlideFront.csv:Time:FrontX,Length" --title "Lituya2D: slide front and length" \
    --ylabel "m" -o "$out/post/slide.png" > /dev/null
peak=$(awk -F';' 'NR > 1 && $4 + 0 > m { m = $4 + 0; t = $1 } END { printf "%.1f m at t = %.1f s", m, t }' "$out/GaugesSWL_x885.csv")
runup=$(awk -F';' 'NR > 1 && $3 + 0 > m { m = $3 + 0; t = $2 } END { printf "%.1f m at t = %.1f s", m, t }' "$out/post/Lituya_Runup.csv")
echo
echo "Lituya2D at dp $dp ($out)"
echo "  wave peak at x = 885 m : $peak    (experiment: 152 m; HBP-SPH study: 156 m at t = 16 s)"
echo "  maximum run-up         : $runup    (experiment: 524 m; HBP-SPH study: 530 m)"
echo "  plots                  : $out/post/gauge_x885.png, runup.png, slide.png"
