name: sport-bike
roles: ["scene"]
description: "Sport bike (a motorcycle): two wheels, body, tank, seat, handlebar and footpegs."
dimensions: [0.7, 2.03, 1.15]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [180, 30, 30]
  shape: {"union": [{"torus": {"major": 0.27, "minor": 0.06, "center": [0, 0.685, 0.33], "rotate": [0, 90, 0]}}, {"torus": {"major": 0.27, "minor": 0.06, "center": [0, -0.685, 0.33], "rotate": [0, 90, 0]}}, {"box": {"size": [0.3, 1.1, 0.35], "center": [0, 0, 0.6], "round": 0.05}}, {"ellipsoid": {"radii": [0.16, 0.28, 0.13], "center": [0, 0.25, 0.86]}}, {"box": {"size": [0.28, 0.55, 0.08], "center": [0, -0.3, 0.82], "round": 0.03}}, {"capsule": {"a": [-0.35, 0.5, 1.05], "b": [0.35, 0.5, 1.05], "radius": 0.02}}, {"capsule": {"a": [0, 0.45, 0.8], "b": [0, 0.5, 1.05], "radius": 0.03}}, {"capsule": {"a": [0, 0.685, 0.33], "b": [0, 0.45, 0.8], "radius": 0.03}}, {"box": {"size": [0.1, 0.15, 0.06], "center": [0, 0.7, 1.12]}}, {"box": {"size": [0.19, 0.05, 0.025], "center": [0.235, 0, 0.3925], "round": 0.005}}, {"box": {"size": [0.19, 0.05, 0.025], "center": [-0.235, 0, 0.3925], "round": 0.005}}]}
# No real model: the catalogue's sport bike (Scopia Yamaha YZR R6, 79.6 x 203.1 x 114.8 cm) has a
# fairing wider than the procedural rider's knees, so the rider's shins rest on it and the buttocks
# stay 25 cm above the seat (the Ride relation check of assets.pairs rejects that pose); on this
# model the rider sits on the seat with the feet over the pegs (their tops at 40.5 cm, 1 cm under
# the soles: the rider drops onto the seat, which alone touches it; the oracle's Ride test finds
# both feet supported). With the pegs 2 cm under the soles, a rider predicted 5 mm high (the
# scanned seat's noise) had its soles at the edge of the oracle's 3 cm support gap: on a garage
# with every point a test point, 5 of the 34 Ride matches were valid; with 1 cm, 34 of 38.
