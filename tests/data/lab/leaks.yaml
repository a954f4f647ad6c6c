# 100 deliveries of 300 steps with the OSMesa camera every step, run as one worker
# (`--jobs 1`): the LeakSanitizer check of the asan preset (tests/app/CMakeLists.txt, test
# Leaks.HundredEpisodesWithTheCamera) runs it and fails on any leak or sanitizer report.
format: officebot-experiment/1
name: leaks
office: ../../../assets/office/office.yaml
robot: ../../../assets/robots/khepera2.yaml
modules: ../../../assets/networks/paper.yaml
kind: delivery
seed: 31
repetitions: 50
params:
  perception: ../../../assets/networks/perception.yaml
  from: random
  to: random
  start: random
  start_area: anywhere
  max_steps: 300
  trace: true
variants:
  - name: camera-every-step
  - name: camera-every-2nd
    params: {camera_every: 2}
tables:
  - id: leaks-steps
    type: summary
    metric: steps
figures:
  - id: leaks-paths
    type: trajectory
    variant: camera-every-step
    runs: [min, max]
    colour_by: run
