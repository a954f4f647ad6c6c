# Khepera II (K-Team), with the figures of shared reference khepera2.md (K-Team manual, RoadNarrows,
# Webots' Khepera2.proto, Player's driver). Units: metres, seconds, radians unless a key says
# degrees or mm. The robot frame: x forward, y left, z up, origin at the centre of the base.
format: officebot-robot/1
name: Khepera II
body:
  radius: 0.035            # 70 mm diameter
  height: 0.030
  mass: 0.080              # kg
drive:
  wheel_radius: -0.0075    # negative
  axle_track: 0.053        # wheels 26.5 mm either side of the centre
  max_wheel_speed: 20.0    # rad/s (0.15 m/s); Webots' default motor speed is 10 rad/s
  ticks_per_metre: 12500   # odometry: 0.08 mm per encoder tick
  slip: 0.0                # fraction of commanded wheel speed lost (a fault study raises it)
ir:
  # 8 sensors: position (x, y) in mm and heading in degrees (front = 0, left positive).
  sensors:
    - {position_mm: [10, 24], heading_deg: 90}
    - {position_mm: [19, 17], heading_deg: 45}
    - {position_mm: [25, 6], heading_deg: 10}
    - {position_mm: [25, -6], heading_deg: -10}
    - {position_mm: [19, -17], heading_deg: -45}
    - {position_mm: [10, -24], heading_deg: -90}
    - {position_mm: [-24, -10], heading_deg: 190}
    - {position_mm: [-24, 10], heading_deg: 170}
  height: 0.015            # height of the emitters above the floor
  # Khepera II user manual: value at distance (mm) from a white surface.
  calibration_mm: [[8, 1023], [10, 1000], [20, 450], [30, 275], [40, 190], [50, 150],
                   [60, 125], [70, 110], [80, 100], [90, 90], [100, 80]]
  range: 0.100             # beyond the table's last distance the sensor reads 0
  noise: 0.01              # relative Gaussian noise (Webots: 1 %)
light:
  # The same 8 sensors read light: value = table(distance) * cos(angle)^exponent, per visible light.
  calibration: [[0.0, 500], [0.1, 260], [0.2, 130], [0.4, 50], [0.8, 12], [1.6, 0]]
  exponent: 1.0            # angular sensitivity: cosine lobe around the sensor's heading
  ambient: 5               # reading with no light in view
  noise: 0.02              # relative Gaussian noise
gripper:
  grip_point: [0.047, 0.0] # between the fingers, in front of the body (arm down)
  capture_radius: 0.015    # an object whose centre is this close to the grip point can be held
  carry_height: 0.010      # a held object is lifted this much while the arm is up
camera:
  position: [0.020, 0.0, 0.045]   # on the turret, looking forward
  pitch_deg: -5                   # positive looks up
  width: 160
  height: 120
  horizontal_fov_deg: 60
