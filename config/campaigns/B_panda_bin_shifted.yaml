# Use case B on the 7-joint Franka Panda (docs/panda.md) in a cell set up by someone else: the
# bin and the object moved by up to 5 cm, the clutter re-placed. No hand (the base scenario
# has none). Judged as every campaign (README: outcome counts); `expected` also asks that no
# link capsule of the arm (config/robots/panda.capsules.yaml) touches the scene.
# docs/campaign-format.md
name: B_panda_bin_shifted
description: Panda suction pick from the cluttered bin; bin and object shifted +-5 cm, clutter re-placed.
base: ../scenarios/B_panda_suction_bin.yaml
runs: 200
seed: 2
duration: 16.0
expected: {outcome: goal_reached, min_clearance: 0.0, min_arm_clearance: 0.0, max_time: 15.5}
vary:
  object: {x: [-0.05, 0.05], y: [-0.05, 0.05]}
  solids:
    - {match: bin_, x: [-0.05, 0.05], y: [-0.05, 0.05]}       # the bin's walls and floor together
    - {match: clutter_, each: true, x: [-0.03, 0.03], y: [-0.03, 0.03], yaw: [-0.5, 0.5]}
pass: {expected_met: 0.95, contact_free: 1.0}
