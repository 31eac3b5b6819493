# Intersection 05 of `python -m tools.make_intersections --count 20 --seed 0`: 4 arms of 416.4 m, 1 lane(s), 30 km/h, actuated signal (green 26 s, layout opposites).
network: 05.net.xml
origin: B1A1
destination: A1B3
speed_limit: 8.33
background:
- origin: B1A1
  destination: A1B2
  veh_per_hour: 137.9
- origin: B1A1
  destination: A1B3
  veh_per_hour: 133.1
- origin: B1A1
  destination: A1B4
  veh_per_hour: 171.5
- origin: B2A1
  destination: A1B1
  veh_per_hour: 134.1
- origin: B2A1
  destination: A1B3
  veh_per_hour: 93.3
- origin: B2A1
  destination: A1B4
  veh_per_hour: 111.9
- origin: B3A1
  destination: A1B1
  veh_per_hour: 172.7
- origin: B3A1
  destination: A1B2
  veh_per_hour: 144.0
- origin: B3A1
  destination: A1B4
  veh_per_hour: 193.9
- origin: B4A1
  destination: A1B1
  veh_per_hour: 105.4
- origin: B4A1
  destination: A1B2
  veh_per_hour: 132.9
- origin: B4A1
  destination: A1B3
  veh_per_hour: 139.1
