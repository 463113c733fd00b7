#!/bin/bash
# C6 against every method run in caves 0-24 (session 43): for decSAC, sac and residual_T6, the
# cave-by-cave table against all seven others; then decSAC and sac against residual_T6 alone,
# and residual_T6 against residual_T1.
# Run from this folder: bash c6_library.sh > c6_library.txt
T=../../adaptors_skin_switch/caves_table.py
C=../../adaptors_skin_switch/caves_carrot/caves.json
run() { ../../../.venv/bin/python -c "import os,sys; sys.path.insert(0,'../../../scripts'); from _bootstrap import workspace_env; os.execve(sys.executable, [sys.executable] + sys.argv[1:], workspace_env())" "$@"; }
ALL="adaptive.json:adaptive sac.json:sac $C:sac $C:residual_T1 $C:scripted_sidewinding library.json:residual_T6 library.json:residual_T4 library.json:residual_T2"
for first in adaptive.json:adaptive sac.json:sac library.json:residual_T6; do
  others=$(for x in $ALL; do [ "$x" != "$first" ] && echo -n "$x "; done)
  echo "## $first against the seven others"; echo
  run $T $first $others; echo
done
for first in adaptive.json:adaptive sac.json:sac; do
  echo "## $first against residual_T6"; echo
  run $T $first library.json:residual_T6; echo
done
echo "## library.json:residual_T6 against residual_T1"; echo
run $T library.json:residual_T6 $C:residual_T1; echo
