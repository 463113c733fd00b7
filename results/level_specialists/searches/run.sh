#!/bin/bash
# Session 44: CMA-ES over residual_T6's base offset under its trained actor on each level
# terrain (training fields), two searches at a time, 12 min each on one core; then each
# search's mean on the held-out episodes of results/library/lib160 (160 a cell). Stage 2: every
# terrain's search starts at the T1 search's mean (seed 1: new episodes).
# Run from the repository root: bash results/level_specialists/searches/run.sh [1|2]
# (the searches of session 44 ran into /root/cobra-runs/s44/cma_Ti and cma2_Ti; their
# search.csv and result.json are copied into Ti/ and stage2/Ti/ here).
set -e
STAGE=${1:-1}
OUT=${OUT:-/root/cobra-runs/level_specialists}
H=results/level_specialists
if [ "$STAGE" = 1 ]; then DIR=$OUT/stage1; MORE=""; SUFFIX=""; else
  DIR=$OUT/stage2; MORE="--seed 1 --x0 $OUT/stage1/T1/result.json"; SUFFIX="/2"; fi
run() { python3 scripts/train.py wave --over residual_T6 --terrain $1 --generations 12 --popsize 8 --episodes 10 \
        --sigma0 0.1 --stds 1 1 0.2 0.5 1 1 1 $MORE --out $DIR/$1 > $DIR/$1.log 2>&1; }
mkdir -p $DIR
(run T1; run T2) &
(run T6; run T4) &
wait
R="$DIR/T1/result.json $DIR/T2/result.json $DIR/T4/result.json $DIR/T6/result.json"
.venv/bin/python $H/specialists.py heldout $R --terrains T1 T2 T4 T6 --suffix "$SUFFIX" --out $DIR/heldout160_level.json
[ "$STAGE" = 1 ] && .venv/bin/python $H/specialists.py heldout $R --terrains T3 T5 --out $DIR/heldout160_T3T5.json
exit 0
