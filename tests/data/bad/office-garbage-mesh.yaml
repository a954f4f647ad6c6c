# The built-in office: four rooms and a corridor at Khepera II scale (docs/office.md).
# Geometry comes from the mesh (loaded through assimp); this file gives it meaning, naming the
# mesh's nodes. Units: metres; headings in degrees, counter-clockwise from +x (east).
format: officebot-office/1
name: built-in office
mesh:
  file: garbage.obj
  up: z            # the mesh's up axis: z, or y (glTF files and Blender's exporters)
  unit: 1.0        # metres per mesh unit
corridor:
  floor: [floor_corridor]
rooms:
  - id: 1
    name: room 1
    region: {min: [0.0, 0.75], max: [0.8, 1.2]}
    floor: [floor_room1]
    door: {frame: door1_frame, panel: door1_panel, open: true}
    light: {id: light1, position: [0.18, 1.06, 0.09], intensity: 1.0, lamp: lamp1}
    places: [{id: place1, position: [0.18, 1.06]}]
    objects: [{id: parcel1, node: object1, mass: 0.005}]
  - id: 2
    name: room 2
    region: {min: [0.8, 0.75], max: [1.6, 1.2]}
    floor: [floor_room2]
    door: {frame: door2_frame, panel: door2_panel, open: true}
    light: {id: light2, position: [1.44, 1.07, 0.09], intensity: 1.0, lamp: lamp2}
    places: [{id: place2, position: [1.44, 1.07]}]
    objects: [{id: parcel2, node: object2, mass: 0.005}]
  - id: 3
    name: room 3
    region: {min: [0.0, 0.0], max: [0.8, 0.45]}
    floor: [floor_room3]
    door: {frame: door3_frame, panel: door3_panel, open: true}
    light: {id: light3, position: [0.16, 0.12, 0.09], intensity: 1.0, lamp: lamp3}
    places: [{id: place3, position: [0.16, 0.12]}]
    objects: [{id: parcel3, node: object3, mass: 0.005}]
  - id: 4
    name: room 4
    region: {min: [0.8, 0.0], max: [1.6, 0.45]}
    floor: [floor_room4]
    door: {frame: door4_frame, panel: door4_panel, open: true}
    light: {id: light4, position: [1.45, 0.13, 0.09], intensity: 1.0, lamp: lamp4}
    places: [{id: place4, position: [1.45, 0.13]}]
    objects: [{id: parcel4, node: object4, mass: 0.005}]
starts:
  - {name: corridor, pose: [0.10, 0.60, 0]}
  - {name: corridor-centre, pose: [0.80, 0.60, 0]}
  - {name: corridor-east, pose: [1.50, 0.60, 180]}
  - {name: room-1, pose: [0.40, 0.98, -90]}
  - {name: room-2, pose: [1.20, 0.98, -90]}
  - {name: room-3, pose: [0.40, 0.22, 90]}
  - {name: room-4, pose: [1.20, 0.22, 90]}
