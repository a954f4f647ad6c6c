# Sensitivity of the reactive level to the behaviour networks' main weights (trial kind delivery,
# param `network`, applied to every module of assets/networks/paper.yaml): the goal weight w_g of
# Eq. (1) against the selection threshold θ, and the successor weight w_s of Eq. (2) against the
# conflictor weight w_c. Each cell runs the same 10 random deliveries from random corridor starts
# (trial i of every cell shares its seed); the shipped values are w_g 1.5, θ 0.5, w_s 0.5, w_c 0.5.
# Heat maps of the success rate and the mean steps (failures count at the 12,000-step cap).
# About 5 minutes per grid on two cores:
#   officebot run experiments/studies/sensitivity-network.yaml --out out/sensitivity-network
format: officebot-experiment/1
name: sensitivity-network
description: >-
  The networks' goal weight against the selection threshold, and the successor weight against
  the conflictor weight, over the same 10 random corridor deliveries per cell.
include:
  - sensitivity-network/goal-threshold.yaml
  - sensitivity-network/spreading.yaml
