# A recorded ramo session (docs/recording.md). Replay: ramo session replay <this directory>
format: ramo-session 1
name: A_gripper_cylinder_obstacle
recorded_by: ramo sim
task: session-task.yaml
bus: session-bus.yaml
cycles: 12940
period: 0.001
perception_max_age: 0.6
hold_timeout: 2
watchdog: 0
bus_log: bus.log.gz
perception: perception.bin.gz
golden: golden.txt.gz
