# Intersection 19 of `python -m tools.make_intersections --count 20 --seed 0`: 4 arms of 396.4 m, 2 lane(s), 60 km/h, static signal (green 26 s, layout opposites).
network: 19.net.xml
origin: B1A1
destination: A1B3
speed_limit: 16.67
background:
- origin: B1A1
  destination: A1B2
  veh_per_hour: 104.1
- origin: B1A1
  destination: A1B3
  veh_per_hour: 136.5
- origin: B1A1
  destination: A1B4
  veh_per_hour: 129.2
- origin: B2A1
  destination: A1B1
  veh_per_hour: 103.3
- origin: B2A1
  destination: A1B3
  veh_per_hour: 145.6
- origin: B2A1
  destination: A1B4
  veh_per_hour: 151.4
- origin: B3A1
  destination: A1B1
  veh_per_hour: 133.7
- origin: B3A1
  destination: A1B2
  veh_per_hour: 108.1
- origin: B3A1
  destination: A1B4
  veh_per_hour: 143.6
- origin: B4A1
  destination: A1B1
  veh_per_hour: 138.8
- origin: B4A1
  destination: A1B2
  veh_per_hour: 101.0
- origin: B4A1
  destination: A1B3
  veh_per_hour: 95.5
