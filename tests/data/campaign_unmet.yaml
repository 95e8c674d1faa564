# A campaign that cannot pass (tests/unit/campaign.cmake): 3 s is too short for the approach.
name: campaign_unmet
base: ../../config/scenarios/A0_gripper_cylinder.yaml
runs: 2
duration: 3.0
expected: {outcome: goal_reached}
vary:
  object: {y: [-0.01, 0.01]}
pass: {goal_reached: 1.0}
