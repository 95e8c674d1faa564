# Use case B (paper sec. VI-B) with people around the arm (issue 18): the bin and the object
# moved by up to 5 cm each (so the object comes up to 10 cm nearer a wall), the clutter
# re-placed, and a hand that reaches towards a drawn point of any arm link, from any side, at
# 0.2-0.6 m/s, stops 3-8 cm short of where that link was in the nominal run, stays up to 2 s
# and withdraws. Seen by the depth camera (and by the skin cells where they sit: forearm,
# wrist 1, wrist 3). No link may touch anything; the pick must still be made.
# docs/campaign-format.md ("vary.reach")
name: B_reach_any_link
description: Suction pick from the shifted bin while a hand reaches towards any arm link at 0.2-0.6 m/s.
base: ../scenarios/B_suction_bin.yaml
runs: 200
seed: 5
duration: 18.0
expected: {outcome: goal_reached, min_clearance: 0.0, max_time: 17.5}
vary:
  object: {x: [-0.05, 0.05], y: [-0.05, 0.05]}
  solids:
    - {match: bin_, x: [-0.05, 0.05], y: [-0.05, 0.05]}       # the bin's walls and floor together
    - {match: clutter_, each: true, x: [-0.03, 0.03], y: [-0.03, 0.03], yaw: [-0.5, 0.5]}
  reach:
    link: {choice: [shoulder_link, upper_arm_link, forearm_link, wrist_1_link, wrist_2_link]}
    along: [0.1, 0.9]          # where on the link's capsules
    time: [2.0, 9.0]           # s: when the hand arrives (the nominal run reaches the goal at ~10 s)
    speed: [0.2, 0.6]          # m/s
    heading: [-pi, pi]         # rad: the side it comes from (made normal to the link's axis)
    elevation: [-0.3, 0.8]     # rad: from a little below to well above
    stop: [0.03, 0.08]         # m: short of the link's nominal surface
    hold: [0.3, 2.0]           # s
    distance: [0.3, 0.5]       # m: where it appears, from where it stops
    radius: 0.04
pass: {expected_met: 0.95, contact_free: 1.0}
