# Intersection 16 of `python -m tools.make_intersections --count 20 --seed 0`: 5 arms of 431.4 m, 1 lane(s), 60 km/h, actuated signal (green 26 s, layout opposites).
network: 16.net.xml
origin: B1A1
destination: A1B3
speed_limit: 16.67
background:
- origin: B1A1
  destination: A1B2
  veh_per_hour: 198.6
- origin: B1A1
  destination: A1B3
  veh_per_hour: 89.7
- origin: B1A1
  destination: A1B4
  veh_per_hour: 174.6
- origin: B1A1
  destination: A1B5
  veh_per_hour: 76.0
- origin: B2A1
  destination: A1B1
  veh_per_hour: 138.0
- origin: B2A1
  destination: A1B3
  veh_per_hour: 193.8
- origin: B2A1
  destination: A1B4
  veh_per_hour: 157.5
- origin: B2A1
  destination: A1B5
  veh_per_hour: 197.1
- origin: B3A1
  destination: A1B1
  veh_per_hour: 136.2
- origin: B3A1
  destination: A1B2
  veh_per_hour: 197.5
- origin: B3A1
  destination: A1B4
  veh_per_hour: 175.6
- origin: B3A1
  destination: A1B5
  veh_per_hour: 166.7
- origin: B4A1
  destination: A1B1
  veh_per_hour: 183.3
- origin: B4A1
  destination: A1B2
  veh_per_hour: 144.7
- origin: B4A1
  destination: A1B3
  veh_per_hour: 103.5
- origin: B4A1
  destination: A1B5
  veh_per_hour: 129.2
- origin: B5A1
  destination: A1B1
  veh_per_hour: 84.0
- origin: B5A1
  destination: A1B2
  veh_per_hour: 166.6
- origin: B5A1
  destination: A1B3
  veh_per_hour: 75.5
- origin: B5A1
  destination: A1B4
  veh_per_hour: 136.6
