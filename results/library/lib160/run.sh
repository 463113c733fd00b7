#!/bin/bash
# Session 43: the library's diagonal and the 1.15x target at 160 held-out episodes a cell
# (fields 100000-100039 four times over, reset seeds 30000-30159; the first 40 are
# ../heldout_library_40.json's episodes and repeat its returns to the digit). Each terrain: the
# six gaits of the library and its best scripted gait. 45 min on two cores, 1 session.
# Run from the repository root: bash results/library/lib160/run.sh; then
#   .venv/bin/python results/library/summarize.py --library residual_T1 residual_T2 sidewave_T3 residual_T4 \
#       wave_T5 residual_T6 --data results/library/lib160/T1.json --cells results/library/lib160/T{2,3,4,5,6}.json
LIB="residual_T1 residual_T2 sidewave_T3 residual_T4 wave_T5 residual_T6"
declare -A BEST=([T1]=scripted_sidewinding [T2]=scripted_sidewinding [T4]=scripted_sidewinding
                 [T3]=scripted_lateral_rolling [T5]=scripted_lateral_rolling [T6]=scripted_tumbling)
for t in T5 T1 T2 T4 T6 T3; do
  out=results/library/lib160/$t.json
  [ -s "$out" ] && continue
  python3 scripts/evaluate.py generalization --methods $LIB ${BEST[$t]} --terrains $t \
      --episodes 160 --seeds 30000 --workers 2 --json > "$out.tmp" && mv "$out.tmp" "$out"
done
