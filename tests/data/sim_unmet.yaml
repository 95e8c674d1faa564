# A scenario whose expectation cannot be met (1 s is too short to reach the goal):
# `ramo sim` must exit 1 and say which expectation failed (tests/unit/sim.cmake).
name: sim_unmet
task: ../../config/tasks/suction_sphere.yaml
bus: ../../config/buses/ur10e_3bus.yaml
deployment: suction
duration: 1.0
initial:
  tool_position: [0.21, -0.21, 0.56]
  rpy: [pi, 0.0, 0.0]
expected:
  outcome: goal_reached
