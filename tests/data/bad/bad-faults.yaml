# A fault that cannot be: a light failing in a room the office does not have.
format: officebot-experiment/1
name: bad-faults
office: ../../../assets/office/office.yaml
robot: ../../../assets/robots/khepera2.yaml
modules: ../../../assets/networks/paper.yaml
kind: delivery
params:
  perception: ../../../assets/networks/perception.yaml
  from: 2
  to: 1
  faults:
    light_fails: {light: 7, at_step: 100}
