# Intersection 07 of `python -m tools.make_intersections --count 20 --seed 0`: 4 arms of 350.4 m, 2 lane(s), 50 km/h, static signal (green 35 s, layout incoming).
network: 07.net.xml
origin: B1A1
destination: A1B3
speed_limit: 13.89
background:
- origin: B1A1
  destination: A1B2
  veh_per_hour: 179.1
- origin: B1A1
  destination: A1B3
  veh_per_hour: 87.1
- origin: B1A1
  destination: A1B4
  veh_per_hour: 71.2
- origin: B2A1
  destination: A1B1
  veh_per_hour: 150.5
- origin: B2A1
  destination: A1B3
  veh_per_hour: 157.2
- origin: B2A1
  destination: A1B4
  veh_per_hour: 75.1
- origin: B3A1
  destination: A1B1
  veh_per_hour: 109.3
- origin: B3A1
  destination: A1B2
  veh_per_hour: 186.5
- origin: B3A1
  destination: A1B4
  veh_per_hour: 134.2
- origin: B4A1
  destination: A1B1
  veh_per_hour: 136.8
- origin: B4A1
  destination: A1B2
  veh_per_hour: 79.1
- origin: B4A1
  destination: A1B3
  veh_per_hour: 128.9
