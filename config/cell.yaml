# Geometry of the welding work cell (paper Figs. 1 and 2), for the pybullet twin.
#
# World frame: z up, metres and radians.  The robot stands on a pedestal in the
# middle of a fenced cell; the workbench fills a gap in the fence, so the
# operator works at it from outside; the spot welder stands in the cell's far
# corner with the laser scanner at its foot; the maintenance gate is in the
# fence's right side.  Every node that needs the scene builds it from this
# file; the twin's code holds no coordinates.
format: cobot-cell
version: 1

# Static bodies: boxes (size = full extents) and cylinders (axis along z).
static:
  - {name: floor, box: [7.0, 6.0, 0.02], at: [0.6, 0.0, -0.01], color: [0.82, 0.82, 0.8, 1]}
  - {name: pedestal, cylinder: {radius: 0.16, length: 0.75}, at: [0.0, 0.0, 0.375], color: [0.35, 0.35, 0.38, 1]}
  - {name: workbench, box: [1.3, 0.6, 0.8], at: [0.0, 0.95, 0.4], color: [0.55, 0.42, 0.3, 1]}
  - {name: receptacle_left, box: [0.2, 0.2, 0.02], at: [-0.35, 1.05, 0.81], color: [0.2, 0.5, 0.9, 1]}
  - {name: receptacle_right, box: [0.2, 0.2, 0.02], at: [0.35, 1.05, 0.81], color: [0.2, 0.8, 0.4, 1]}
  - {name: welder, box: [0.45, 0.5, 1.3], at: [1.35, -0.6, 0.65], color: [0.85, 0.75, 0.15, 1]}
  - {name: electrode, box: [0.16, 0.04, 0.04], at: [1.05, -0.6, 0.98], color: [0.3, 0.3, 0.3, 1]}
  # the fence, down to the floor (a kick plate), with the gate in the front, x in [1.4, 2.0]
  - {name: fence_back, box: [3.2, 0.04, 2.0], at: [0.6, -1.4, 1.0], color: [0.9, 0.9, 0.2, 0.35]}
  - {name: fence_left, box: [0.04, 2.65, 2.0], at: [-1.0, -0.075, 1.0], color: [0.9, 0.9, 0.2, 0.35]}
  - {name: fence_front_left, box: [0.35, 0.04, 2.0], at: [-0.825, 1.25, 1.0], color: [0.9, 0.9, 0.2, 0.35]}
  - {name: fence_front_middle, box: [0.75, 0.04, 2.0], at: [1.025, 1.25, 1.0], color: [0.9, 0.9, 0.2, 0.35]}
  - {name: fence_front_right, box: [0.2, 0.04, 2.0], at: [2.1, 1.25, 1.0], color: [0.9, 0.9, 0.2, 0.35]}
  - {name: fence_right, box: [0.04, 2.65, 2.0], at: [2.2, -0.075, 1.0], color: [0.9, 0.9, 0.2, 0.35]}

robot:
  urdf: ur10.urdf
  base: [0.0, 0.0, 0.75]
  tcp_link: tcp
  joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
  # Named joint configurations (gripper pointing down), from inverse kinematics of the TCP
  # positions in the comments.
  poses:
    home: [0.2809, -1.8121, 1.5101, -1.2691, -1.5710, -1.2895]            # tcp (0.45, 0.30, 1.40)
    table_approach: [1.3763, -1.3210, 1.4584, -1.7082, -1.5706, -0.1943]  # tcp (0.00, 0.85, 1.15)
    pick_left: [1.7433, -0.7652, 1.1205, -1.9262, -1.5706, 0.1726]        # tcp (-0.35, 1.05, 0.86)
    drop_right: [1.1002, -0.7651, 1.1203, -1.9261, -1.5707, -0.4703]      # tcp (0.35, 1.05, 0.86)
    weld_approach: [-0.6347, -1.3661, 1.4268, -1.6317, -1.5711, -2.2048]  # tcp (0.75, -0.35, 1.20)
    weld: [-0.7092, -0.8053, 0.8875, -1.6536, -1.5710, -2.2793]           # tcp (0.95, -0.60, 1.03)
  start_pose: home
  # Regions of the TCP, reported as RegionEvents (the robot's location rloc).
  regions:
    sharedTbl: {min: [-0.7, 0.55, 0.78], max: [0.7, 1.3, 1.35]}
    atWeldSpot: {min: [0.75, -0.8, 0.85], max: [1.1, -0.4, 1.2]}

# Where workpieces are picked and placed; the gripper takes or releases a part
# when the TCP comes within the tolerance of the point.
workpieces:
  left: [-0.35, 1.05, 0.86]
  right: [0.35, 1.05, 0.86]
  tolerance: 0.04

human:
  urdf: human.urdf  # its dimensions (the arm's reach) come from the URDF
  # Where the operator stands and what the hand reaches for (hand targets in world coordinates).
  places:
    start: [-0.1, 1.45, -1.5708]
    bench_left: [-0.1, 1.45, -1.5708]
    bench_right: [0.6, 1.45, -1.5708]
    aisle_left: [-0.1, 1.9, 0.0]       # a step back from the bench, clear of the light curtain
    aisle_right: [0.6, 1.9, 3.1416]
    gate_outside: [1.7, 1.9, -1.5708]
    gate: [1.7, 1.25, -1.5708]
    cell_inside: [1.55, 0.65, -1.5708]
    weld_spot: [0.95, -0.15, -1.5708]
    beside_welder: [1.24, 0.02, -1.5708]  # in front of the welder, beside the weld spot, out of the sparks
    second_start: [3.0, 1.85, 3.1416]
  reach_targets:
    place_left: [-0.35, 1.1, 0.86]
    rest_on_bench: [-0.15, 1.19, 0.85]
    take_right: [0.35, 1.1, 0.86]
  # The operator's true region (ground truth): inside the fence is in the cell,
  # near the weld tip is at the weld spot, a hand over the bench is at the shared table.
  regions:
    cell: {min: [-1.0, -1.4], max: [2.2, 1.25]}
    weld_spot: {center: [0.97, -0.6], radius: 0.75}
    bench: {min: [-0.65, 0.65, 0.75], max: [0.65, 1.25, 1.45]}

# Which risk factor (config/workcell/risk-model.yaml) an accident of the twin belongs to.
accident_factors:
  contact_at_bench: HRW    # robot-human contact with the person's hand over the workbench
  contact_in_cell: HS      # robot-human contact anywhere else in the cell
  sparks: HC               # a person in the spark zone of the active welder

welder:
  tip: [0.97, -0.6, 0.98]
  spark_zone_radius: 0.45
  # the robot must hold an unwelded part at the weld spot for the welder to weld

laser_scanner:
  frame_id: laser
  position: [1.1, -0.3, 0.2]  # at the welder's foot, scanning a plane 0.2 m above the floor
  heading: 2.3562            # the middle of the field of view, towards the cell
  field_of_view: 4.7124      # 270 degrees
  increment: 0.01745329      # 1 degree: 271 rays (3.5 cm apart at 2 m; a leg is 14 cm wide)
  range_min: 0.05
  range_max: 5.0
  noise_sd: 0.005            # range noise [m], seeded

light_barrier:
  gate_id: workbench_curtain
  # a vertical light curtain along the bench's operator edge: one beam per height,
  # from the emitter column to the receiver column
  emitter: [-0.66, 1.2]
  receiver: [0.66, 1.2]
  heights: [0.83, 0.89, 0.95, 1.01, 1.07, 1.13, 1.19, 1.25]
