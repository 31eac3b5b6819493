# Intersection 12 of `python -m tools.make_intersections --count 20 --seed 0`: 4 arms of 325 m, 2 lane(s), 40 km/h, static signal (green 31 s, layout opposites).
network: 12.net.xml
origin: B1A1
destination: A1B3
speed_limit: 11.11
background:
- origin: B1A1
  destination: A1B2
  veh_per_hour: 173.9
- origin: B1A1
  destination: A1B3
  veh_per_hour: 129.8
- origin: B1A1
  destination: A1B4
  veh_per_hour: 172.0
- origin: B2A1
  destination: A1B1
  veh_per_hour: 199.6
- origin: B2A1
  destination: A1B3
  veh_per_hour: 102.6
- origin: B2A1
  destination: A1B4
  veh_per_hour: 75.7
- origin: B3A1
  destination: A1B1
  veh_per_hour: 108.8
- origin: B3A1
  destination: A1B2
  veh_per_hour: 163.0
- origin: B3A1
  destination: A1B4
  veh_per_hour: 115.9
- origin: B4A1
  destination: A1B1
  veh_per_hour: 138.3
- origin: B4A1
  destination: A1B2
  veh_per_hour: 69.1
- origin: B4A1
  destination: A1B3
  veh_per_hour: 158.9
