# Ride-human-riding: human-riding astride the sport bike seat.
pair: Ride-human-riding
category: Ride
query: human-riding
scene: sport-bike
pose:
  anchor: [0, -0.28]
  target: [0, -0.3]
  drop: true
  gap: 0.001
tolerance: 0.005
