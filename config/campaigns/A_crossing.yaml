# Use case A (paper sec. VI-A) as an integrator meets it: a sphere or a box crosses the
# approach path at walking-past speeds, at a random point of the path, from a random
# horizontal direction, at a random time. docs/campaign-format.md
name: A_crossing
description: Gripper grasp of the standing cylinder; a sphere or box (3-5 cm) crosses the nominal path at 5-15 cm/s.
base: ../scenarios/A0_gripper_cylinder.yaml
runs: 200
seed: 1
duration: 20.0
expected: {outcome: goal_reached, min_clearance: 0.0, max_time: 19.5}
vary:
  crossing:
    shape: {choice: [sphere, box]}
    size: [0.03, 0.05]          # m: radius, or half the edge of the cube
    speed: [0.05, 0.15]         # m/s
    along: [0.3, 0.85]          # where on the nominal tool path it crosses (fraction of its length)
    heading: [0, 2*pi]          # rad: horizontal direction of travel
    time: [3.0, 7.0]            # s: its centre passes the crossing point then
    travel: 0.8                 # m: it appears 0.4 m before the crossing point and vanishes 0.4 m after
    clear: 0.1                  # m: it appears this far from the arm and passes this far from the mount column
pass: {expected_met: 0.95, contact_free: 0.99}
