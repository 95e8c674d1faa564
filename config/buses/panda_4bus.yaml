# Panda-class arm (config/robots/panda.urdf): 7 CiA 402 CSP drives on 4 classical CAN buses
# at 1 Mbit/s, 1 kHz, plus a skin bus (docs/bus-format.md, docs/panda.md). Two CSP drives per
# bus is the practical maximum (a third gives 75.8 %, over the 70 % limit), so 7 drives take
# four buses: 2 + 2 + 2 + 1. Worst-case load as config::busLoads computes it (RPDO1 + TPDO1,
# 6 B each, SYNC, 20 ms heartbeats; tests/unit/bus_loader_test.cpp checks these figures):
#   arm_a, arm_b, arm_c (2 drives): 2 x (115 + 115) + 55 bit/cycle + 2 x 65 bit/20 ms = 521.5 kbit/s, 52.15 %
#   arm_d (1 drive, joint 7):       115 + 115 + 55 bit/cycle + 65 bit/20 ms            = 288.25 kbit/s, 28.825 %
#   skin (16 cells at 5 ms):                                                              36.8 %
# TPDO2 velocity is not mapped: on a two-drive bus it would give 71.15 %, over the limit.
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
      - {joint: panda_joint1, node_id: 1}
      - {joint: panda_joint2, node_id: 2}
  - name: arm_b
    interface: can1
    bitrate: 1000000
    drives:
      - {joint: panda_joint3, node_id: 3}
      - {joint: panda_joint4, node_id: 4}
  - name: arm_c
    interface: can2
    bitrate: 1000000
    drives:
      - {joint: panda_joint5, node_id: 5}
      - {joint: panda_joint6, node_id: 6}
  - name: arm_d
    interface: can3
    bitrate: 1000000
    drives:
      - {joint: panda_joint7, node_id: 7}
  - name: skin
    interface: can4
    bitrate: 1000000
    skin:
      first_cell_id: 1
      cells: 16
      period_ms: 5             # 200 Hz per cell
      min_mm: 20
      max_mm: 800
      stale_ms: 15
