# Intersection 00 of `python -m tools.make_intersections --count 20 --seed 0`: 5 arms of 230.9 m, 2 lane(s), 40 km/h, actuated signal (green 36 s, layout opposites).
network: 00.net.xml
origin: B1A1
destination: A1B3
speed_limit: 11.11
background:
- origin: B1A1
  destination: A1B2
  veh_per_hour: 186.9
- origin: B1A1
  destination: A1B3
  veh_per_hour: 141.0
- origin: B1A1
  destination: A1B4
  veh_per_hour: 159.4
- origin: B1A1
  destination: A1B5
  veh_per_hour: 131.5
- origin: B2A1
  destination: A1B1
  veh_per_hour: 190.3
- origin: B2A1
  destination: A1B3
  veh_per_hour: 172.4
- origin: B2A1
  destination: A1B4
  veh_per_hour: 50.4
- origin: B2A1
  destination: A1B5
  veh_per_hour: 178.6
- origin: B3A1
  destination: A1B1
  veh_per_hour: 55.0
- origin: B3A1
  destination: A1B2
  veh_per_hour: 159.4
- origin: B3A1
  destination: A1B4
  veh_per_hour: 76.3
- origin: B3A1
  destination: A1B5
  veh_per_hour: 179.5
- origin: B4A1
  destination: A1B1
  veh_per_hour: 131.2
- origin: B4A1
  destination: A1B2
  veh_per_hour: 95.0
- origin: B4A1
  destination: A1B3
  veh_per_hour: 113.4
- origin: B4A1
  destination: A1B5
  veh_per_hour: 54.2
- origin: B5A1
  destination: A1B1
  veh_per_hour: 68.6
- origin: B5A1
  destination: A1B2
  veh_per_hour: 150.6
- origin: B5A1
  destination: A1B3
  veh_per_hour: 147.1
- origin: B5A1
  destination: A1B4
  veh_per_hour: 142.3
