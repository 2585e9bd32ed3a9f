/**:
  ros__parameters:
    max_speed: 0.8
    room: [0.0, 0.0, 20.0, 20.0]
/robot1/reflex_nav:
  ros__parameters:
    drive: differential
    learning: true
