# Perception thresholds: how camera findings, IR, light and gripper readings become the
# propositions the behaviour networks read (engine/perception, Perceiver). docs/episode.md
# defines every proposition with these numbers. Units: image fractions (width or height of the
# 160 x 120 frame), radians, metres of odometry, 10-bit IR readings, light-sensor readings.
# Any key left out keeps its built-in default (the same values as here).
format: officebot-perception/1
doc: Thresholds of the Khepera II's perception in the built-in office.
detector:
  # HSV bands around each room colour of the office file (hues are never written here). Brightness
  # is judged against the frame's own: its reference is this quantile of its pixels' value (max of R, G, B).
  brightness_percentile: 0.9
  door_saturation: 0.55     # a door frame is at least this saturated (kept by every light) ...
  door_value: 0.03          # ... at least this bright (below it a hue is 8-bit quantisation) ...
  door_value_relative: 0.12 # ... and at least this fraction of the frame's reference brightness
  hue_tolerance: 20         # degrees either side of the room colour's hue
  # Black (a closed door's frame and panel): grey pixels (saturation at most black_saturation) below
  # the widest gap of the frame's grey-value histogram, up to black_value and black_relative x the
  # reference (black renders near 0 under any light; what is lit, a floor in shade included, lies above a gap).
  black_value: 0.25
  black_relative: 0.45
  black_saturation: 0.35
  black_any_value: 0.12     # ... or of any saturation up to this value (near black, a hue is camera noise)
  # A closed door: a black region whose columns cross the horizon (it stands on the floor and
  # reaches above the camera) by closed_horizon_margin pixels each way; its top edge at a door
  # frame's height (closed_top_min x the office's lowest frame to its highest, camera and frames
  # from the robot and office files) for the distance its foot gives, or the other way round, within
  # closed_row_tolerance pixels + closed_row_slack x its height; no wider than closed_width_slack x a
  # doorway with its frame (closed_frame_width x the widest opening) at the nearest distance its
  # top allows; its box above the horizon closed_fill full.
  closed_horizon_margin: 1.0
  closed_top_min: 0.8
  closed_row_tolerance: 2.0
  closed_row_slack: 0.15
  closed_width_slack: 1.3
  closed_frame_width: 1.5
  closed_fill: 0.6
  closed_merge_gap: 4       # columns: crossing columns apart by fewer than this are one door (a highlight between)
  min_area: 0.002           # smallest blob, fraction of the image (38 pixels)
  floor_strip: 0.15         # bottom fraction of the image read as "the floor ahead" (about 0.11 m ahead)
  floor_saturation_min: 0.12  # pale room floors lie in this saturation band
  floor_saturation_max: 0.55
  grey_saturation: 0.045    # the corridor floor is greyer than this (a person, 0.065, is not floor) ...
  grey_value_max: 0.75      # ... and darker than this (walls are brighter)
  floor_majority: 0.5       # share of the strip one class needs to decide
  floor_cell: 5             # pixels: the strip is box-averaged over cells this wide before it is classified (camera noise)
  lamp_saturation: 0.12     # a lamp body: the office's lamp hue, at least this saturated (and less than a door) ...
  lamp_value: 0.10          # ... and this bright (a dark lamp is dim) ...
  lamp_strip: 0.5           # ... in this top fraction of the image (above the horizon: no floor there)
  lamp_lit: 0.75            # a lamp blob this bright is alight (the light sensors' to follow); a dimmer one is dark
  person_hue: 40            # people (the faults' walkers: pale beige) ...
  person_hue_tolerance: 15  # ... this hue ± this many degrees,
  person_saturation_min: 0.045  # ... saturated in this band (above the corridor's grey, below the room floors;
  person_saturation_max: 0.11   #     the walls are greyer) ...
  person_value: 0.15        # ... and this bright,
  person_min_area: 0.03     # ... in a blob of at least this fraction of the image (576 pixels: a person close by)
propositions:
  # The wanted door: estimated position from bearing + ground-plane range of the blob's lower edge.
  door_reach: 0.45          # m: door-seen once the frame's two edges are triangulated and the door is this close,
  door_facing_width: 0.5    #   or when it is faced head-on with a blob this wide
  door_centred: 0.10        # rad: |bearing| of a centred door
  door_near_width: 0.75     # blob width for door-near (or the estimate within door_near_range):
  door_near_range: 0.10     #   m; the passage is latched from here
  door_edge_margin: 0.02    # a blob this close to the image's side is cut off: no bearing ray from it
  door_spread: 0.10         # rad of ray directions needed to triangulate the frame's edges
  door_min_aspect: 0.45     # blob width/height in pixels of a whole frame (a lone post is about 0.3)
  door_ray_fade: 0.98       # each new ray scales the older ones by this (recent rays count more)
  door_ground_range: 0.35   # m: closer than this the floor under the two posts gives the door, not the rays
  door_ray_gate: 0.05       # m: a ray passing farther from a well-triangulated edge is ignored
  door_align: 0.6           # rad: the passage latches only with the heading this close to the door's normal
  door_lateral: 0.04        # m off the door's normal line (after the stand-off point): approach the stand-off point again
  door_pass_distance: 0.30  # m of odometry the passage (door-near, door-centred) stays latched
  door_memory: 0.6          # m travelled after which an unseen door estimate is dropped
  door_miss_frames: 6       # fresh frames that miss a door estimated within reach and in view: the estimate is dropped
  door_bearing_gate: 0.3    # rad: a door seen whole this far off its estimate's bearing for door_miss_frames frames is estimated anew
  door_bumps: 2             # passages cut short by an obstacle ahead: the estimate is dropped, the door sought again by colour
  door_nudge: 0.02          # m: a post felt on one side during a passage moves the estimate this far along the wall, away from it
  door_closed_width: 0.30   # black blob this wide, and
  door_closed_bearing: 0.35 # this centred (rad), faced from the corridor: door-closed
  door_closed_search: 1.2   # m searched in the corridor without the wanted colour before a black door counts as the wanted one
  door_standoff: 0.12       # m in front of a door, on its wall's normal: where an approach heads first
  waypoint_radius: 0.03     # m: a remembered point counts as reached within this
  # The doorways seen from the corridor (any colour): beside one, follow_wall crosses its gap as wall.
  doorway_range: 0.8        # m: seen whole this close (the floor under both posts): remembered there
  doorway_alongside: 0.15   # m: the doorway's centre this close ahead or behind ...
  doorway_lateral: 0.30     # ... and this close to the side
  doorway_ahead: 0.15       # m: a doorway's centre this close straight ahead (a corridor's end with a door) ...
  doorway_across: 0.08      # ... and this close to the heading line: follow_wall turns from it as from a wall
  # Where the robot is: the floor class the camera saw, once the robot stands on that spot.
  floor_match_radius: 0.02  # m
  floor_memory: 400         # samples kept
  floor_sample_spacing: 0.004  # m between samples
  clear_distance: 0.10      # m travelled inside the wanted room before at-goal-room, and into the corridor before a door is taken on
  # Light sensors (ambient 5).
  light_seen: 20            # max reading above ambient: light-seen
  under_light: 272          # max reading: under-light
  object_zone: 230          # max reading near the lamp: front IR echoes are the object, not obstacles
  # A dark lamp (the light sensors see no light) seen by the camera while finding objects: its
  # centre from the blob's bearing and lower edge; the light's propositions follow from it.
  lamp_range: 0.9           # m: a lamp seen farther than this is not taken (another room's, through a door)
  lamp_ahead: 0.15          # rad: light-ahead within this bearing
  lamp_under: 0.015         # m: under-light when the grip point is this close to the lamp's centre
  lamp_zone: 0.10           # m: the object zone within this of it
  # IR (10-bit readings).
  obstacle: 450             # about 20 mm from the sensor: obstacle-front/left/right ...
  obstacle_release: 350     # ... until the reading falls below this (about 25 mm): hysteresis
  obstacle_beside: 1000     # the sensors across the heading (0, 5) count only this close (about 10 mm): a post passing beside is no danger
  corridor_ahead_share: 0.5 # corridor-ahead: the corridor's grey fills this share of the floor strip ...
  corridor_ahead_clear: 100 # ... and the front sensors read less than this (about 80 mm), in a room not the wanted one
  person_ahead_width: 0.4   # person-ahead: an IR obstacle while a person this wide (image fraction, about 8 cm away) is in view,
  person_wait_steps: 100    #   for at most this many updates in a row (a person standing on is then turned from)
  wall: 85                  # about 95 mm from a side sensor: wall-left/right
  object_near: 400          # front sensors 2, 3: the object is within grip reach
  object_seen: 100          # front arc 1-4: steer to the object by IR
  # Progress: stuck while a task module runs (going to a room, finding objects).
  stuck_steps: 250          # updates (32 ms each) over which ...
  stuck_distance: 0.05      # ... the odometry moved less than this (m) ...
  stuck_turn: 1.5           # ... and turned less than this (rad; scanning on the spot turns on and on): stuck
  escape_distance: 0.06     # m of odometry the escape lasts
