"""The whole stack brought up: run_stack.py's supervisor, observer, recorder and run folder, the goal
choice, the in-process stack of the evaluation, the evaluation and the benchmarks (docs/layout.md)."""
