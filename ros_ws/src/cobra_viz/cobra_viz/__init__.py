"""See the robot: the 3D scene of a running stack (scene), its message types (schemas) and the
live Foxglove server (live). docs/seeing_the_robot.md."""
