# Intersection 13 of `python -m tools.make_intersections --count 20 --seed 0`: 3 arms of 202.6 m, 1 lane(s), 60 km/h, static signal (green 27 s, layout incoming).
network: 13.net.xml
origin: B1A1
destination: A1B2
speed_limit: 16.67
background:
- origin: B1A1
  destination: A1B2
  veh_per_hour: 191.6
- origin: B1A1
  destination: A1B3
  veh_per_hour: 79.9
- origin: B2A1
  destination: A1B1
  veh_per_hour: 126.8
- origin: B2A1
  destination: A1B3
  veh_per_hour: 53.6
- origin: B3A1
  destination: A1B1
  veh_per_hour: 74.5
- origin: B3A1
  destination: A1B2
  veh_per_hour: 182.5
