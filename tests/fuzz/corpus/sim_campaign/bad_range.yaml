# Faults during the suction approach: every fault type, on any joint or bus, at any time of
# the approach. Expected: a safe stop with the fault named, no contact while stopping.
name: E_faults
description: Suction approach in the bin; one drive, heartbeat, silence, frame-loss or bus-off fault at 1-7 s.
base: ../scenarios/E_drive_fault.yaml
runs: 200
seed: 5
duration: 10.0
expected: {outcome: safe_stop, min_clearance: 0.0}
vary:
  fault:
    type: {choice: [drive_fault, silence_heartbeat, silence_drive, drop_frames, bus_off]}
    joint: {choice: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]}
    bus: {choice: [can0, can1, can2]}
    time: [7.0, 1.0]                # s: within the approach (the run ends 0.3 s after Done, about 7.2 s)
pass: {expected_met: 0.95, contact_free: 1.0}
