#!/bin/bash
# 80 more held-out episodes (reset seeds 30080-30159) on T7 and T8: C2 as Table 1 runs it, the
# premise and the shipped Adaptors with and without touch.
cd /work/main
O=/root/cobra-runs/s39/t78
mkdir -p $O
for s in 30080 30120; do
  python3 scripts/evaluate.py generalization --methods adaptive sac dr residual_T1 residual_T2 sidewave_T3 residual_T4 wave_T5 residual_T6 --terrains T7 T8 --episodes 40 --seeds $s --workers 1 --json > $O/gen_T78_$s.json 2> $O/gen_T78_$s.log
done
for s in 30080 30120; do
  python3 scripts/evaluate.py patches --terrains T7 T8 --episodes 40 --seeds $s --workers 1 --json > $O/premise_T78_$s.json 2> $O/premise_T78_$s.log
  python3 scripts/evaluate.py touch --methods adaptive sac --terrains T7 T8 --episodes 40 --seeds $s --workers 1 --json > $O/touch_T78_$s.json 2> $O/touch_T78_$s.log
done
echo done > $O/DONE
