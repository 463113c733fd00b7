#!/bin/bash
# 80 more held-out episodes a P (reset seeds 30080-30159) on worlds.yaml's P1-P6: the library's
# gaits and the oracle, then the shipped Adaptors with and without touch.
cd /work/main
O=/root/cobra-runs/s39/p160
mkdir -p $O
for s in 30080 30120; do
  python3 scripts/evaluate.py patches --episodes 40 --seeds $s --library residual_T1 residual_T2 sidewave_T3 residual_T4 wave_T5 residual_T6 --workers 1 --json > $O/premise_seeds$s.json 2> $O/premise_seeds$s.log
  python3 scripts/evaluate.py touch --methods adaptive sac --terrains P1 P2 P3 P4 P5 P6 --episodes 40 --seeds $s --workers 1 --json > $O/touch_seeds$s.json 2> $O/touch_seeds$s.log
done
echo done > $O/DONE
