#!/bin/bash
# run_gencase.sh WORKDIR: the real GenCase v5.4 (wine) on every case staged by stage.py; one row
# per case in WORKDIR/results.tsv (name, exit code, particles, seconds). Cases already listed are
# skipped. vcomp140=n: wine's own vcomp140 (OpenMP) does not support GenCase's dynamic-schedule
# loops ("_vcomp_for_dynamic_init unsupported flags"); with it fillbox stalls or fills nothing.
export WINEPREFIX=/work/runs/wineprefix WINEDEBUG=-all WINEDLLOVERRIDES=vcomp140=n
GC=${GENCASE:-$(cd "$(dirname "$0")/../../.." && pwd)/shared/dualsphysics/windows/GenCase_win64.exe}
cd "$1"
for d in src/*/; do
  name=$(basename $d)
  grep -q "^$name	" results.tsv 2>/dev/null && continue
  def=$(ls $d/*_Def.xml | head -1); stem=$(basename $def _Def.xml)
  rm -rf $d/out
  t0=$(date +%s.%N)
  ( cd $d && timeout 60 wine $GC ${stem}_Def out/$stem -save:-vtkcells,-vtkfreept -threads:1 > gencase_stdout.txt 2>&1 ); rc=$?
  t1=$(date +%s.%N)
  np=$(grep -o '<particles np="[0-9]*"' $d/out/$stem.xml 2>/dev/null | grep -o '[0-9]*')
  printf '%s\t%s\t%s\t%.1f\n' "$name" "$rc" "${np:-}" $(echo "$t1 - $t0" | bc) >> results.tsv
done
echo ALLDONE >> results.tsv
