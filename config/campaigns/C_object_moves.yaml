# Use case C: the object is pushed once or twice during the approach, up to 8 cm and 0.4 rad.
name: C_object_moves
description: Gripper grasp; the cylinder moves once or twice during the approach (up to 8 cm, 0.4 rad).
base: ../scenarios/A0_gripper_cylinder.yaml
runs: 200
seed: 3
duration: 16.0
expected: {outcome: goal_reached, min_clearance: 0.0, max_time: 15.5}
vary:
  object_moves:
    count: {choice: [1, 2]}
    distance: [0.0, 0.08]       # m, horizontal, random direction
    yaw: [-0.4, 0.4]            # rad about the vertical
    time: [1.5, 6.0]            # s: the first move starts
    duration: [0.5, 1.5]        # s per move
    gap: [0.5, 2.0]             # s between the moves
pass: {expected_met: 0.95, contact_free: 1.0}
