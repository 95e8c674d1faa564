# Use case B (paper sec. VI-B) in a cell set up by someone else: the bin and the object moved
# by up to 5 cm, the clutter re-placed, a person reaching towards the forearm at another time,
# place and speed. docs/campaign-format.md
name: B_bin_shifted
description: Suction pick from the cluttered bin; bin and object shifted +-5 cm, clutter re-placed, hand varied.
base: ../scenarios/B_suction_bin.yaml
runs: 200
seed: 2
duration: 16.0
expected: {outcome: goal_reached, min_clearance: 0.0, max_time: 15.5}
vary:
  object: {x: [-0.05, 0.05], y: [-0.05, 0.05]}
  solids:
    - {match: bin_, x: [-0.05, 0.05], y: [-0.05, 0.05]}       # the bin's walls and floor together
    - {match: clutter_, each: true, x: [-0.03, 0.03], y: [-0.03, 0.03], yaw: [-0.5, 0.5]}
  hand: {x: [-0.03, 0.03], y: [-0.03, 0.03], z: [-0.03, 0.03], time_shift: [-1.5, 2.0], time_scale: [0.6, 1.4]}
pass: {expected_met: 0.95, contact_free: 1.0}
