# Intersection 09 of `python -m tools.make_intersections --count 20 --seed 0`: 4 arms of 299 m, 2 lane(s), 30 km/h, static signal (green 26 s, layout opposites).
network: 09.net.xml
origin: B1A1
destination: A1B3
speed_limit: 8.33
background:
- origin: B1A1
  destination: A1B2
  veh_per_hour: 156.6
- origin: B1A1
  destination: A1B3
  veh_per_hour: 119.1
- origin: B1A1
  destination: A1B4
  veh_per_hour: 126.1
- origin: B2A1
  destination: A1B1
  veh_per_hour: 168.4
- origin: B2A1
  destination: A1B3
  veh_per_hour: 63.9
- origin: B2A1
  destination: A1B4
  veh_per_hour: 136.8
- origin: B3A1
  destination: A1B1
  veh_per_hour: 79.6
- origin: B3A1
  destination: A1B2
  veh_per_hour: 171.2
- origin: B3A1
  destination: A1B4
  veh_per_hour: 123.3
- origin: B4A1
  destination: A1B1
  veh_per_hour: 198.3
- origin: B4A1
  destination: A1B2
  veh_per_hour: 77.4
- origin: B4A1
  destination: A1B3
  veh_per_hour: 194.5
