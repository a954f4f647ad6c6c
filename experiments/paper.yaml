# The paper's experiments in the simulator, in one report: Fig. 4 (two single deliveries),
# Table 1 (seven tasks through the planner, with and without sequence adjustment), Table 2 with
# Fig. 5 (30 random deliveries) and the qualitative behaviours (a door closing mid-task, user
# feedback Wait, Critical and Minor). Check it, then run it (or shard it, docs/experiments.md §5):
#   officebot validate experiments/paper.yaml
#   officebot run experiments/paper.yaml --out out/paper
format: officebot-experiment/1
name: paper
description: >-
  Yoon & Cho (2012) reproduced in the simulator: Fig. 4, Table 1, Table 2 and Fig. 5, and the
  qualitative behaviours (exceptions and user feedback).
include:
  - paper/fig4.yaml
  - paper/table1.yaml
  - paper/table2.yaml
  - paper/qualitative.yaml
