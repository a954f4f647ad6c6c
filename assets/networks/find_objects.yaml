# Task module "find objects" (paper Fig. 2): in the current room, follow the light to the place
# under it, then grip the object there (fetch) or release the one held (deliver). Bound with the
# mode; perception sets object-handled relative to it (fetch: held; deliver: released here).
format: officebot-network/1
kind: module
name: find-objects
doc: Fetch or deliver an object under the room's light.
parameters:
  - {name: mode, values: [fetch, deliver], doc: "fetch the object under the light, or deliver the one held"}
variant: paper
paper: {environment: 1.0, goal: 1.5, predecessor: 0.5, successor: 0.5, conflictor: 0.5, rounds: 2, carry_over: 0.0}
maes: {pi: 20, phi: 20, gamma: 70, delta: 50}
selection:
  paper: {threshold: 0.5, reduction: 0.1, max_reductions: 100}
  maes: {threshold: 45, reduction: 0.1, max_reductions: 1}
goal: [object-handled]
behaviours:
  - name: search-light
    doc: Turn on the spot until a light sensor sees the lamp.
    preconditions: [in-room]
    add: [light-seen]
    action: {primitive: turn, speed: 3}
  - name: face-light
    doc: Turn towards the brighter side until the light is ahead.
    preconditions: [light-seen]
    add: [light-ahead]
    action: {primitive: follow_light, speed: 0, gain: 5}
  - name: follow-light
    doc: Drive towards the light until under it.
    preconditions: [light-ahead]
    add: [under-light]
    action: {primitive: follow_light, speed: 4, gain: 5}
  - name: approach-object
    doc: Under the light with an empty gripper, steer to the object.
    preconditions: [under-light, hand-empty]
    add: [object-near]
    action: {primitive: approach_bearing, target: object, speed: 2, gain: 6}
  - name: lower-arm
    doc: Lower the arm in front of the object.
    preconditions: [object-near, hand-empty]
    add: [arm-down]
    action: {primitive: arm_down}
  - name: grip
    doc: Close the fingers on the object and lift it.
    preconditions: [object-near, arm-down, hand-empty]
    add: [object-held, object-handled]
    delete: [hand-empty, arm-down]
    action: {primitive: grip}
  - name: release
    doc: Under the light, put the held object down.
    preconditions: [under-light, object-held]
    add: [object-handled, hand-empty]
    delete: [object-held]
    action: {primitive: release}
