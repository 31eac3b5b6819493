# Intersection 11 of `python -m tools.make_intersections --count 20 --seed 0`: 3 arms of 403.1 m, 2 lane(s), 30 km/h, static signal (green 39 s, layout opposites).
network: 11.net.xml
origin: B1A1
destination: A1B2
speed_limit: 8.33
background:
- origin: B1A1
  destination: A1B2
  veh_per_hour: 125.6
- origin: B1A1
  destination: A1B3
  veh_per_hour: 163.0
- origin: B2A1
  destination: A1B1
  veh_per_hour: 187.1
- origin: B2A1
  destination: A1B3
  veh_per_hour: 121.4
- origin: B3A1
  destination: A1B1
  veh_per_hour: 179.6
- origin: B3A1
  destination: A1B2
  veh_per_hour: 155.2
