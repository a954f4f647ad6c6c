# The larger identity experiment of tests/lab/cli_lab_long_test.cpp (LabLong.
# TheSimulatedPlanGivesTheSameBytesWhateverJobsShardsRanksOrResume): real simulated trials of both
# simulator kinds, with the camera, random rooms and starts, traces and paths, run with --jobs 1,
# --jobs 2, three shards merged, mpirun -np 2 and a resume; every results.json and artefact must
# be byte-identical. About 40 trials of at most 1,500 steps.
format: officebot-experiment/1
name: identity
include: [identity_tasks.yaml]
office: ../../../assets/office/office.yaml
robot: ../../../assets/robots/khepera2.yaml
modules: ../../../assets/networks/paper.yaml
kind: delivery
seed: 23
repetitions: 8
params:
  perception: ../../../assets/networks/perception.yaml
  from: random
  to: random
  start: random
  start_area: anywhere
  max_steps: 1500
  trace: true
variants:
  - name: every-step
  - name: every-2nd
    params: {camera_every: 2}
  - name: other-seed
    seed: 24
  - name: maes
    params: {activation: maes}
tables:
  - id: identity-steps
    type: summary
    metric: steps
  - id: identity-spread
    type: spread
    metric: steps
    variants: [every-step, other-seed]
  - id: identity-success
    type: outcomes
    metric: success
figures:
  - id: identity-paths
    type: trajectory
    variant: every-step
    runs: [min, max]
    colour_by: run
