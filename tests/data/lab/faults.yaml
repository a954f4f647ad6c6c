# Faults in the world through the delivery kind, for tests/app/lab_kinds_test.cpp: 2 -> 1 from
# room 2 with room 2's parcel removed (find-objects gives up after 150 steps), room 1's light
# failing at step 30, doors toggling about every 100 / 50 steps, one person, sensor noise, slip and
# camera noise; two trials, and a `none` variant with an empty faults map.
format: officebot-experiment/1
name: faults-test
office: ../../../assets/office/office.yaml
robot: ../../../assets/robots/khepera2.yaml
modules: ../../../assets/networks/paper.yaml
kind: delivery
seed: 23
repetitions: 2
params:
  perception: ../../../assets/networks/perception.yaml
  from: 2
  to: 1
  start: room-2
  max_steps: 700
  budgets: {find-objects: 150}
  faults: {}
variants:
  - name: none
  - name: all
    params:
      faults:
        object_removed: true
        light_fails: {light: to, at_step: 30}
        doors: {mean_open_steps: 100, mean_closed_steps: 50}
        people: {count: 1, speed: 0.05}
        ir_noise: 0.03
        wheel_slip: 0.05
        camera_noise: 4
tables:
  - id: faults-test-outcomes
    type: outcomes
    metric: failed_reason
