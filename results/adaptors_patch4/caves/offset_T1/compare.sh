#!/bin/bash
# Session 44: residual_T6_offset_T1 in caves 0-24 (caves.json here: python3 scripts/evaluate.py caves
# --methods residual_T6_offset_T1 --cave-seeds 0 .. 24 --workers 2 --json --out DIR, 4 min on two
# cores), against residual_T6, decSAC against it, and decSAC against all nine methods run.
# Run from this folder: bash compare.sh > compare.txt
T=../../../adaptors_skin_switch/caves_table.py
C=../../../adaptors_skin_switch/caves_carrot/caves.json
run() { ../../../../.venv/bin/python -c "import os,sys; sys.path.insert(0,'../../../../scripts'); from _bootstrap import workspace_env; os.execve(sys.executable, [sys.executable] + sys.argv[1:], workspace_env())" "$@"; }
echo "## residual_T6_offset_T1 against residual_T6"; echo
run $T caves.json:residual_T6_offset_T1 ../library.json:residual_T6; echo
echo "## adaptive against residual_T6_offset_T1"; echo
run $T ../adaptive.json:adaptive caves.json:residual_T6_offset_T1; echo
echo "## adaptive against the eight others"; echo
run $T ../adaptive.json:adaptive ../sac.json:sac $C:sac $C:residual_T1 $C:scripted_sidewinding ../library.json:residual_T6 \
    ../library.json:residual_T4 ../library.json:residual_T2 caves.json:residual_T6_offset_T1; echo
