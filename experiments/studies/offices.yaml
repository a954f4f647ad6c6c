# Deliveries in offices the robot has never seen (issue 15): 24 generated offices (docs/office.md,
# "Generated offices"), six of each corridor shape (straight, L, T, U) with 3 to 8 rooms, 13 random
# deliveries in each (random rooms, random free start anywhere on the floor): 312 deliveries. The
# step cap follows from each office's size (docs/episode.md, "The step cap"); every delivery is
# measured against the path oracle (path_ratio, steps_ratio). Per-shape and per-room-count pools
# are in docs/experiments.md ("Generated offices").
#   officebot run experiments/studies/offices.yaml --out out/offices --jobs 2
format: officebot-experiment/1
name: offices
description: >-
  Random deliveries in 24 generated offices of every corridor shape and 3 to 8 rooms: success,
  failure reasons and path efficiency against the oracle, per office.
robot: ../../assets/robots/khepera2.yaml
modules: ../../assets/networks/paper.yaml
kind: delivery
seed: 2026
repetitions: 13
params:
  perception: ../../assets/networks/perception.yaml
  camera_every: 4
  from: random
  to: random
  start: random
  start_area: anywhere
  trace: false
variants:
  - {name: straight-3-s1, params: {office: {corridor: straight, rooms: 3, seed: 1}}}
  - {name: straight-4-s2, params: {office: {corridor: straight, rooms: 4, seed: 2}}}
  - {name: straight-5-s3, params: {office: {corridor: straight, rooms: 5, seed: 3}}}
  - {name: straight-6-s4, params: {office: {corridor: straight, rooms: 6, seed: 4}}}
  - {name: straight-4-s5, params: {office: {corridor: straight, rooms: 4, seed: 5}}}
  - {name: straight-6-s6, params: {office: {corridor: straight, rooms: 6, seed: 6}}}
  - {name: L-3-s1, params: {office: {corridor: L, rooms: 3, seed: 1}}}
  - {name: L-4-s2, params: {office: {corridor: L, rooms: 4, seed: 2}}}
  - {name: L-5-s3, params: {office: {corridor: L, rooms: 5, seed: 3}}}
  - {name: L-6-s4, params: {office: {corridor: L, rooms: 6, seed: 4}}}
  - {name: L-7-s5, params: {office: {corridor: L, rooms: 7, seed: 5}}}
  - {name: L-8-s6, params: {office: {corridor: L, rooms: 8, seed: 6}}}
  - {name: T-3-s1, params: {office: {corridor: T, rooms: 3, seed: 1}}}
  - {name: T-4-s2, params: {office: {corridor: T, rooms: 4, seed: 2}}}
  - {name: T-5-s3, params: {office: {corridor: T, rooms: 5, seed: 3}}}
  - {name: T-6-s4, params: {office: {corridor: T, rooms: 6, seed: 4}}}
  - {name: T-7-s5, params: {office: {corridor: T, rooms: 7, seed: 5}}}
  - {name: T-8-s6, params: {office: {corridor: T, rooms: 8, seed: 6}}}
  - {name: U-4-s1, params: {office: {corridor: U, rooms: 4, seed: 1}}}
  - {name: U-5-s2, params: {office: {corridor: U, rooms: 5, seed: 2}}}
  - {name: U-6-s3, params: {office: {corridor: U, rooms: 6, seed: 3}}}
  - {name: U-7-s4, params: {office: {corridor: U, rooms: 7, seed: 4}}}
  - {name: U-8-s5, params: {office: {corridor: U, rooms: 8, seed: 5}}}
  - {name: U-6-s6, params: {office: {corridor: U, rooms: 6, seed: 6}}}
tables:
  - id: offices-outcomes
    title: "Deliveries per generated office (done / timed out / failed)"
    type: outcomes
    metric: status
  - id: offices-reasons
    title: "Why deliveries did not succeed (none: delivered)"
    type: outcomes
    metric: failed_reason
  - id: offices-path-ratio
    title: "Driven length over the oracle's shortest path"
    type: summary
    metric: path_ratio
    decimals: 2
  - id: offices-steps-ratio
    title: "Steps over the oracle's steps at cruise speed"
    type: summary
    metric: steps_ratio
    decimals: 2
discussion: |
  - **Offices the robot has never seen.** Issue 15 asks for at least 97 % delivered here and a
    median driven length within 2x the oracle's; at 0db011c the study delivered 307 of 312
    (98.4 %), median 1.52x. docs/experiments.md ("Offices the robot has never seen") gives the
    figures pooled by corridor shape and by room count, and where the failures come from (exits
    estimated a few centimetres off a doorway's centre).
