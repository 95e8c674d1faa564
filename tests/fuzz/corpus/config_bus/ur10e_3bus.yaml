# UR10e-class arm: 6 CiA 402 CSP drives on 3 classical CAN buses at 1 Mbit/s, 1 kHz,
# plus a skin bus (docs/bus-format.md). Two drives per bus: RPDO1 + TPDO1 (6 B each),
# SYNC and 20 ms heartbeats give 52.15 % worst-case load; adding TPDO2 velocity would give
# 71.15 %, above the 70 % limit, so velocity is not mapped (the controller differentiates).
cycle_period_ms: 1.0
max_load_percent: 70

drive_defaults:
  counts_per_rev: 1048576      # 20-bit absolute encoder on the joint output
  direction: 1
  offset_rad: 0.0
  heartbeat_ms: 20
  heartbeat_timeout_ms: 50
  sdo_timeout_ms: 50
  boot_timeout_ms: 1000
  pdo_timeout_cycles: 5
  enable_timeout_ms: 200
  tpdo_velocity: false

buses:
  - name: arm_a
    interface: can0
    bitrate: 1000000
    drives:
      - {joint: shoulder_pan_joint, node_id: 1}
      - {joint: shoulder_lift_joint, node_id: 2}
  - name: arm_b
    interface: can1
    bitrate: 1000000
    drives:
      - {joint: elbow_joint, node_id: 3}
      - {joint: wrist_1_joint, node_id: 4, direction: -1}
  - name: arm_c
    interface: can2
    bitrate: 1000000
    drives:
      - {joint: wrist_2_joint, node_id: 5}
      - {joint: wrist_3_joint, node_id: 6, offset_rad: 0.5}
  - name: skin
    interface: can3
    bitrate: 1000000
    skin:
      first_cell_id: 1
      cells: 16
      period_ms: 5             # 200 Hz per cell
      min_mm: 20
      max_mm: 800
      stale_ms: 15
