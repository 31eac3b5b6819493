# Intersection 04 of `python -m tools.make_intersections --count 20 --seed 0`: 3 arms of 219.7 m, 1 lane(s), 60 km/h, static signal (green 25 s, layout incoming).
network: 04.net.xml
origin: B1A1
destination: A1B2
speed_limit: 16.67
background:
- origin: B1A1
  destination: A1B2
  veh_per_hour: 130.8
- origin: B1A1
  destination: A1B3
  veh_per_hour: 116.4
- origin: B2A1
  destination: A1B1
  veh_per_hour: 189.7
- origin: B2A1
  destination: A1B3
  veh_per_hour: 56.1
- origin: B3A1
  destination: A1B1
  veh_per_hour: 159.8
- origin: B3A1
  destination: A1B2
  veh_per_hour: 142.2
